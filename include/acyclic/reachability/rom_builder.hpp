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

#include "acyclic/reachability/convex_hull.hpp"
#include "acyclic/reachability/reachability_volumes.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

struct RomParameters {
  long samples = 100000;      ///< valid (collision-free) limb configurations; the paper's ~100000
  int faces = 38;             ///< face bound of the simplified hull; the paper's 38 for HRP-2
  std::uint64_t seed = 0;     ///< seeds the core Rng drawing the configurations
  bool selfCollision = true;  ///< reject samples where the limb hits the robot (reference posture)
  /// Give up when fewer than samples valid configurations are found in maxAttemptsFactor *
  /// samples draws.
  long maxAttemptsFactor = 50;
  bool progress = false;  ///< core Progress on a terminal
};

struct RomBuildResult {
  std::string limb;
  std::vector<Vec3> points;  ///< effector points in the limb-root frame (size = samples)
  ConvexPolytope hull;       ///< their convex hull
  ConvexPolytope rom;        ///< the simplified hull (inside `hull`)
  long attempts = 0;         ///< configurations drawn
  long rejected = 0;         ///< of which in self-collision
  double seconds = 0;        ///< sampling + hull + simplification
};

/// Builds W^k of limb `limb` (index in description.limbs).
/// @throws InputError naming `samples` / `faces` for samples <= 0 or faces < 4, and Error when
/// too few collision-free configurations are found or the points span no volume.
RomBuildResult buildRom(const RobotDescription& description, int limb, const RomParameters& parameters);

/// Loads a ROM mesh (OBJ/STL/...) and returns the convex hull of its vertices (a user mesh
/// that is not convex is replaced by its hull). @throws InputError naming the file.
ConvexPolytope loadRomMesh(const std::string& path);

/// The cache key of a built ROM: a 64-bit FNV-1a hash of the URDF contents, the limb's
/// description (root joint, effector frame and offset, joint limits), the reference
/// posture, the samples, seed and faces; as 16 hex digits.
std::string romCacheKey(const RobotDescription& description, int limb, const RomParameters& parameters);

/// Default cache folder: $ACYCLIC_CACHE_DIR, else $XDG_CACHE_HOME/acyclic/roms, else
/// $HOME/.cache/acyclic/roms, else the system temporary folder + acyclic/roms.
std::string defaultRomCacheDir();

/// W^k of a limb for the planner: the user's mesh when the description gives `limbs[i].rom`;
/// otherwise the cached `<cacheDir>/<robot>_<limb>_<key>.obj` when present and readable;
/// otherwise built with buildRom and written to the cache atomically (a missing, stale or
/// corrupt cache file is rebuilt). The returned polytope is always the one read back from
/// the file's vertices, so a fresh build and a cache hit give identical volumes.
/// @param cacheDir empty: defaultRomCacheDir().
ConvexPolytope loadOrBuildRom(const RobotDescription& description, int limb, const RomParameters& parameters,
                              const std::string& cacheDir = "");

/// All limbs through loadOrBuildRom, then ReachabilityVolumes.
ReachabilityVolumes loadOrBuildVolumes(const RobotDescription& description, const RomParameters& parameters,
                                       const std::string& cacheDir = "");

}  // namespace acyclic
