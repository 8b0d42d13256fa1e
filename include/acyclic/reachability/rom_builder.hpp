#pragma once
/// @file
/// Building the limb reachable workspaces W^k from the URDF (paper Appendix A): sample valid
/// limb configurations (uniform within joint limits, the rest of the robot in its reference
/// posture, rejecting samples where the limb collides with the robot), take the effector
/// points in the limb-root frame, compute their convex hull and simplify it conservatively to
/// a bounded number of faces. Also a cache of built ROMs on disk and the loading of
/// user-supplied ROM meshes.
#include <cstdint>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/reachability/convex_hull.hpp"
#include "acyclic/reachability/limb_self_collision.hpp"
#include "acyclic/reachability/reachability_volumes.hpp"
#include "acyclic/reachability/rom_parameters.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

struct RomBuildResult {
  std::string limb;
  std::vector<Vec3> points;  ///< effector points in the limb-root frame (the valid samples drawn)
  ConvexPolytope hull;       ///< their convex hull
  ConvexPolytope rom;        ///< the simplified hull (inside `hull`)
  long attempts = 0;         ///< configurations drawn
  long rejected = 0;         ///< of which in self-collision
  bool converged = false;    ///< stopped by the convergence criterion before `samples`
  std::vector<std::pair<long, double>> checkpoints;  ///< (valid samples, hull volume) before each refinement round
  int pairs = 0;                                     ///< self-collision pairs tested per sample (limb's)
  long gjkTests = 0, hullTests = 0, meshTests = 0;   ///< narrow-phase calls (GJK proofs, FCL hulls, FCL meshes)
  double seconds = 0;                                ///< sampling + hull + simplification
};

/// Builds W^k of limb `limb` (index in description.limbs).
/// @throws InputError naming `samples` / `faces` for samples <= 0 or faces < 4, and Error when
/// too few collision-free configurations are found or the points span no volume.
RomBuildResult buildRom(const RobotDescription& description, int limb, const RomParameters& parameters);

/// Loads a ROM mesh (OBJ/STL/...) and returns the convex hull of its vertices (a user mesh
/// that is not convex is replaced by its hull). @throws InputError naming the file.
ConvexPolytope loadRomMesh(const std::string& path);

/// ROM quality (docs/reachability.md): the share of the volume of a reference hull, built from
/// `referenceSamples` configurations (exact mesh tests, no early stop, an independent seed),
/// that `built.hull` covers (hullCoverage). Also returns the reference hull when asked.
double romCoverage(const RobotDescription& description, int limb, const RomParameters& parameters,
                   const RomBuildResult& built, long referenceSamples = 1000000, ConvexPolytope* reference = nullptr);

/// 64-bit FNV-1a over the robot's content, not its names: the URDF and SRDF texts and every
/// collision mesh as loaded (vertices after scaling, triangles). Part of the ROM and sample
/// cache keys.
std::uint64_t robotContentHash(const RobotDescription& description);

/// The cache key of a built ROM: a 64-bit FNV-1a hash of robotContentHash, the limb's
/// definition (root joint, effector frame and offset, joint limits; not its name), the reference
/// posture, and every RomParameters field that changes the result; as 16 hex digits.
std::string romCacheKey(const RobotDescription& description, int limb, const RomParameters& parameters);

/// Default cache folder: $ACYCLIC_CACHE_DIR, else $XDG_CACHE_HOME/acyclic/roms, else
/// $HOME/.cache/acyclic/roms, else the system temporary folder + acyclic/roms.
std::string defaultRomCacheDir();

/// W^k of a limb for the planner: the user's mesh when the description gives `limbs[i].rom`;
/// otherwise the cached `<cacheDir>/<key>.obj` when present and readable (with `<key>.meta`, a
/// text file naming the robot and limb for `acyclic cache list`);
/// otherwise built with buildRom and written to the cache atomically (a missing, stale or
/// corrupt cache file is rebuilt). The returned polytope is always the one read back from
/// the file's vertices, so a fresh build and a cache hit give identical volumes.
/// @param cacheDir empty: defaultRomCacheDir().
ConvexPolytope loadOrBuildRom(const RobotDescription& description, int limb, const RomParameters& parameters,
                              const std::string& cacheDir = "");

/// All limbs through loadOrBuildRom (in parallel on `threads` threads, 0: the hardware's; the
/// result does not depend on it), then ReachabilityVolumes.
ReachabilityVolumes loadOrBuildVolumes(const RobotDescription& description, const RomParameters& parameters,
                                       const std::string& cacheDir = "", int threads = 1);

/// The ROM cache file of a limb (whether or not it exists); "" for a limb with a user mesh.
std::string romCachePath(const RobotDescription& description, int limb, const RomParameters& parameters,
                         const std::string& cacheDir = "");

}  // namespace acyclic
