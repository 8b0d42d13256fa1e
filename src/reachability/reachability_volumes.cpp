#include "acyclic/reachability/reachability_volumes.hpp"

#include <algorithm>

#include "acyclic/core/error.hpp"

namespace acyclic {

std::vector<TrunkBox> TrunkVolume::scaled(double s) const {
  std::vector<TrunkBox> out = boxes;
  for (auto& b : out) b.size *= s;
  return out;
}

Iso3 LimbVolume::limbRootInRoot(const ExtraRootJoints& r) const { return chainPlacement(chain, r) * X_PL; }

Iso3 chainPlacement(const std::vector<ChainJoint>& chain, const ExtraRootJoints& r) {
  Iso3 X = Iso3::Identity();
  for (const auto& c : chain) {
    const double q = c.extraIndex >= 0 && c.extraIndex < r.size() ? r[c.extraIndex] : c.reference;
    X = X * c.X_PJ;
    if (c.type == JointType::Prismatic) {
      X.translate(q * c.axis);
    } else {
      X.rotate(Eigen::AngleAxisd(q, c.axis));
    }
  }
  return X;
}

std::vector<ChainJoint> limbRootChain(const RobotDescription& d, int limb, Iso3& X_PL) {
  const Joint& root = d.model.joint(d.limbs.at(static_cast<std::size_t>(limb)).rootJoint);
  X_PL = root.X_PJ;
  return bodyChain(d, root.parent);
}

std::vector<ChainJoint> bodyChain(const RobotDescription& d, int joint) {
  const RobotModel& m = d.model;
  std::vector<ChainJoint> chain;
  const VecX& q = d.defaultConfiguration();
  for (int j = joint; j > 0; j = m.joint(j).parent) {
    const Joint& J = m.joint(j);
    ChainJoint c;
    c.joint = j;
    c.type = J.type;
    c.X_PJ = J.X_PJ;
    c.axis = J.axis;
    const auto it = std::find(d.extraRootJoints.begin(), d.extraRootJoints.end(), j);
    c.extraIndex = it == d.extraRootJoints.end() ? -1 : static_cast<int>(it - d.extraRootJoints.begin());
    c.reference = J.nq > 0 && J.idxQ < q.size() ? q[J.idxQ] : 0.0;
    chain.push_back(c);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

ReachabilityVolumes::ReachabilityVolumes(const RobotDescription& d, std::vector<ConvexPolytope> roms) {
  if (roms.size() != d.limbs.size()) {
    throw InputError(
        d.file, "limbs",
        std::to_string(d.limbs.size()) + " limbs but " + std::to_string(roms.size()) + " reachable volumes");
  }
  trunk_.boxes = d.trunkVolume;
  for (const TrunkBox& b : trunk_.boxes) {
    std::vector<ChainJoint> chain = b.joint > 0 ? bodyChain(d, b.joint) : std::vector<ChainJoint>{};
    const bool moves = std::any_of(chain.begin(), chain.end(), [](const ChainJoint& c) { return c.extraIndex >= 0; });
    if (!moves) chain.clear();
    // X_JB from the default posture (no extra values given: every joint at its reference).
    trunk_.X_JB.push_back(moves ? chainPlacement(chain, ExtraRootJoints()).inverse() * b.X_RB : Iso3::Identity());
    trunk_.chains.push_back(std::move(chain));
  }
  extraJoints_ = static_cast<int>(d.extraRootJoints.size());
  if (extraJoints_ > kMaxExtraRootJoints) {
    throw InputError(d.file, "extra_root_joints",
                     "at most " + std::to_string(kMaxExtraRootJoints) + " extra root joints are supported");
  }
  for (std::size_t k = 0; k < roms.size(); ++k) {
    if (roms[k].empty() || roms[k].vertexCount() < 4) {
      throw InputError(d.file, "limbs[" + std::to_string(k) + "].rom",
                       "the reachable volume of limb '" + d.limbs[k].name + "' is empty");
    }
    LimbVolume v;
    v.limb = d.limbs[k].name;
    v.limbIndex = static_cast<int>(k);
    v.rom = std::move(roms[k]);
    v.chain = limbRootChain(d, static_cast<int>(k), v.X_PL);
    limbs_.push_back(std::move(v));
  }
}

int ReachabilityVolumes::limbIndex(const std::string& name) const {
  std::string known;
  for (const auto& l : limbs_) {
    if (l.limb == name) return l.limbIndex;
    known += (known.empty() ? "" : ", ") + l.limb;
  }
  throw InputError("", "limbs", "unknown limb '" + name + "' (known: " + known + ")");
}

}  // namespace acyclic
