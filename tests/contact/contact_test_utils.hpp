#pragma once
// Shared fixtures of the contact tests and benchmarks: robots, sample databases built once per
// process, and a seeded rubble scene (tilted blocks on a floor, in the spirit of the paper's
// DRC-style rubble of Section VIII; the real scenario file comes with a later issue).
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_io.hpp"

namespace acyclic::test {

inline const RobotDescription& hrp2() {
  static const RobotDescription d = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml");
  return d;
}
inline const RobotDescription& hyq() {
  static const RobotDescription d = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml");
  return d;
}

/// The database of a limb with N samples (built once per process and kept).
inline const LimbSampleDatabase& database(const RobotDescription& d, const std::string& limb, long n = 10000,
                                          double resolution = 0.03, std::uint64_t seed = 1) {
  static std::map<std::string, std::unique_ptr<LimbSampleDatabase>> cache;
  const std::string key =
      d.name + "/" + limb + "/" + std::to_string(n) + "/" + std::to_string(resolution) + "/" + std::to_string(seed);
  auto& slot = cache[key];
  if (!slot) {
    SampleDatabaseParameters p;
    p.samples = n;
    p.resolution = resolution;
    p.seed = seed;
    p.progress = false;
    slot = std::make_unique<LimbSampleDatabase>(LimbSampleDatabase::build(d, d.limbIndex(limb), p));
  }
  return *slot;
}

inline Scene stairsScene() { return loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/stairs.yaml"); }

/// A floor (top at z = 0) and `blocks` cinder-block-like boxes (0.4 x 0.2 x 0.15) in the square
/// [-half, half]^2, each tilted by up to 15 degrees about a random horizontal axis and sunk so
/// that it rises 5 to 12 cm above the floor. Seeded: same seed, same rubble.
inline Scene rubbleScene(std::uint64_t seed, int blocks = 12, double half = 0.8) {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(6, 6, 0.1), makeIso(Vec3(0, 0, -0.05))));
  Rng rng(seed);
  for (int i = 0; i < blocks; ++i) {
    const double yaw = rng.uniform(-3.14159, 3.14159);
    const double tilt = rng.uniform(0, 0.26);
    const double dir = rng.uniform(-3.14159, 3.14159);
    const Mat3 R = Eigen::AngleAxisd(tilt, Vec3(std::cos(dir), std::sin(dir), 0)).toRotationMatrix() *
                   Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    const Vec3 p(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(0.05, 0.12) - 0.075);
    s.add(Obstacle::box("block" + std::to_string(i), Vec3(0.4, 0.2, 0.15), makeIso(p, R)));
  }
  return s;
}

}  // namespace acyclic::test

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/robot/kinematics.hpp"

namespace acyclic::test {

/// The contact of a limb in configuration q as it stands (contact frame from the chain's FK;
/// the touched surface assumed to be there), e.g. the stance feet of a reference posture.
inline LimbContact contactAt(const RobotDescription& d, int limb, const VecX& q, double mu = 0.5) {
  const Limb& l = d.limbs[static_cast<std::size_t>(limb)];
  LimbChain chain(d.model, l);
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  LimbVector ql;
  chain.get(q, ql);
  chain.update(ql);
  LimbContact c;
  c.limb = limb;
  c.type = l.contactType;
  c.X_WC = chain.X_WC();
  c.halfSize = 0.5 * l.soleSize;
  c.mu = mu;
  return c;
}

/// Half-sitting HRP-2 standing on the first step of data/scenes/stairs.yaml (root above x = 1.1),
/// its left foot on the step: the state of the "HRP-2 foot on a stair" test and benchmark.
inline VecX hrp2OnStep() {
  VecX q = hrp2().defaultConfiguration();
  Iso3 X = rootPlacement(hrp2().model, q);
  X.translation() += Vec3(1.1, 0.0, 0.15);
  setRootPlacement(hrp2().model, q, X);
  return q;
}

/// HyQ standing (reference posture) at the origin of rubbleScene(seed).
inline VecX hyqStanding() { return hyq().defaultConfiguration(); }

/// The request that places `limb` at configuration q, the stance's contacts kept.
inline ContactRequest placeLimb(const VecX& q, int limb, const std::vector<LimbContact>& stance) {
  ContactRequest req;
  req.configuration = &q;
  req.limb = limb;
  req.contacts = &stance;
  return req;
}

/// Places the limb chain's base as the robot's configuration q places it.
inline void placeBase(LimbChain& chain, const RobotDescription& d, const VecX& q) {
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
}

/// Databases of every limb of a robot (N samples), for a ContactGenerator.
inline std::vector<const LimbSampleDatabase*> databases(const RobotDescription& d, long n = 10000) {
  std::vector<const LimbSampleDatabase*> out;
  for (const Limb& l : d.limbs) out.push_back(&database(d, l.name, n));
  return out;
}

}  // namespace acyclic::test
