#pragma once
/// @file
/// The volumes of the reachability condition (paper Section IV, eq. 5): the trunk volume W0
/// (boxes rigidly attached to the root, scaled by s about each box's centre when checked) and
/// one reachable workspace W^k per limb (a convex polytope in the limb-root frame, paper
/// Appendix A, built by RomBuilder or supplied by the user).
///
/// Frames: R is the root body (joint 0); L_k, the limb-root frame of limb k, is the frame of
/// the limb's root joint at zero joint value, X_PL = joint(rootJoint).X_PJ on its parent body
/// P. W^k moves with the root and the extra root joints: X_WL = X_WR * X_RP(r, reference) *
/// X_PL, where the joints between R and P take the extra-root-joint values r when they are
/// extra root joints and their reference-posture values otherwise.
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/reachability/convex_hull.hpp"
#include "acyclic/reachability/root_configuration.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

/// A joint between the root body and a body carried by it, as needed to place W^k or a W0 box.
struct ChainJoint {
  int joint = -1;
  JointType type = JointType::Revolute;
  Iso3 X_PJ = Iso3::Identity();
  Vec3 axis = Vec3::UnitZ();
  int extraIndex = -1;     ///< index in the extra root joints, -1: fixed at `reference`
  double reference = 0.0;  ///< value in the default posture
};

/// X_RJ of the chain's last body for extra-root-joint values r (the other joints at their
/// reference values).
Iso3 chainPlacement(const std::vector<ChainJoint>& chain, const ExtraRootJoints& r);

/// W0: boxes in the root frame (RobotDescription::trunkVolume), unscaled. A box on a body
/// below an extra root joint (HRP-2's chest and head below CHEST_JOINT0/1) moves with it:
/// X_RB(r) = X_RJ(r) * X_JB, X_JB fixed from the default posture.
struct TrunkVolume {
  std::vector<TrunkBox> boxes;
  /// Per box: the joints from R (excluded) to the box's body (included), root first; empty
  /// when none of them is an extra root joint (the box is rigid in R).
  std::vector<std::vector<ChainJoint>> chains;
  std::vector<Iso3> X_JB;  ///< per box, in its body's frame (used with a non-empty chain)
  /// The boxes scaled by s about their centres (s > 0; the paper uses 1.2 for HRP-2).
  std::vector<TrunkBox> scaled(double s) const;
  /// X_RB of box i for extra-root-joint values r.
  Iso3 boxInRoot(std::size_t i, const ExtraRootJoints& r) const {
    return chains[i].empty() ? boxes[i].X_RB : chainPlacement(chains[i], r) * X_JB[i];
  }
};

/// W^k of one limb.
struct LimbVolume {
  std::string limb;
  int limbIndex = -1;             ///< index in RobotDescription::limbs
  ConvexPolytope rom;             ///< in the limb-root frame L
  std::vector<ChainJoint> chain;  ///< joints from R (excluded) to P (included), root first
  Iso3 X_PL = Iso3::Identity();

  /// X_RL for extra-root-joint values r (size = number of extra root joints).
  Iso3 limbRootInRoot(const ExtraRootJoints& r) const;
};

/// W0 and every W^k of a robot (immutable once built; checkers hold a const reference).
class ReachabilityVolumes {
 public:
  ReachabilityVolumes() = default;
  /// @param roms one per limb of `description`, in its limb order, in each limb-root frame.
  /// @throws InputError when the count differs or a ROM is empty.
  ReachabilityVolumes(const RobotDescription& description, std::vector<ConvexPolytope> roms);

  const TrunkVolume& trunk() const { return trunk_; }
  const std::vector<LimbVolume>& limbs() const { return limbs_; }
  const LimbVolume& limb(int k) const { return limbs_.at(static_cast<std::size_t>(k)); }
  int limbCount() const { return static_cast<int>(limbs_.size()); }
  /// @throws InputError("", "limbs", "unknown limb 'X' (known: ...)").
  int limbIndex(const std::string& name) const;
  int extraJointCount() const { return extraJoints_; }

  /// X_WL of limb k for the root configuration q0.
  Iso3 limbRootPlacement(int k, const RootConfiguration& q0) const {
    return q0.placement() * limbs_[static_cast<std::size_t>(k)].limbRootInRoot(q0.extraJoints);
  }

 private:
  TrunkVolume trunk_;
  std::vector<LimbVolume> limbs_;
  int extraJoints_ = 0;
};

/// The chain placing limb `limb`'s root frame (exposed for RomBuilder and tests).
std::vector<ChainJoint> limbRootChain(const RobotDescription& description, int limb, Iso3& X_PL);
/// The joints from the root body (excluded) to body `joint` (included), root first.
std::vector<ChainJoint> bodyChain(const RobotDescription& description, int joint);

}  // namespace acyclic
