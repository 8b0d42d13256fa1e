#pragma once
/// @file
/// A whole-body state of the contact sequence (paper Section V-B): the root configuration, the
/// full configuration q, the active contacts, the FIFO queues of free limbs and of limbs in
/// contact (oldest first, as Algorithms 2 and 3 consume them), the COM and the robustness of
/// its static equilibrium (LP (10) b0, and r = k b0 compared with the problem's threshold).
#include <deque>
#include <vector>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/reachability/root_configuration.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

struct State {
  RootConfiguration root;             ///< root placement + extra root joints (matches q)
  VecX q;                             ///< full configuration, robot model layout (size nq)
  std::vector<LimbContact> contacts;  ///< active contacts, one per limb in contact
  std::deque<int> freeLimbs;          ///< planned limbs without contact, longest free first
  std::deque<int> contactLimbs;       ///< limbs in contact, oldest contact first
  Vec3 com = Vec3::Zero();            ///< whole-body COM (world)
  double b0 = 0;                      ///< LP (10) robustness [N], unit generators
  double robustness = 0;              ///< r = k b0 [N]
  /// Limb (index in RobotDescription::limbs) whose contact broke / was made coming from the
  /// previous state, -1 for none (the same limb for a repositioned contact).
  int broke = -1, made = -1;

  /// The contact of a limb, nullptr when the limb is free.
  const LimbContact* contact(int limb) const;
  bool inContact(int limb) const { return contact(limb) != nullptr; }
  /// Removes the limb's contact; the limb joins the back of the free queue.
  void breakContact(int limb);
  /// Adds (or replaces) the limb's contact; the limb joins the back of the contact queue and
  /// leaves the free queue.
  void makeContact(const LimbContact& contact);
};

/// The root configuration of a full configuration (root placement + the description's extra
/// root joints, in their order).
RootConfiguration rootOf(const RobotDescription& description, const VecX& q);
/// Writes a root configuration (placement and extra root joints) into q.
void setRoot(const RobotDescription& description, const RootConfiguration& root, VecX& q);

}  // namespace acyclic
