#pragma once
/// @file
/// A guide that sees the terrain (issue 17; docs/reachability.md, "Root orientation from the
/// terrain"): the root orientation of a sampled guide state projected onto the supports under
/// the limbs. For each leg (a planned limb with a surface filter), the nearest usable surface
/// point to where the leg's effector is in the reference posture; with three or more such
/// points, the plane fitted through them (least squares) gives the trunk's up axis, and the
/// sampled roll and pitch are replaced by that plane's (yaw kept, clamped to the rpy bounds).
/// So on a ramp the trunk is tilted like the ramp, on flat ground it is level. With fewer than
/// three supports found (bipeds, or nothing underneath) the sample is left as it is.
///
/// The paper samples the root orientation uniformly within bounds (Section IV) and leaves
/// the trunk's tilt to the reachability condition; this is a projection of the sample, as
/// hpp-rbprm's later versions do for their quadrupeds. Scratch inside: one per planning thread.
#include <memory>
#include <vector>

#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/root_configuration.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

class TerrainOrientation {
 public:
  /// @param limbs the planned limbs; those whose filter (indexed like the robot's limbs) is
  /// narrower than pi count as legs. `rpyLower` / `rpyUpper` clamp the projected roll, pitch.
  TerrainOrientation(const RobotDescription& description, const Scene& scene, const std::vector<int>& limbs,
                     const std::vector<SurfaceFilter>& filters, const Vec3& rpyLower, const Vec3& rpyUpper);
  ~TerrainOrientation();
  /// Replaces r's roll and pitch by the supports' (when three or more are found). @return
  /// whether it did.
  bool project(RootConfiguration& r);
  /// The number of legs used (0 when fewer than three: project() never changes anything).
  int legs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_;
};

}  // namespace acyclic
