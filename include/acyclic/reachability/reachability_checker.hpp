#pragma once
/// @file
/// The reachability condition of the paper (Section IV, eq. 5): a root configuration q0 is
/// valid iff the trunk volume W0 scaled by s is collision-free with the scene AND the limb
/// volumes W^k(q0) touch the scene (by default at least one limb; optionally all of a list of
/// required limbs), each limb only on the contact surfaces its filter accepts (e.g. legs on
/// surfaces within 45 degrees of horizontal).
///
/// Implementation: W0 boxes and each W^k are solids (an obstacle triangle lying entirely
/// inside a limb volume counts as touching). A check places them and walks the obstacles'
/// OBBRSS trees with FCL's OBB overlap test, and libccd's MPR intersection test (what FCL's
/// libccd solver runs for a shape-triangle query) at the leaves: the same answers as the
/// scene's collide() with fcl::Boxd / fcl::Convexd (tested), without FCL's per-call fitting
/// of a bounding volume to the query shape and its per-triangle allocations. W0 boxes are
/// tested obstacle by obstacle after an AABB test; limb volumes against one obstacle merging
/// the triangles their surface filter accepts (built once per filter), so the first
/// intersecting triangle decides. With a reused checker and result a check allocates nothing
/// (tested by counting operator new).
///
/// Threads: a checker is per-caller scratch (like RobotData); build one per thread over the
/// same immutable ReachabilityVolumes and Scene. After editing the scene call refresh().
#include <fcl/geometry/shape/box.h>

#include <memory>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/reachability/reachability_volumes.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/surface_filter.hpp"

namespace acyclic {

namespace detail {
struct ShapeBox;
}

struct ReachabilityRequest {
  double scale = 1.2;  ///< s of eq. 5 (W0 scaled about each box centre); the paper's 1.2 for HRP-2
  /// Limbs (indices of ReachabilityVolumes::limbs) that must all touch; empty: at least one
  /// limb must touch.
  std::vector<int> requiredLimbs;
  /// Per-limb surface filters, indexed like the limbs; empty (or shorter): any contact surface.
  std::vector<SurfaceFilter> filters;
  /// Evaluate the trunk and every limb even once the answer is known (for diagnostics);
  /// false stops at the first decisive test.
  bool exhaustive = false;
};

struct ReachabilityResult {
  bool valid = false;
  bool trunkCollision = false;  ///< W0_s hits an obstacle
  int trunkBox = -1;            ///< first colliding box (index in TrunkVolume::boxes)
  int trunkObstacle = -1;       ///< obstacle (Scene index) it hits
  /// Per limb: 1 when tested and touching an accepted surface; see limbTested.
  std::vector<char> limbTouches;
  std::vector<char> limbTested;
  /// Per limb: an obstacle and triangle touched on an accepted surface (-1 if none).
  std::vector<int> limbObstacle, limbTriangle;
  /// "valid", "trunk collision", "no limb touches a usable surface",
  /// "required limb LIMB touches no usable surface".
  std::string reason() const;
  /// Indices of the limbs tested and touching nothing (for diagnostics).
  std::vector<int> limbsTouchingNothing() const;
  int requiredLimbFailed = -1;  ///< the first required limb that touches nothing
};

class ReachabilityChecker {
 public:
  /// Builds the FCL objects. `volumes` and `scene` must outlive the checker.
  ReachabilityChecker(const ReachabilityVolumes& volumes, const Scene& scene);
  ~ReachabilityChecker();
  ReachabilityChecker(const ReachabilityChecker&) = delete;
  ReachabilityChecker& operator=(const ReachabilityChecker&) = delete;

  /// Evaluates eq. 5 for q0. @return result.valid.
  /// @throws InputError for a non-positive scale, an unknown required limb or a wrong number
  /// of extra root joints (misuse, checked cheaply).
  bool check(const RootConfiguration& q0, const ReachabilityRequest& request, ReachabilityResult& result);
  /// Only the trunk part: is W0_s(q0) collision-free?
  bool trunkFree(const RootConfiguration& q0, double scale);
  /// Only the limb part: does W^k(q0) touch a surface accepted by `filter`?
  bool limbTouches(int limb, const RootConfiguration& q0, const SurfaceFilter& filter = {});

  /// Re-reads the scene (obstacles added, removed or moved) before the next check.
  void refresh();

  const ReachabilityVolumes& volumes() const { return volumes_; }
  const Scene& scene() const { return scene_; }
  long checks() const { return checks_; }

 private:
  void setScale(double s);
  bool limbTest(int limb, const Iso3& X_WR, const RootConfiguration& q0, const SurfaceFilter& filter, int& obstacle,
                int& triangle);

  const ReachabilityVolumes& volumes_;
  const Scene& scene_;
  double scale_ = -1;
  std::vector<std::shared_ptr<fcl::Boxd>> boxes_;
  std::vector<detail::ShapeBox> limbBounds_;  // their boxes in that frame
  std::vector<Vec3> limbCentres_;             // vertex centroids (interior points)
  // The contact surfaces a filter accepts, as a scene of their own: one obstacle holding the
  // accepted triangles of every small contact obstacle (world frame; the large ones are
  // tested in place, `large`). One collision query against
  // it, stopping at the first hit, is exact (no hit on a rejected triangle can hide an
  // accepted one). Built on first use of a filter and after refresh().
  struct FilteredSurfaces {
    SurfaceFilter filter;
    Scene scene;
    std::vector<std::pair<int, int>> source;  ///< merged triangle -> (scene obstacle, triangle)
    std::vector<int> large;                   ///< large contact obstacles, tested in place
  };
  std::unique_ptr<FilteredSurfaces> merge(const SurfaceFilter& filter, bool contactOnly) const;
  const FilteredSurfaces& surfaces(const SurfaceFilter& filter);
  const FilteredSurfaces& obstacles();      // every obstacle merged, for W0
  int trunkHit(int box, const Iso3& X_WB);  // obstacle hit by a W0 box, -1 if none
  std::vector<std::unique_ptr<FilteredSurfaces>> surfaces_;
  std::vector<const FilteredSurfaces*> lastSurfaces_;  // per limb, to skip the lookup
  std::vector<int> stack_;
  long checks_ = 0;
};

}  // namespace acyclic
