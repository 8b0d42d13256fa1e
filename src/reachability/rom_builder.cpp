#include "acyclic/reachability/rom_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/parallel.hpp"
#include "acyclic/core/progress.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_collision.hpp"

namespace acyclic {

namespace {
constexpr double kPiRom = 3.14159265358979323846;

// Joint range sampled for a limb joint (continuous joints: one turn).
void sampleRange(const Joint& j, double& lo, double& hi) {
  lo = std::isfinite(j.lower) ? j.lower : -kPiRom;
  hi = std::isfinite(j.upper) ? j.upper : kPiRom;
}

std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ULL) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}
std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ULL) {
  return fnv1a(s.data(), s.size(), h);
}

// The cache file stores 9 significant digits (core saveMesh); a polytope that did not go
// through a file is rounded the same way so both paths agree.
ConvexPolytope roundedLikeFile(const ConvexPolytope& p) {
  std::vector<Vec3> v;
  for (const auto& x : p.mesh.vertices) {
    std::ostringstream os;
    os.precision(9);
    os << x.x() << ' ' << x.y() << ' ' << x.z();
    std::istringstream is(os.str());
    Vec3 y;
    is >> y.x() >> y.y() >> y.z();
    v.push_back(y);
  }
  return convexHull(v);
}
// Samples of one limb's reachable workspace (the effector point in the limb root's frame L at
// collision-free configurations) and the hull they span, in three named steps: uniform draws
// within the joint limits, the refinement around the hull's vertices, and the support push.
// Holds what the steps share: the draws, the points and their configurations, the scratch.
struct RomSampler {
  const RobotDescription& d;
  const RomParameters& p;
  const Limb& limb;
  const RobotModel& model;
  RomBuildResult& out;
  RobotData data;
  VecX q;
  const LimbSelfCollisionModel collisionModel;
  LimbSelfCollisionData collision;
  const bool checkCollision;
  std::vector<double> lo, hi;
  const Joint& rootJoint;
  Rng rng;
  std::optional<ProgressStage> progress;
  const long maxAttempts;
  const std::size_t nj;
  const bool refine;
  std::vector<double> configs;  // limb joint values of each point (refinement only)
  std::vector<double> ql;
  Mat6X J;
  std::vector<double> best, gradient;
  static constexpr std::size_t kPushStarts = 3;  // ascents per direction, from the 3 farthest samples

  RomSampler(const RobotDescription& desc, int limbIndex, const RomParameters& params, RomBuildResult& result)
      : d(desc),
        p(params),
        limb(d.limbs.at(static_cast<std::size_t>(limbIndex))),
        model(d.model),
        out(result),
        data(model),
        q(d.defaultConfiguration()),
        collisionModel(d, limbIndex, q, p.meshTest, hullsFor(p.hulls, d)),
        collision(collisionModel),
        checkCollision(p.selfCollision && collisionModel.pairCount() > 0),
        lo(limb.joints.size()),
        hi(limb.joints.size()),
        rootJoint(model.joint(limb.rootJoint)),
        rng(p.seed),
        maxAttempts(std::max<long>(p.samples, p.samples * std::max<long>(1, p.maxAttemptsFactor))),
        nj(limb.joints.size()),
        refine(p.convergence > 0),
        ql(nj),
        best(nj),
        gradient(nj) {
    out.limb = limb.name;
    out.pairs = checkCollision ? collisionModel.pairCount() : 0;
    for (std::size_t i = 0; i < limb.joints.size(); ++i) sampleRange(model.joint(limb.joints[i]), lo[i], hi[i]);
    if (p.progress) progress.emplace("rom " + limb.name, static_cast<double>(p.samples));
    out.points.reserve(static_cast<std::size_t>(std::min<long>(p.samples, refine ? 4 * p.firstCheckpoint : p.samples)));
  }

  bool full() const { return static_cast<long>(out.points.size()) >= p.samples; }

