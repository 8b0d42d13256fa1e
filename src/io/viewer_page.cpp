#include "io/viewer_page.hpp"

namespace acyclic::viewer {

std::string base64(const void* data, std::size_t size) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (b[i] << 16) | (b[i + 1] << 8) | b[i + 2];
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i < size) {
    unsigned v = b[i] << 16;
    if (i + 1 < size) v |= b[i + 1] << 8;
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += i + 1 < size ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {
const char* kHead = R"PAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:">
<title>)PAGE";

const char* kStyle = R"PAGE(</title>
<style>
html,body{margin:0;height:100%;overflow:hidden;background:#20242a;font:13px sans-serif;color:#eee}
#view{position:absolute;inset:0}
#panel{position:absolute;left:0;right:0;bottom:0;padding:6px 10px;background:rgba(0,0,0,.55)}
#panel input[type=range]{width:35%;vertical-align:middle}
#panel #tslider{width:22%}
#info{position:absolute;left:10px;top:8px;background:rgba(0,0,0,.45);padding:4px 8px;white-space:pre}
#errors{position:absolute;right:10px;top:8px;color:#f66;white-space:pre;max-width:50%}
label{margin-left:10px}
</style>
<script>
window.acyclicErrors = [];
window.addEventListener('error', function (e) { window.acyclicErrors.push(String(e.message)); });
(function () {
  var ce = console.error;
  console.error = function () {
    window.acyclicErrors.push(Array.prototype.join.call(arguments, ' '));
    ce.apply(console, arguments);
  };
})();
</script>
<script>
)PAGE";

const char* kData = R"PAGE(
</script>
<script id="acyclic-data" type="application/json">)PAGE";

