#pragma once
/// @file
/// The sampling check of ROM and sample-database construction (paper App. A, Sec. V-C): does
/// one limb, moved away from the reference posture while the rest of the robot stays in it,
/// collide with the robot? Built once per limb, it is fast by design:
/// - only the pairs the limb can change are tested: self-collision pairs of the robot's
///   collision model (RobotCollisionModel::selfCollisionPairs: adjacent bodies and SRDF pairs
///   already removed) with at least one geometry on the limb's subtree (the limb's bodies and
///   everything below them), precomputed;
/// - the geometries that do not move with the limb are placed once (reference posture) and
///   their world bounding boxes computed once;
/// - a mesh geometry is first tested through its convex hull, a primitive as itself, with a
///   boolean GJK of this project (src/reachability/convex_gjk.hpp) that answers "apart" only with
///   a separating direction and walks a hull's edge graph for its support (FCL 0.7's GJK scans
///   every vertex: 40 us per test on a Talos link): the hull contains the mesh, so hulls apart
///   means meshes apart, which is the usual answer;
/// - what it cannot prove apart goes to FCL: a primitive pair to FCL's shape test, a mesh pair
///   to the meshes themselves (MeshTest::Exact: the mesh-mesh verdict, only faster), or the
///   sample is rejected at once (MeshTest::Hull: conservative, the kept samples are
///   collision-free with the true meshes, a few free ones are lost).
/// The model part is immutable; a LimbSelfCollisionData per thread holds the placed objects.
/// The check itself allocates nothing; FCL's narrow phase may (measured: 92 allocations over
/// 300 HRP-2 leg checks).
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <memory>
#include <utility>
#include <vector>

#include "acyclic/reachability/rom_parameters.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/robot/self_collision.hpp"

namespace acyclic {

class ConvexSupport;  // src/reachability/convex_gjk.hpp

/// Version of the sampling check's verdicts, part of the ROM and sample-database cache keys.
/// 3: mesh pairs the GJK proof cannot separate go to the meshes directly (FCL's GJK on the
/// hulls missed touching hulls of meshes that collide).
inline constexpr int kSamplingCheckVersion = 3;

/// The hulls (and GJK supports) of a robot's geometries for the sampling check, each computed
/// once on first use and then shared by every limb's model, the ROMs' and the databases' (qhull
/// on the meshes is a tenth of a cold set-up otherwise). Thread-safe; holds a reference to the
/// description, which must outlive it.
class SamplingHullCache {
 public:
  explicit SamplingHullCache(const RobotDescription& description);
  ~SamplingHullCache();
  SamplingHullCache(const SamplingHullCache&) = delete;
  SamplingHullCache& operator=(const SamplingHullCache&) = delete;

  struct Entry {
    std::shared_ptr<fcl::CollisionGeometryd> hull;  ///< Convexd of a mesh (null: flat mesh, or a primitive)
    std::shared_ptr<const ConvexSupport> support;   ///< null for a flat mesh
  };
  const Entry& get(int geometry) const;
  const RobotDescription& description() const { return *description_; }

 private:
  struct Slot;
  const RobotDescription* description_;
  std::unique_ptr<Slot[]> slots_;
};

/// `cache` when it belongs to `description`, else null (the build then computes its hulls).
inline const SamplingHullCache* hullsFor(const std::shared_ptr<const SamplingHullCache>& cache,
                                         const RobotDescription& description) {
  return cache && &cache->description() == &description ? cache.get() : nullptr;
}

class LimbSelfCollisionModel {
 public:
  /// @param reference the configuration of the rest of the robot (usually the default posture).
  /// @param hulls shared hulls of `description`'s geometries (null: computed here).
  LimbSelfCollisionModel(const RobotDescription& description, int limb, const VecX& reference,
                         MeshTest meshTest = MeshTest::Exact, const SamplingHullCache* hulls = nullptr);

  struct Geometry {
    int id = -1;                                    ///< RobotCollisionModel geometry id
    bool moving = false;                            ///< on the limb's subtree
    bool mesh = false;                              ///< a mesh with a separate hull
    std::shared_ptr<fcl::CollisionGeometryd> hull;  ///< Convexd of a mesh, else the geometry itself
    /// The support function of the hull (or primitive) for the first, proof-only stage (null
    /// for a degenerate mesh).
    std::shared_ptr<const ConvexSupport> support;
    Iso3 X_WG = Iso3::Identity();  ///< reference placement (static geometries)
  };
  /// Geometries used by some pair, moving ones first.
  const std::vector<Geometry>& geometries() const { return geometries_; }
  /// Pairs to test, as indices into geometries() (first moving).
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  /// Pairs of the robot's model involving the limb, i.e. pairs().size().
  int pairCount() const { return static_cast<int>(pairs_.size()); }
  MeshTest meshTest() const { return meshTest_; }
  const RobotDescription& description() const { return *description_; }

 private:
  friend struct LimbSelfCollisionData;
  const RobotDescription* description_;
  std::vector<Geometry> geometries_;
  std::vector<std::pair<int, int>> pairs_;
  int moving_ = 0;
  MeshTest meshTest_;
};

/// Per-thread scratch of a LimbSelfCollisionModel.
struct LimbSelfCollisionData {
  explicit LimbSelfCollisionData(const LimbSelfCollisionModel& model);
  /// True when the limb collides with the robot at the placement of `kinematics` (forward
  /// kinematics of a configuration equal to the model's reference outside the limb's subtree).
  bool collides(const LimbSelfCollisionModel& model, const RobotData& kinematics);

  std::vector<fcl::CollisionObjectd> hulls;   ///< per model geometry, placed in the world
  std::vector<int> hints;                     ///< per pair, both sides' last support vertices
  std::vector<fcl::CollisionObjectd> meshes;  ///< per model geometry (the exact geometry)
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  long gjkTests = 0, hullTests = 0, meshTests = 0;  ///< narrow-phase calls made (statistics)
};

}  // namespace acyclic