  // One draw: `ql` set by the caller; true when collision-free (point appended).
  bool tryConfiguration() {
    if (out.attempts >= maxAttempts) {
      throw Error(d.file + ": limb '" + limb.name + "': only " + std::to_string(out.points.size()) + " of " +
                  std::to_string(out.attempts) + " sampled configurations are free of self-collision (" +
                  std::to_string(p.samples) + " wanted)");
    }
    if ((out.attempts & 15) == 0 && p.stop()) {
      if (progress) progress->finish(false);
      throw Interrupted("rom " + limb.name + ": stopped after " + std::to_string(out.points.size()) + " samples");
    }
    ++out.attempts;
    for (std::size_t i = 0; i < nj; ++i) q[limb.qIndices[i]] = ql[i];
    forwardKinematics(model, data, q);
    if (checkCollision && collision.collides(collisionModel, data)) {
      ++out.rejected;
      return false;
    }
    const Iso3 X_WL = data.X_WJ[static_cast<std::size_t>(rootJoint.parent)] * rootJoint.X_PJ;
    out.points.push_back(X_WL.inverse() * framePoint(data, limb.effectorFrame, limb.effectorOffset));
    if (refine) configs.insert(configs.end(), ql.begin(), ql.end());
    const long n = static_cast<long>(out.points.size());
    if (progress && (n & 255) == 0) progress->update(static_cast<double>(n));
    return true;
  }

  // Phase 1: uniform within the joint limits (all of it when convergence is 0).
  void sampleUniformly() {
    const long uniformTarget = refine ? std::min<long>(p.samples, std::max<long>(16, p.firstCheckpoint)) : p.samples;
    while (static_cast<long>(out.points.size()) < uniformTarget) {
      for (std::size_t i = 0; i < nj; ++i) ql[i] = rng.uniform(lo[i], hi[i]);
      tryConfiguration();
    }
  }

  // Support push (part of the refinement): the refinement's draws are local, and its rounds
  // stop while the hull of a many-jointed limb still grows slowly. Along each direction u of a
  // Fibonacci sphere, from the configuration of the point farthest along u, steepest ascent of
  // u . p(q): the gradient J^T u (J: the point's 3 x n Jacobian in L), a step of at most 0.2 rad
  // on a joint, clamped to the limits, halved when the point does not move out or the
  // configuration collides. No draw: the random stream is the refinement's.
  void push() {
    const int nd = p.supportDirections;
    for (int di = 0; di < nd && !full(); ++di) {
      const double z = 1.0 - (2.0 * di + 1.0) / nd;
      const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double phi = di * 2.399963229728653;  // golden angle
      const Vec3 u(r * std::cos(phi), r * std::sin(phi), z);
      std::array<std::size_t, kPushStarts> starts{};
      std::array<double, kPushStarts> extents;
      farthestAlong(u, starts, extents);
      for (std::size_t si = 0; si < kPushStarts && extents[si] > -HUGE_VAL; ++si) ascend(u, starts[si], extents[si]);
    }
  }

  // The farthest few samples along u (distinct starts: the extent has local maxima in
  // joint space where self-collision cuts the reachable set).
  void farthestAlong(const Vec3& u, std::array<std::size_t, kPushStarts>& starts,
                     std::array<double, kPushStarts>& extents) const {
    extents.fill(-HUGE_VAL);
    for (std::size_t i = 0; i < out.points.size(); ++i) {
      const double e = u.dot(out.points[i]);
      if (e <= extents.back()) continue;
      std::size_t k = kPushStarts - 1;
      for (; k > 0 && extents[k - 1] < e; --k) {
        extents[k] = extents[k - 1];
        starts[k] = starts[k - 1];
      }
      extents[k] = e;
      starts[k] = i;
    }
  }

  // Steepest ascent of u . p(q) from the configuration of sample `start`, at extent `reach`.
  void ascend(const Vec3& u, std::size_t start, double reach) {
    std::copy(configs.begin() + static_cast<long>(start * nj), configs.begin() + static_cast<long>((start + 1) * nj),
              best.begin());
    double step = 0.2;
    for (int it = 0; it < 24 && step >= 1e-3 && !full(); ++it) {
      for (std::size_t i = 0; i < nj; ++i) q[limb.qIndices[i]] = best[i];
      forwardKinematics(model, data, q);
      frameJacobian(model, data, limb.effectorFrame, J, limb.effectorOffset);
      const Iso3 X_WL = data.X_WJ[static_cast<std::size_t>(rootJoint.parent)] * rootJoint.X_PJ;
      const Vec3 uW = X_WL.linear() * u;
      double gmax = 0;
      for (std::size_t i = 0; i < nj; ++i) {
        gradient[i] = uW.dot(J.block<3, 1>(0, limb.vIndices[i]));
        gmax = std::max(gmax, std::abs(gradient[i]));
      }
      if (!(gmax > 1e-12)) break;
      for (std::size_t i = 0; i < nj; ++i) ql[i] = std::clamp(best[i] + step * gradient[i] / gmax, lo[i], hi[i]);
      const std::size_t n0 = out.points.size();
      if (tryConfiguration() && u.dot(out.points[n0]) > reach + 1e-9) {
        reach = u.dot(out.points[n0]);
        std::copy(ql.begin(), ql.end(), best.begin());
      } else {
        step *= 0.5;
      }
    }
  }