const char* kTail = R"PAGE(</script>
</head><body data-viewer-status="loading">
<div id="view"></div>
<div id="info"></div>
<div id="errors"></div>
<div id="panel">
<select id="mode" style="display:none" title="key states or the whole-body motion"><option value="states">states</option><option value="motion">motion</option></select>
<span id="statebar"><button id="play">play</button>
<input id="slider" type="range" min="0" max="0" value="0" step="1">
<span id="index"></span></span>
<span id="motionbar" style="display:none"><button id="mplay">play</button>
<input id="tslider" type="range" min="0" max="0" value="0" step="1">
<select id="speed" title="playback speed"><option value="0.25">0.25x</option><option value="0.5">0.5x</option><option value="1" selected>1x</option><option value="2">2x</option><option value="4">4x</option></select>
<span id="time"></span></span>
<label><input id="cones" type="checkbox">friction cones</label>
<label><input id="guide" type="checkbox">guide</label>
<label><input id="volumes" type="checkbox">reachable volumes</label>
<label><input id="scene" type="checkbox" checked>scene</label>
</div>
<script>
(function () {
'use strict';
var body = document.body;
function fail(msg) {
  window.acyclicErrors.push(msg);
}
function report() {
  var errs = window.acyclicErrors;
  document.getElementById('errors').textContent = errs.join('\n');
  body.setAttribute('data-viewer-errors', String(errs.length));
  if (errs.length) body.setAttribute('data-viewer-status', 'error');
}
try {
  if (typeof THREE === 'undefined') throw new Error('three.js is missing from the page');
  var D = JSON.parse(document.getElementById('acyclic-data').textContent);
  var decode = function (s, Type) {
    var bin = atob(s), n = bin.length, bytes = new Uint8Array(n);
    for (var i = 0; i < n; ++i) bytes[i] = bin.charCodeAt(i);
    return new Type(bytes.buffer);
  };
  var makeGeometry = function (m) {
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(decode(m.vertices, Float32Array), 3));
    g.setIndex(new THREE.BufferAttribute(decode(m.triangles, Uint32Array), 1));
    g = g.toNonIndexed();  // flat shading: one normal per face
    g.computeVertexNormals();
    return g;
  };

  var container = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({antialias: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(container.clientWidth, container.clientHeight);
  container.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  var background = new THREE.Color(0x20242a);
  scene.background = background;
  var camera = new THREE.PerspectiveCamera(45, container.clientWidth / container.clientHeight, 0.01, 1000);
  camera.up.set(0, 0, 1);  // world z up
  var sky = new THREE.HemisphereLight(0xffffff, 0x505060, 0.7);
  sky.position.set(0, 0, 1);  // sky above in z
  scene.add(sky);
  var sun = new THREE.DirectionalLight(0xffffff, 0.55);
  sun.position.set(3, -4, 6);
  scene.add(sun);
  var fill = new THREE.DirectionalLight(0xffffff, 0.25);
  fill.position.set(-4, 3, 2);
  scene.add(fill);

  var sceneGroup = new THREE.Group();
  var sceneMaterial = new THREE.MeshLambertMaterial({color: 0x9aa3ad, side: THREE.DoubleSide});
  D.scene.forEach(function (m) {
    var mesh = new THREE.Mesh(makeGeometry(m), sceneMaterial);
    mesh.name = m.name;
    sceneGroup.add(mesh);
  });
  scene.add(sceneGroup);

  var robotGroup = new THREE.Group();
  var robotMaterial = new THREE.MeshLambertMaterial({color: 0xe08a3c});
  var robotMeshes = D.robot.map(function (m) {
    var mesh = new THREE.Mesh(makeGeometry(m), robotMaterial);
    mesh.name = m.name;
    robotGroup.add(mesh);
    return mesh;
  });
  scene.add(robotGroup);
  var poses = decode(D.poses, Float32Array);
  var ngeom = robotMeshes.length, nstates = D.states.length;
  if (poses.length !== 7 * ngeom * nstates) throw new Error('pose array size ' + poses.length);

  var volumeGroup = new THREE.Group();
  var trunkMaterial = new THREE.MeshLambertMaterial({color: 0x66bb6a, transparent: true, opacity: 0.25, depthWrite: false});
  var limbMaterial = new THREE.MeshLambertMaterial({color: 0x7e57c2, transparent: true, opacity: 0.2, depthWrite: false});
  var volumeMeshes = D.volumes.map(function (m) {
    var mesh = new THREE.Mesh(makeGeometry(m), m.kind === 'trunk' ? trunkMaterial : limbMaterial);
    mesh.name = m.name;
    volumeGroup.add(mesh);
    return mesh;
  });
  scene.add(volumeGroup);
  var volumePoses = decode(D.volumePoses, Float32Array), nvol = volumeMeshes.length;

  var guideGroup = new THREE.Group();
  if (D.guide.length > 1) {
    var gg = new THREE.BufferGeometry();
    gg.setAttribute('position', new THREE.BufferAttribute(new Float32Array([].concat.apply([], D.guide)), 3));
    guideGroup.add(new THREE.Line(gg, new THREE.LineBasicMaterial({color: 0x4fc3f7})));
  }
  scene.add(guideGroup);

  var contactGroup = new THREE.Group(), coneGroup = new THREE.Group();
  scene.add(contactGroup);
  scene.add(coneGroup);
  var contactMaterial = new THREE.MeshBasicMaterial({color: 0xff3b3b});
  var madeMaterial = new THREE.MeshBasicMaterial({color: 0x3bff6a});
  var coneMaterial = new THREE.MeshBasicMaterial({color: 0xffd54f, transparent: true, opacity: 0.35,
                                                  side: THREE.DoubleSide, depthWrite: false});
  var yAxis = new THREE.Vector3(0, 1, 0);

  var current = -1;
  function clearGroup(g) {
    while (g.children.length) {
      var c = g.children.pop();
      if (c.geometry) c.geometry.dispose();
    }
  }
  // Robot geometry poses from `arr` (7 floats per geometry) at index i (a state or a sample).
  function poseRobot(arr, i) {
    for (var k = 0; k < ngeom; ++k) {
      var o = 7 * (i * ngeom + k);
      robotMeshes[k].position.set(arr[o], arr[o + 1], arr[o + 2]);
      robotMeshes[k].quaternion.set(arr[o + 3], arr[o + 4], arr[o + 5], arr[o + 6]);
    }
  }
  function poseVolumes(i) {
    for (var v = 0; v < nvol; ++v) {
      var ov = 7 * (i * nvol + v);
      volumeMeshes[v].position.set(volumePoses[ov], volumePoses[ov + 1], volumePoses[ov + 2]);
      volumeMeshes[v].quaternion.set(volumePoses[ov + 3], volumePoses[ov + 4], volumePoses[ov + 5], volumePoses[ov + 6]);
    }
  }
  function setState(i) {
    i = Math.max(0, Math.min(nstates - 1, i | 0));
    current = i;
    poseRobot(poses, i);
    poseVolumes(i);
    var s = D.states[i];
    drawContacts(s.contacts, s.made);
    document.getElementById('slider').value = String(i);
    document.getElementById('index').textContent = 'state ' + i + ' / ' + (nstates - 1);
    var what = i === 0 ? 'start' : ((s.broke ? 'broke ' + s.broke : '') + (s.broke && s.made ? ', ' : '') +
                                    (s.made ? 'made ' + s.made : '') || 'no contact change');
    document.getElementById('info').textContent =
        D.title + '\nstate ' + i + ': ' + what + '\ncontacts: ' +
        (s.contacts.map(function (c) { return c.limb; }).join(', ') || 'none') +
        '\nrobustness r = ' + s.robustness.toFixed(2) + ' N';
  }
  // Contacts: a dot (green for the limb `made`), the normal, the friction cone.
  function drawContacts(contacts, made) {
    clearGroup(contactGroup);
    clearGroup(coneGroup);
    contacts.forEach(function (c) {
      var p = new THREE.Vector3().fromArray(c.p), n = new THREE.Vector3().fromArray(c.n).normalize();
      var dot = new THREE.Mesh(new THREE.SphereBufferGeometry(0.025, 12, 8), c.limb === made ? madeMaterial : contactMaterial);
      dot.position.copy(p);
      contactGroup.add(dot);
      contactGroup.add(new THREE.ArrowHelper(n, p, 0.2, 0xff3b3b, 0.05, 0.03));
      var h = D.coneHeight, r = h * c.mu;  // half-angle atan(mu)
      var cg = new THREE.ConeBufferGeometry(r, h, 24, 1, true);
      cg.translate(0, -h / 2, 0);  // apex at the origin, opening towards -y
      cg.rotateX(Math.PI);         // opening towards +y
      var cone = new THREE.Mesh(cg, coneMaterial);
      cone.quaternion.setFromUnitVectors(yAxis, n);
      cone.position.copy(p);
      coneGroup.add(cone);
    });
  }

  // The motion (D.motion, absent without one): per-sample poses, each sample's phase.
  var M = D.motion || null, nsamples = M ? M.samples : 0, sample = 0;
  var motionPoses = M ? decode(M.poses, Float32Array) : null;
  if (M && motionPoses.length !== 7 * ngeom * nsamples) throw new Error('motion pose array size ' + motionPoses.length);
  if (M && M.samplePhase.length !== nsamples) throw new Error('motion phase array size ' + M.samplePhase.length);
  function phaseText(ph) {
    return ph ? 'transition ' + ph.from + ' -> ' + ph.to + ', ' + ph.kind + (ph.limb ? ' of ' + ph.limb : '') : 'no phase';
  }
  function setSample(k) {
    k = Math.max(0, Math.min(nsamples - 1, k | 0));
    sample = k;
    poseRobot(motionPoses, k);
    var pi = M.samplePhase[k], ph = pi >= 0 ? M.phases[pi] : null;
    poseVolumes(ph ? ph.from : 0);
    drawContacts(ph ? ph.contacts : [], null);
    document.getElementById('tslider').value = String(k);
    var readout = 't = ' + (k * M.dt).toFixed(2) + ' s / ' + M.duration.toFixed(2) + ' s';
    document.getElementById('time').textContent = readout;
    document.getElementById('info').textContent =
        D.title + '\n' + readout + ' (sample ' + k + ' / ' + (nsamples - 1) + ')\n' + phaseText(ph) + '\nheld: ' +
        ((ph ? ph.contacts : []).map(function (c) { return c.limb; }).join(', ') || 'none');
  }

  // Camera: framed on the robot's path (root positions of every state) and the robot size.
  var box = new THREE.Box3();
  D.states.forEach(function (s) { box.expandByPoint(new THREE.Vector3().fromArray(s.root)); });
  box.expandByScalar(D.robotRadius);
  var center = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
  var radius = Math.max(size.length() / 2, 0.5);
  var dist = radius / Math.sin(camera.fov * Math.PI / 360) * 1.05;
  camera.position.copy(center).add(new THREE.Vector3(0.55, -0.75, 0.38).normalize().multiplyScalar(dist));
  camera.near = dist / 100;
  camera.far = dist * 100;
  camera.updateProjectionMatrix();
  camera.lookAt(center);
  var controls = null;
  if (THREE.OrbitControls) {
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(center);
    controls.update();
    controls.addEventListener('change', render);
  }

  function render() { renderer.render(scene, camera); }

  // Self-check (read by tests, see docs/viewer.md): pixels covered by the robot alone at a
  // state, and the luminance variance of the full picture.
  var gl = renderer.getContext();
  function readPixels() {
    var w = gl.drawingBufferWidth, h = gl.drawingBufferHeight, px = new Uint8Array(4 * w * h);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  }
  // The pixels covered by the robot alone once posed by `pose()`: 1 covered, 0 not.
  function robotMask(pose) {
    pose();
    var saved = [sceneGroup.visible, guideGroup.visible, contactGroup.visible, coneGroup.visible, volumeGroup.visible];
    sceneGroup.visible = guideGroup.visible = contactGroup.visible = coneGroup.visible = volumeGroup.visible = false;
    scene.background = new THREE.Color(0x000000);
    render();
    var px = readPixels(), mask = new Uint8Array(px.length / 4);
    for (var k = 0; k < px.length; k += 4) mask[k / 4] = px[k] + px[k + 1] + px[k + 2] > 30 ? 1 : 0;
    scene.background = background;
    sceneGroup.visible = saved[0]; guideGroup.visible = saved[1]; contactGroup.visible = saved[2]; coneGroup.visible = saved[3];
    volumeGroup.visible = saved[4];
    return mask;
  }
  function robotPixels(i) {
    var mask = robotMask(function () { setState(i); }), count = 0;
    for (var k = 0; k < mask.length; ++k) count += mask[k];
    return count;
  }
  // Pixels covered by the robot at motion sample 0 or at sample k, not both.
  function motionPixelsMoved(k) {
    var a = robotMask(function () { setSample(0); }), b = robotMask(function () { setSample(k); }), count = 0;
    for (var j = 0; j < a.length; ++j) count += a[j] !== b[j] ? 1 : 0;
    return count;
  }
  function variance() {
    render();
    var px = readPixels(), n = px.length / 4, s = 0, s2 = 0;
    for (var k = 0; k < px.length; k += 4) {
      var l = 0.299 * px[k] + 0.587 * px[k + 1] + 0.114 * px[k + 2];
      s += l; s2 += l * l;
    }
    return s2 / n - (s / n) * (s / n);
  }

  var slider = document.getElementById('slider');
  slider.max = String(nstates - 1);
  slider.addEventListener('input', function () { stop(); setState(+slider.value); render(); });
  var cones = document.getElementById('cones'), guide = document.getElementById('guide');
  var sceneBox = document.getElementById('scene'), volumesBox = document.getElementById('volumes');
  volumesBox.checked = D.showVolumes;
  volumesBox.disabled = nvol === 0;
  cones.checked = D.showCones;
  guide.checked = D.showGuide;
  function applyToggles() {
    coneGroup.visible = cones.checked;
    guideGroup.visible = guide.checked;
    sceneGroup.visible = sceneBox.checked;
    volumeGroup.visible = volumesBox.checked;
    render();
  }
  [cones, guide, sceneBox, volumesBox].forEach(function (b) { b.addEventListener('change', applyToggles); });
  var timer = null, playButton = document.getElementById('play');
  function stop() {
    if (timer) clearInterval(timer);
    timer = null;
    playButton.textContent = 'play';
  }
  playButton.addEventListener('click', function () {
    if (timer) { stop(); return; }
    if (current >= nstates - 1) setState(0);
    playButton.textContent = 'pause';
    timer = setInterval(function () {
      if (current >= nstates - 1) { stop(); return; }
      setState(current + 1);
      render();
    }, 500);
  });

  // Motion mode: a time slider over the samples, play / pause in real time at a chosen speed.
  var modeSelect = document.getElementById('mode'), mode = 'states', raf = 0, playFrom = 0, playStart = 0;
  var mplay = document.getElementById('mplay'), tslider = document.getElementById('tslider');
  var speedSelect = document.getElementById('speed');
  function mstop() {
    if (raf) cancelAnimationFrame(raf);
    raf = 0;
    mplay.textContent = 'play';
  }
  function tick(now) {
    var k = playFrom + Math.max(0, Math.floor((now - playStart) / 1000 * +speedSelect.value / M.dt));
    if (k >= nsamples - 1) { setSample(nsamples - 1); render(); mstop(); return; }
    if (k !== sample) { setSample(k); render(); }
    raf = requestAnimationFrame(tick);
  }
  function restartClock() {
    playFrom = sample;
    playStart = performance.now();
  }
  function setMode(m) {
    stop();
    mstop();
    mode = m;
    modeSelect.value = m;
    document.getElementById('statebar').style.display = m === 'states' ? '' : 'none';
    document.getElementById('motionbar').style.display = m === 'motion' ? '' : 'none';
    if (m === 'motion') setSample(sample); else setState(Math.max(current, 0));
    render();
  }
  if (M) {
    modeSelect.style.display = '';
    tslider.max = String(nsamples - 1);
    tslider.addEventListener('input', function () { mstop(); setSample(+tslider.value); render(); });
    modeSelect.addEventListener('change', function () { setMode(modeSelect.value); });
    speedSelect.addEventListener('change', function () { if (raf) restartClock(); });
    mplay.addEventListener('click', function () {
      if (raf) { mstop(); return; }
      if (sample >= nsamples - 1) setSample(0);
      restartClock();
      mplay.textContent = 'pause';
      raf = requestAnimationFrame(tick);
    });
  }
  window.addEventListener('resize', function () {
    camera.aspect = container.clientWidth / container.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(container.clientWidth, container.clientHeight);
    render();
  });

  var first = robotPixels(0), last = robotPixels(nstates - 1);
  var hash = /state=(\d+|last)/.exec(location.hash);
  var start = hash ? (hash[1] === 'last' ? nstates - 1 : +hash[1]) : 0;
  var thash = M ? /[#&]t=(\d*\.?\d+)/.exec(location.hash) : null;
  if (M) {
    var opened = thash ? Math.round(+thash[1] / M.dt) : 0;
    body.setAttribute('data-motion-pixels-moved', String(motionPixelsMoved(opened)));
    body.setAttribute('data-motion-sample', String(sample));
  }
  setState(start);
  if (thash) setMode('motion');
  applyToggles();
  body.setAttribute('data-motion-samples', String(nsamples));
  body.setAttribute('data-mode', mode);
  body.setAttribute('data-robot-pixels-first', String(first));
  body.setAttribute('data-robot-pixels-last', String(last));
  body.setAttribute('data-pixel-variance', variance().toFixed(1));
  body.setAttribute('data-states', String(nstates));
  body.setAttribute('data-robot-meshes', String(robotGroup.children.length));
  body.setAttribute('data-scene-meshes', String(sceneGroup.children.length));
  body.setAttribute('data-volume-meshes', String(volumeGroup.children.length));
  body.setAttribute('data-three-revision', THREE.REVISION);
  body.setAttribute('data-viewer-status', 'ok');
} catch (e) {
  fail('viewer: ' + (e && e.message ? e.message : e));
}
report();
})();
</script>
</body></html>
)PAGE";

}  // namespace

const PageTemplate& pageTemplate() {
  static const PageTemplate t{{kHead, kStyle, kData, kTail}};
  return t;
}

}  // namespace acyclic::viewer
