#include "acyclic/reachability/rom_builder.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/mesh.hpp"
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
}  // namespace

RomBuildResult buildRom(const RobotDescription& d, int limbIndex, const RomParameters& p) {
  if (p.samples <= 0)
    throw InputError("", "samples", "expected a number of samples > 0, got " + std::to_string(p.samples));
  if (p.faces < 4) throw InputError("", "faces", "expected at least 4 faces, got " + std::to_string(p.faces));
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  const RobotModel& model = d.model;
  Stopwatch sw;
  RomBuildResult out;
  out.limb = limb.name;

  RobotData data(model);
  RobotCollisionData cdata(d.collision);
  VecX q = d.defaultConfiguration();
  // Every body below the limb's root joint moves with the limb (grippers, toes, ...).
  const std::vector<int> geometries = d.collision.geometriesOfJoints(model.subtree(limb.rootJoint));
  SelfCollisionRequest sreq;
  sreq.geometries = &geometries;
  SelfCollisionResult sres;
  std::vector<double> lo(limb.joints.size()), hi(limb.joints.size());
  for (std::size_t i = 0; i < limb.joints.size(); ++i) sampleRange(model.joint(limb.joints[i]), lo[i], hi[i]);
  const Joint& rootJoint = model.joint(limb.rootJoint);

  Rng rng(p.seed);
  Progress progress("rom " + limb.name, p.samples);
  const long maxAttempts = std::max<long>(p.samples, p.samples * std::max<long>(1, p.maxAttemptsFactor));
  out.points.reserve(static_cast<std::size_t>(p.samples));
  while (static_cast<long>(out.points.size()) < p.samples) {
    if (out.attempts >= maxAttempts) {
      throw Error(d.file + ": limb '" + limb.name + "': only " + std::to_string(out.points.size()) + " of " +
                  std::to_string(out.attempts) + " sampled configurations are free of self-collision (" +
                  std::to_string(p.samples) + " wanted)");
    }
    ++out.attempts;
    for (std::size_t i = 0; i < limb.joints.size(); ++i) q[limb.qIndices[i]] = rng.uniform(lo[i], hi[i]);
    forwardKinematics(model, data, q);
    if (p.selfCollision && !geometries.empty()) {
      cdata.update(model, d.collision, data);
      selfCollision(model, d.collision, cdata, sreq, sres);
      if (sres.collision) {
        ++out.rejected;
        continue;
      }
    }
    const Iso3 X_WL = data.X_WJ[static_cast<std::size_t>(rootJoint.parent)] * rootJoint.X_PJ;
    out.points.push_back(X_WL.inverse() * framePoint(data, limb.effectorFrame, limb.effectorOffset));
    if (p.progress && out.points.size() % 1024 == 0) progress.update(static_cast<long>(out.points.size()));
  }
  progress.finish();
  try {
    out.hull = convexHull(out.points);
  } catch (const Error& e) {
    throw Error(d.file + ": limb '" + limb.name + "': the effector points span no volume: " + e.what());
  }
  out.rom = simplifyConvexHull(out.hull, {p.faces});
  out.seconds = sw.seconds();
  return out;
}

ConvexPolytope loadRomMesh(const std::string& path) {
  const TriangleMesh mesh = loadMesh(path);
  try {
    return convexHull(mesh.vertices);
  } catch (const Error& e) {
    throw InputError(path, "", std::string("not a reachable volume (no interior): ") + e.what());
  }
}

std::string romCacheKey(const RobotDescription& d, int limbIndex, const RomParameters& p) {
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  std::ostringstream os;
  os.precision(17);
  os << "acyclic-rom-v1\n" << readFile(d.urdfPath) << '\n';
  if (!d.srdfPath.empty()) os << readFile(d.srdfPath) << '\n';
  os << limb.name << ' ' << d.model.joint(limb.rootJoint).name << ' ' << d.model.frame(limb.effectorFrame).name << ' '
     << limb.effectorOffset.transpose() << '\n';
  for (int j : limb.joints)
    os << d.model.joint(j).name << ' ' << d.model.joint(j).lower << ' ' << d.model.joint(j).upper << '\n';
  os << d.defaultConfiguration().transpose() << '\n';
  os << p.samples << ' ' << p.seed << ' ' << p.faces << ' ' << p.selfCollision << '\n';
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a 64
  for (unsigned char c : os.str()) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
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

ConvexPolytope loadOrBuildRom(const RobotDescription& d, int limbIndex, const RomParameters& p,
                              const std::string& cacheDir) {
  namespace fs = std::filesystem;
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  if (!limb.romPath.empty()) return loadRomMesh(limb.romPath);
  const std::string dir = cacheDir.empty() ? defaultRomCacheDir() : cacheDir;
  const std::string file =
      (fs::path(dir) / (d.name + "_" + limb.name + "_" + romCacheKey(d, limbIndex, p) + ".obj")).string();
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
  ACYCLIC_INFO("rom " << limb.name << ": building (" << p.samples << " samples, " << p.faces << " faces)");
  const RomBuildResult built = buildRom(d, limbIndex, p);
  std::error_code ec;
  fs::create_directories(dir, ec);
  try {
    saveMesh(built.rom.mesh, file);
    return loadRomMesh(file);
  } catch (const Error& e) {
    ACYCLIC_WARN("cannot cache the rom of limb " << limb.name << " in " << dir << ": " << e.what());
    return roundedLikeFile(built.rom);
  }
}

ReachabilityVolumes loadOrBuildVolumes(const RobotDescription& d, const RomParameters& p, const std::string& cacheDir) {
  std::vector<ConvexPolytope> roms;
  for (std::size_t k = 0; k < d.limbs.size(); ++k) roms.push_back(loadOrBuildRom(d, static_cast<int>(k), p, cacheDir));
  return ReachabilityVolumes(d, std::move(roms));
}

}  // namespace acyclic