  // Phase 2 (refinement): the hull's vertices are the extreme samples; configurations drawn
  // around theirs (normal, sigma a share of each joint's range, shrinking each round) push the
  // hull outwards far faster than uniform draws, whose hull grows as n^(-1/2) towards its
  // limit. Rounds stop when the volume grew by less than `convergence` of itself.
  void refineHull() {
    std::vector<Vec3> hullPoints;
    std::vector<double> hullConfigs;
    long hulled = 0;
    double lastVolume = -1, sigma = 0.1;
    bool pushed = false;
    for (int round = 0; round < 64; ++round) {
      const long n = static_cast<long>(out.points.size());
      hullPoints.insert(hullPoints.end(), out.points.begin() + hulled, out.points.end());
      hullConfigs.insert(hullConfigs.end(), configs.begin() + hulled * static_cast<long>(nj), configs.end());
      hulled = n;
      const double v = hullVolume(hullPoints);
      out.checkpoints.emplace_back(n, v);
      if (lastVolume > 0 && v > 0 && (v - lastVolume) < p.convergence * v) {
        if (!pushed && p.supportDirections > 0 && static_cast<int>(nj) >= p.supportMinJoints && n < p.samples) {
          // Converged once: push the hull along the directions, then refine around its new
          // vertices from the first spread again, until a round grows it by little again.
          pushed = true;
          push();
          lastVolume = -1;
          sigma = 0.1;
          continue;
        }
        out.converged = true;
        break;
      }
      if (n >= p.samples || !(v > 0)) break;
      lastVolume = v;
      keepHullVertices(hullPoints, hullConfigs);
      drawAroundSeeds(hullConfigs, hullPoints.size(), sigma);
      sigma = std::max(0.01, 0.7 * sigma);
    }
  }

  // The hull of the points so far (in out.hull) and its volume; an empty hull, volume 0, when
  // they span none.
  double hullVolume(const std::vector<Vec3>& hullPoints) {
    double v = 0;
    try {
      out.hull = convexHull(hullPoints);
      v = out.hull.volume();
    } catch (const Error&) {
      out.hull = ConvexPolytope();
    }
    return v;
  }

  // Keep only the hull's vertices (with their configurations) as seeds: convexHull copies
  // its vertices exactly, found again by value.
  void keepHullVertices(std::vector<Vec3>& hullPoints, std::vector<double>& hullConfigs) const {
    std::vector<std::pair<std::array<double, 3>, std::size_t>> byValue;
    byValue.reserve(hullPoints.size());
    for (std::size_t i = 0; i < hullPoints.size(); ++i)
      byValue.push_back({{hullPoints[i].x(), hullPoints[i].y(), hullPoints[i].z()}, i});
    std::sort(byValue.begin(), byValue.end());
    std::vector<Vec3> seeds;
    std::vector<double> seedConfigs;
    for (const Vec3& x : out.hull.mesh.vertices) {
      const std::array<double, 3> key{x.x(), x.y(), x.z()};
      const auto it = std::lower_bound(byValue.begin(), byValue.end(), std::make_pair(key, std::size_t(0)));
      if (it == byValue.end() || it->first != key) continue;
      seeds.push_back(x);
      seedConfigs.insert(seedConfigs.end(), hullConfigs.begin() + static_cast<long>(it->second * nj),
                         hullConfigs.begin() + static_cast<long>((it->second + 1) * nj));
    }
    hullPoints = seeds;
    hullConfigs = seedConfigs;
  }

