#include "acyclic/contact/state.hpp"

#include <algorithm>

#include "acyclic/robot/kinematics.hpp"

namespace acyclic {

const LimbContact* State::contact(int limb) const {
  for (const LimbContact& c : contacts)
    if (c.limb == limb) return &c;
  return nullptr;
}

void State::breakContact(int limb) {
  contacts.erase(std::remove_if(contacts.begin(), contacts.end(), [&](const LimbContact& c) { return c.limb == limb; }),
                 contacts.end());
  contactLimbs.erase(std::remove(contactLimbs.begin(), contactLimbs.end(), limb), contactLimbs.end());
  freeLimbs.erase(std::remove(freeLimbs.begin(), freeLimbs.end(), limb), freeLimbs.end());
  freeLimbs.push_back(limb);
}

void State::makeContact(const LimbContact& c) {
  contacts.erase(
      std::remove_if(contacts.begin(), contacts.end(), [&](const LimbContact& o) { return o.limb == c.limb; }),
      contacts.end());
  contacts.push_back(c);
  // Contacts sorted by limb: the same state gives the same contact list whatever the order of
  // creation (the queues keep the order).
  std::sort(contacts.begin(), contacts.end(),
            [](const LimbContact& a, const LimbContact& b) { return a.limb < b.limb; });
  contactLimbs.erase(std::remove(contactLimbs.begin(), contactLimbs.end(), c.limb), contactLimbs.end());
  contactLimbs.push_back(c.limb);
  freeLimbs.erase(std::remove(freeLimbs.begin(), freeLimbs.end(), c.limb), freeLimbs.end());
}

RootConfiguration rootOf(const RobotDescription& d, const VecX& q) {
  RootConfiguration r;
  const Iso3 X = rootPlacement(d.model, q);
  r.position = X.translation();
  r.orientation = Quat(X.linear()).normalized();
  r.extraJoints.resize(static_cast<Eigen::Index>(d.extraRootJoints.size()));
  for (std::size_t e = 0; e < d.extraRootJoints.size(); ++e)
    r.extraJoints[static_cast<Eigen::Index>(e)] = q[d.model.joint(d.extraRootJoints[e]).idxQ];
  return r;
}

void setRoot(const RobotDescription& d, const RootConfiguration& root, VecX& q) {
  setRootPlacement(d.model, q, root.placement());
  const auto n = std::min<std::size_t>(d.extraRootJoints.size(), static_cast<std::size_t>(root.extraJoints.size()));
  for (std::size_t e = 0; e < n; ++e)
    q[d.model.joint(d.extraRootJoints[e]).idxQ] = root.extraJoints[static_cast<Eigen::Index>(e)];
}

}  // namespace acyclic
