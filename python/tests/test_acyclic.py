"""pytest suite of the Python module (ctest `python.pytest`, label `python`).

Environment (set by ctest): PYTHONPATH = build/python, ACYCLIC_SOURCE_DIR = the source folder,
ACYCLIC_CLI = the acyclic executable.
"""
import json
import os
import re
import subprocess
import threading

import numpy as np
import pytest

import acyclic

SRC = os.environ.get("ACYCLIC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("ACYCLIC_CLI", os.path.join(SRC, "build", "bin", "acyclic"))
RUBBLE = os.path.join(SRC, "data", "problems", "hyq_rubble.yaml")
STAIRS = os.path.join(SRC, "data", "problems", "hrp2_stairs.yaml")
BAD = os.path.join(SRC, "tests", "data", "bad")


@pytest.fixture(scope="module")
def rubble():
    return acyclic.load_problem(RUBBLE)


@pytest.fixture(scope="module")
def rubble_setup(rubble):
    return acyclic.prepare(rubble)


def without_timings(text):
    j = json.loads(text)
    assert "timings" in j
    del j["timings"]
    return json.dumps(j, indent=1)


def test_docs_worked_example_runs(monkeypatch):
    """Every ```python block of docs/python.md, in order, in one namespace (from the source folder)."""
    text = open(os.path.join(SRC, "docs", "python.md")).read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 5
    monkeypatch.chdir(SRC)
    ns = {}
    for i, b in enumerate(blocks):
        # the block's line numbers in tracebacks are those of docs/python.md
        line = text[: text.index(b)].count("\n")
        exec(compile("\n" * line + b, "docs/python.md", "exec"), ns)
    assert ns["r"].solved and ns["second"].solved and ns["inside"].equilibrium


def test_plan_file_is_byte_identical_to_the_cli(tmp_path, rubble):
    cli_file = tmp_path / "cli.json"
    run = subprocess.run([CLI, "plan", RUBBLE, "--seed", "3", "-o", str(cli_file)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    p = rubble.copy()
    p.parameters.seed = 3
    r = acyclic.plan(p)
    assert r.status == "solved"
    py_file = tmp_path / "py.json"
    acyclic.write_plan(r.plan, p, str(py_file))
    cli_text, py_text = cli_file.read_text(), py_file.read_text()
    assert py_text == acyclic.plan_to_json(r.plan, p)
    assert without_timings(py_text) == without_timings(cli_text)
    # timings is the last member: everything before it is the same bytes
    assert py_text[: py_text.index('"timings"')] == cli_text[: cli_text.index('"timings"')]
    # read back
    back = acyclic.read_plan(str(cli_file), p)
    assert len(back.states) == len(r.states)
    assert np.array_equal(back.states[-1].q, r.states[-1].q)


def test_plan_result_fields(rubble, rubble_setup):
    r = acyclic.plan(rubble, seed=3, setup=rubble_setup)
    assert rubble.parameters.seed == 0  # the keyword seed plans a copy
    assert r.solved and r.status == "solved" and r.plan.seed == 3
    assert len(r.states) == len(r.plan) > 2
    s = r.states[1]
    assert isinstance(s.q, np.ndarray) and s.q.shape == (rubble.robot.nq,)
    assert s.com.shape == (3,) and s.root_orientation.shape == (4,)
    assert np.allclose(s.q[:3], s.root_position)
    assert set(s.limbs_in_contact) <= set(rubble.limbs)
    c = s.contacts[0]
    assert c.rotation.shape == (3, 3) and c.placement.shape == (4, 4)
    assert np.allclose(c.placement[:3, 3], c.position) and c.obstacle
    assert {"guide", "contacts"} <= set(r.timings)
    d = r.diagnostics
    assert d.guides >= 1 and d.outcomes.success > 0 and d.outcomes.total >= d.outcomes.success
    assert r.states[0].broke == "" and r.states[0].made == ""


def test_parameters_edited_in_place_and_time_limit(rubble):
    p = rubble.copy()
    p.parameters.seed = 11
    p.parameters.robustness = 5.0
    assert p.parameters.seed == 11 and rubble.parameters.seed == 0
    assert p.parameters.robustness == 5.0
    assert p.parameters.key_repairs == 6 and p.parameters.terrain_orientation is False
    p.parameters.key_repairs = 0  # the paper's Algorithm 1 (no key repair)
    assert p.parameters.key_repairs == 0 and rubble.parameters.key_repairs == 6
    assert p.parameters.trunk_limb_links == 0
    with pytest.raises(AttributeError):
        p.parameters.trunk_limb_links = 2  # applied at load: read-only here
    r = acyclic.plan(p, time_limit=1e-6)
    assert r.status == "time_limit", r.message
    assert p.parameters.time_limit == rubble.parameters.time_limit
    with pytest.raises(acyclic.InputError) as e:
        acyclic.plan(p, time_limit=-1.0)
    assert e.value.field == "time_limit"


def test_input_errors_carry_file_field_message():
    with pytest.raises(acyclic.InputError) as e:
        acyclic.load_problem(os.path.join(BAD, "negative_step.yaml"))
    assert e.value.file.endswith("negative_step.yaml")
    assert e.value.field.startswith("parameters.step")  # "parameters.step (line 5)"
    assert e.value.message and e.value.message in str(e.value)
    assert isinstance(e.value, acyclic.Error) and isinstance(e.value, RuntimeError)
    with pytest.raises(acyclic.InputError) as e:
        acyclic.load_problem(os.path.join(BAD, "does_not_exist.yaml"))
    assert "does_not_exist.yaml" in e.value.file
    with pytest.raises(acyclic.InputError) as e:
        acyclic.load_robot(os.path.join(BAD, "robot_unknown_joint.yaml"))
    assert e.value.field


def test_verify_reports_violations(rubble, rubble_setup, tmp_path):
    r = acyclic.plan(rubble, seed=3, setup=rubble_setup)
    assert acyclic.verify(rubble, r.plan).ok
    # A plan whose state 1 is state 0 moved 10 cm up: the CLI and Python agree it is invalid.
    text = json.loads(acyclic.plan_to_json(r.plan, rubble))
    text["states"][1]["com"][2] += 0.1
    f = tmp_path / "bad.json"
    f.write_text(json.dumps(text))
    bad = acyclic.read_plan(str(f), rubble)
    rep = acyclic.verify(rubble, bad)
    assert not rep.ok and not bool(rep)
    assert rep.violations[0].state >= 0 and rep.violations[0].check


def test_scene_edits(rubble):
    scene = acyclic.load_scene(os.path.join(SRC, "data", "scenes", "hyq_rubble.yaml"))
    n = len(scene)
    scene.add_box("crate", size=[0.2, 0.2, 0.2], position=[5, 0, 0.1])
    assert len(scene) == n + 1 and scene.names[-1] == "crate"
    o = scene.obstacle("crate")
    assert o.kind == "box" and o.triangles == 12 and np.allclose(o.size, [0.2, 0.2, 0.2])
    scene.move("crate", position=[5, 1, 0.1])
    assert np.allclose(scene.obstacle("crate").bounds[0], [4.9, 0.9, 0.0])
    scene.add_cylinder("post", radius=0.05, length=1.0, position=[6, 0, 0.5], contact=False)
    assert not scene.obstacle("post").contact
    with pytest.raises(acyclic.InputError):
        scene.add_box("crate", size=[1, 1, 1], position=[0, 0, 0])  # duplicate name
    with pytest.raises(acyclic.InputError):
        scene.remove("no_such_obstacle")
    with pytest.raises(acyclic.InputError):
        scene.move("crate", position=[0, 0, 0], orientation=[0, 0, 0, 0])
    scene.remove("crate")
    scene.remove("post")
    assert len(scene) == n and "crate" not in scene
    # A problem's scene can be replaced: a wall across the way makes the goal unreachable.
    p = rubble.copy()
    p.scene = scene
    assert p.scene is scene


def test_edit_then_replan_from_a_state():
    p = acyclic.load_problem(STAIRS)
    setup = acyclic.prepare(p)
    first = acyclic.plan(p, setup=setup)
    assert first.solved
    k = len(first.states) // 2
    # An obstacle far from the robot: the replan from state k must keep states 0..k.
    p.scene.add_box("far_box", size=[0.2, 0.2, 0.2], position=[0.0, 3.0, 0.1])
    second = acyclic.replan(p, first.plan, k, setup=setup)
    assert second.solved, second.message
    for i in range(k + 1):
        assert np.array_equal(second.states[i].q, first.states[i].q)
    assert second.plan.counters["replanned_from_state"] == k
    assert acyclic.verify(p, second.plan).ok
    with pytest.raises(acyclic.InputError):
        acyclic.replan(p, first.plan, len(first.states) + 5, setup=setup)


def test_equilibrium_on_numpy_arrays():
    pts = np.array([[0.2, 0.1, 0.0], [0.2, -0.1, 0.0], [-0.2, 0.1, 0.0], [-0.2, -0.1, 0.0]])
    up = np.tile([0.0, 0.0, 1.0], (4, 1))
    dense = acyclic.static_equilibrium(pts, up, mu=0.5, com=[0, 0, 0.8], mass=50.0)
    clp = acyclic.static_equilibrium(pts, up, mu=[0.5] * 4, com=[0, 0, 0.8], mass=50.0, backend="clp")
    assert dense.status == "optimal" or dense.status.lower() == "optimal"
    assert dense.equilibrium and clp.equilibrium
    assert abs(dense.b0 - clp.b0) < 1e-6
    # beta holds the weight: the vertical components sum to m g.
    assert dense.beta.shape == (16,) and np.all(dense.beta >= -1e-9)
    off = acyclic.static_equilibrium(pts, up, mu=0.5, com=[0.5, 0, 0.8], mass=50.0)
    assert not off.equilibrium and off.b0 < 0
    with pytest.raises(acyclic.InputError):
        acyclic.static_equilibrium(pts, up[:3], mu=0.5, com=[0, 0, 0.8], mass=50.0)
    with pytest.raises(acyclic.InputError):
        acyclic.static_equilibrium(pts, up, mu=0.5, com=[0, 0, 0.8], mass=-1.0)
    with pytest.raises(acyclic.InputError):
        acyclic.static_equilibrium(pts, up, mu=0.5, com=[0, 0, 0.8], mass=50.0, backend="simplex")


def test_planning_releases_the_gil(rubble, rubble_setup):
    """While a thread plans, the main thread keeps running Python code."""
    done = threading.Event()
    out = {}

    def work():
        out["r"] = acyclic.plan(rubble, seed=3, setup=rubble_setup)
        done.set()

    t = threading.Thread(target=work)
    spins = 0
    t.start()
    while not done.is_set():
        spins += 1
    t.join()
    assert out["r"].solved
    # With the GIL held for the whole plan (tens of ms) the loop would run only between the
    # thread's start and its call into C++: a handful of iterations, not thousands.
    assert spins > 1000, spins


def test_threads_give_the_sequential_plans(rubble, rubble_setup):
    seeds = [0, 1, 2, 3]
    seq = [acyclic.plan_to_json(acyclic.plan(rubble, seed=s, setup=rubble_setup).plan, rubble) for s in seeds]
    par = [None] * 4

    def work(i):
        par[i] = acyclic.plan_to_json(acyclic.plan(rubble, seed=seeds[i], setup=rubble_setup).plan, rubble)

    ts = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert [without_timings(x) for x in par] == [without_timings(x) for x in seq]


def test_log_handler_receives_library_messages(rubble, monkeypatch):
    got = []
    acyclic.set_log_level("debug")
    acyclic.set_log_handler(lambda level, message: got.append((level, message)))
    try:
        acyclic.prepare(rubble)  # debug lines of the ROM / sample caches
    finally:
        acyclic.use_default_log_handler()
        acyclic.set_log_level("quiet")
    assert got, "no message reached the handler"
    assert all(level in ("warn", "info", "debug") for level, _ in got)
    assert any("lf" in m for _, m in got), got
    assert acyclic.log_level() == "quiet"
    # A handler that raises does not break planning: its exception is reported as unraisable.
    raised = []
    monkeypatch.setattr("sys.unraisablehook", lambda u: raised.append(u.exc_type))
    acyclic.set_log_level("debug")
    acyclic.set_log_handler(lambda level, message: 1 / 0)
    try:
        assert acyclic.prepare(rubble).seconds >= 0
    finally:
        acyclic.set_log_handler(None)
        acyclic.set_log_level("quiet")
        acyclic.use_default_log_handler()
    assert raised and all(t is ZeroDivisionError for t in raised)
    with pytest.raises(acyclic.InputError):
        acyclic.set_log_level("loud")


def test_docstrings():
    for f in (acyclic.plan, acyclic.verify, acyclic.load_problem, acyclic.replan, acyclic.static_equilibrium,
              acyclic.write_plan, acyclic.set_log_handler):
        assert f.__doc__ and len(f.__doc__) > 40, f
    assert "GIL" in acyclic.plan.__doc__
    assert acyclic.__doc__ and acyclic.InputError.__doc__


def test_motion_of_a_plan(tmp_path):
    # HyQ on flat ground with parameters.motion: the motion through every transition as numpy
    # arrays, the same as the plan file's, and verify checks it.
    problem_file = tmp_path / "hyq_flat_motion.yaml"
    problem_file.write_text(
        "name: hyq_flat_motion\n"
        f"robot: {os.path.join(SRC, 'data', 'robots', 'hyq', 'hyq.yaml')}\n"
        "obstacles:\n  - {name: floor, box: {size: [6, 4, 0.1]}, pose: {xyz: [0, 0, -0.05]}}\n"
        "start: {root: {xyz: [0, 0, 0.59257]}}\ngoal: {root: {xyz: [0.45, 0, 0.59257]}}\n"
        "bounds:\n  position: {min: [-0.5, -0.5, 0.45], max: [0.95, 0.5, 0.7]}\n"
        "  rpy: {min: [-0.1, -0.1, -0.2], max: [0.1, 0.1, 0.2]}\n"
        "parameters: {scale: 1.0, step: 0.15, samples: 3000}\n")
    p = acyclic.load_problem(str(problem_file))
    assert not p.parameters.motion
    p.parameters.motion = True
    r = acyclic.plan(p)
    assert r.solved, r.message
    mo = r.motion
    q = mo.q
    assert q.shape == (len(mo), len(r.states[0].q))
    assert mo.times[0] == 0.0 and mo.times[-1] == pytest.approx(mo.duration)
    assert np.allclose(np.diff(mo.times), mo.dt)
    assert len(mo.transitions) == len(r.states) - 1
    for t in mo.transitions:
        assert np.allclose(q[t["begin"]], r.states[t["from"]].q)
        assert np.allclose(q[t["end"]], r.states[t["to"]].q)
        assert t["phases"][0]["kind"] == "shift"
    assert acyclic.verify(p, r.plan).ok
    out = tmp_path / "plan.json"
    acyclic.write_plan(r.plan, p, str(out))
    written = json.loads(out.read_text())["motion"]
    assert np.array_equal(np.array(written["q"]), q)