  // At most kMaxSeeds seeds a round, evenly spread over the vertices (in vertex order).
  void drawAroundSeeds(const std::vector<double>& seedConfigs, std::size_t seedCount, double sigma) {
    constexpr std::size_t kMaxSeeds = 512;
    const std::size_t stride = (seedCount + kMaxSeeds - 1) / kMaxSeeds;
    for (std::size_t s = 0; s < seedCount && !full(); s += stride)
      for (int k = 0; k < 4 && !full(); ++k) {
        for (std::size_t i = 0; i < nj; ++i)
          ql[i] = std::clamp(seedConfigs[s * nj + i] + sigma * (hi[i] - lo[i]) * rng.normal(), lo[i], hi[i]);
        tryConfiguration();
      }
  }

  // The counters, and the hull of all the points when the refinement did not converge.
  void finish() {
    if (progress) progress->finish();
    out.gjkTests = collision.gjkTests;
    out.hullTests = collision.hullTests;
    out.meshTests = collision.meshTests;
    if (!out.converged) {
      try {
        out.hull = convexHull(out.points);
      } catch (const Error& e) {
        throw Error(d.file + ": limb '" + limb.name + "': the effector points span no volume: " + e.what());
      }
      out.checkpoints.emplace_back(static_cast<long>(out.points.size()), out.hull.volume());
    }
  }
};

void checkRomParameters(const RomParameters& p) {
  if (p.samples <= 0)
    throw InputError("", "samples", "expected a number of samples > 0, got " + std::to_string(p.samples));
  if (p.faces < 4) throw InputError("", "faces", "expected at least 4 faces, got " + std::to_string(p.faces));
  if (!(p.convergence >= 0) || !std::isfinite(p.convergence))
    throw InputError("", "convergence", "expected a relative volume growth >= 0, got " + std::to_string(p.convergence));
}
}  // namespace

RomBuildResult buildRom(const RobotDescription& d, int limbIndex, const RomParameters& p) {
  checkRomParameters(p);
  Stopwatch sw;
  RomBuildResult out;
  RomSampler sampler(d, limbIndex, p, out);
  sampler.sampleUniformly();
  if (sampler.refine) sampler.refineHull();
  sampler.finish();
  out.rom = simplifyConvexHull(out.hull, {p.faces});
  out.seconds = sw.seconds();
  return out;
}

double romCoverage(const RobotDescription& d, int limbIndex, const RomParameters& p, const RomBuildResult& built,
                   long referenceSamples, ConvexPolytope* reference) {
  RomParameters r = p;
  r.samples = referenceSamples;
  r.convergence = 0;
  r.meshTest = MeshTest::Exact;
  r.seed = p.seed ^ 0x5eed0f0e11ce5eedULL;  // an independent stream
  r.maxAttemptsFactor = std::max<long>(p.maxAttemptsFactor, 50);
  RomBuildResult ref = buildRom(d, limbIndex, r);
  const double c = hullCoverage(built.hull, ref.hull);
  if (reference) *reference = std::move(ref.hull);
  return c;
}

ConvexPolytope loadRomMesh(const std::string& path) {
  const TriangleMesh mesh = loadMesh(path);
  try {
    return convexHull(mesh.vertices);
  } catch (const Error& e) {
    throw InputError(path, "", std::string("not a reachable volume (no interior): ") + e.what());
  }
}

std::uint64_t robotContentHash(const RobotDescription& d) {
  std::uint64_t h = fnv1a("acyclic-robot-content-v1\n");
  h = fnv1a(readFile(d.urdfPath), h);
  h = fnv1a(d.srdfPath.empty() ? std::string("-") : readFile(d.srdfPath), h);
  for (const RobotGeometry& g : d.collision.geometries()) {
    if (g.shape != GeometryShape::Mesh) continue;
    const auto& v = g.mesh.vertices;
    const auto& t = g.mesh.triangles;
    h = fnv1a(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(Vec3), h);
    for (const auto& tri : t) {
      const int idx[3] = {tri[0], tri[1], tri[2]};
      h = fnv1a(reinterpret_cast<const char*>(idx), sizeof idx, h);
    }
  }
  return h;
}

std::string romCacheKey(const RobotDescription& d, int limbIndex, const RomParameters& p) {
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  std::ostringstream os;
  os.precision(17);
  os << "acyclic-rom-v2-check" << kSamplingCheckVersion << "\n" << robotContentHash(d) << '\n';
  os << d.model.joint(limb.rootJoint).name << ' ' << d.model.frame(limb.effectorFrame).name << ' '
     << limb.effectorOffset.transpose() << '\n';
  for (int j : limb.joints)
    os << d.model.joint(j).name << ' ' << d.model.joint(j).lower << ' ' << d.model.joint(j).upper << '\n';
  os << d.defaultConfiguration().transpose() << '\n';
  os << p.samples << ' ' << p.seed << ' ' << p.faces << ' ' << p.selfCollision << ' ' << p.convergence << ' '
     << p.firstCheckpoint << ' ' << static_cast<int>(p.meshTest) << ' ' << p.maxAttemptsFactor << ' '
     << p.supportDirections << ' ' << p.supportMinJoints << '\n';
  const std::string text = os.str();
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a(text)));
  return buf;
}

std::string defaultRomCacheDir() {
  namespace fs = std::filesystem;
  if (const char* e = std::getenv("ACYCLIC_CACHE_DIR"); e && *e) return e;
  if (const char* e = std::getenv("XDG_CACHE_HOME"); e && *e) return (fs::path(e) / "acyclic" / "roms").string();
  if (const char* e = std::getenv("HOME"); e && *e) return (fs::path(e) / ".cache" / "acyclic" / "roms").string();
  std::error_code ec;
  return (fs::temp_directory_path(ec) / "acyclic" / "roms").string();
}

std::string romCachePath(const RobotDescription& d, int limbIndex, const RomParameters& p,
                         const std::string& cacheDir) {
  namespace fs = std::filesystem;
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  if (!limb.romPath.empty()) return "";
  const std::string dir = cacheDir.empty() ? defaultRomCacheDir() : cacheDir;
  return (fs::path(dir) / (romCacheKey(d, limbIndex, p) + ".obj")).string();
}

ConvexPolytope loadOrBuildRom(const RobotDescription& d, int limbIndex, const RomParameters& p,
                              const std::string& cacheDir) {
  namespace fs = std::filesystem;
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  if (!limb.romPath.empty()) return loadRomMesh(limb.romPath);
  const std::string file = romCachePath(d, limbIndex, p, cacheDir);
  const std::string dir = fs::path(file).parent_path().string();
  if (fileExists(file)) {
    try {
      ConvexPolytope rom = loadRomMesh(file);
      if (rom.vertexCount() >= 4) {
        ACYCLIC_DEBUG("rom " << limb.name << ": cache hit " << file);
        return rom;
      }
    } catch (const Error& e) {
      ACYCLIC_WARN("rom cache file " << file << " is unreadable, rebuilding: " << e.what());
    }
  }
  const RomBuildResult built = buildRom(d, limbIndex, p);  // Interrupted: nothing written
  ACYCLIC_DEBUG("rom " << limb.name << ": " << built.points.size() << " samples (" << built.rejected << " rejected), "
                       << (built.converged ? "converged" : "sample cap") << ", " << built.seconds << " s");
  std::error_code ec;
  fs::create_directories(dir, ec);
  try {
    // The description first (for `acyclic cache list`), then the mesh: a mesh is never present
    // without its description, and both are written atomically.
    std::ostringstream meta;
    meta << "kind rom\nrobot " << d.name << "\nlimb " << limb.name << "\nurdf " << d.urdfPath << "\nsamples "
         << built.points.size() << "\nconverged " << built.converged << "\nfaces " << built.rom.faceCount() << "\n";
    writeFileAtomic(fs::path(file).replace_extension(".meta").string(), meta.str());
    saveMesh(built.rom.mesh, file);
    return loadRomMesh(file);
  } catch (const Error& e) {
    ACYCLIC_WARN("cannot cache the rom of limb " << limb.name << " in " << dir << ": " << e.what());
    return roundedLikeFile(built.rom);
  }
}

ReachabilityVolumes loadOrBuildVolumes(const RobotDescription& d, const RomParameters& p, const std::string& cacheDir,
                                       int threads) {
  std::vector<ConvexPolytope> roms(d.limbs.size());
  parallelFor(static_cast<int>(d.limbs.size()), threads,
              [&](int k) { roms[static_cast<std::size_t>(k)] = loadOrBuildRom(d, k, p, cacheDir); });
  return ReachabilityVolumes(d, std::move(roms));
}

}  // namespace acyclic
