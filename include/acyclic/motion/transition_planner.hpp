#pragma once
/// @file
/// P3, the motion of one transition of the contact sequence (docs/motion.md): from state i to
/// state i+1 (at most one contact broken, by limb A, and one made, by limb B), a sampled path
/// along which the contacts common to both states stay where they are (each sample projected
/// with the limbs' IK), every sample within joint limits, collision-free under the contact-zone
/// rule of the contacts held at that moment and in robust static equilibrium on them:
///
///   shift   every contact of state i held, the root moves to a support root r_s where the
///           contacts that stay carry the robot (COM shifted toward them);
///   lift    A's contact point leaves its surface along the normal by `approach`;
///   swing   A travels to `approach` above B's new contact (a Cartesian arc, apex raised until
///           it clears the scene; to or from the free posture when A and B differ);
///   land    B's contact point reaches its surface along the normal;
///   shift   every contact of state i+1 held, the root moves to state i+1's.
///
/// The samples are a trajectory at the fixed step MotionParameters::dt: every step within
/// the joint velocity limits (scaled), the root speed limits and the point speed (no point of
/// the robot's collision geometry moves more than pointSpeed * dt between two samples).
/// Deterministic. One TransitionPlanner per thread (it holds the kinematic and collision
/// scratch); the description and the scene must outlive it.
#include <memory>
#include <string>
#include <vector>

#include "acyclic/contact/contact_acceptance.hpp"
#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/motion/motion.hpp"

namespace acyclic {

/// The samples of one transition: q.front() = from.q, q.back() = to.q; phases index q.
struct TransitionSamples {
  std::vector<VecX> q;
  std::vector<MotionPhase> phases;  ///< contactsOf: 0 = the from state, 1 = the to state
  bool planned = false;             ///< the limb-RRT fallback found the swing
};

class TransitionPlanner {
 public:
  TransitionPlanner(const RobotDescription& description, const Scene& scene, const MotionParameters& parameters,
                    const AcceptanceParameters& acceptance, const IkParameters& ik = {});
  ~TransitionPlanner();
  TransitionPlanner(TransitionPlanner&&) noexcept;

  /// The motion from `from` to `to`. @return false when none is found within the time budget
  /// (reason(): the phase and the failed test, e.g. "swing of rleg: collision: ...").
  bool plan(const State& from, const State& to, TransitionSamples& out);
  const std::string& reason() const { return reason_; }
  const MotionParameters& parameters() const { return parameters_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  MotionParameters parameters_;
  std::string reason_;
};

/// A transition's samples appended to a whole motion (its first sample is the motion's last
/// when the motion is not empty); `from` is the transition's first state index. Its phases
/// cover [begin, end) of the motion (TransitionSamples' cover every sample, the last one too).
void appendTransition(Motion& motion, const TransitionSamples& samples, int from);

/// P3 for P2: plans every transition P2 proposes (check) and remembers the motions, so that
/// the accepted sequence's motion is assembled without planning again.
class MotionPlanner {
 public:
  MotionPlanner(const RobotDescription& description, const Scene& scene, const MotionParameters& parameters,
                const AcceptanceParameters& acceptance, const IkParameters& ik = {});
  ~MotionPlanner();
  /// Plans from -> to and remembers the motion. @return false (why: the transition's failure).
  bool check(const State& from, const State& to, std::string& why);
  /// The motion through `states` (each transition remembered by check, or planned now).
  /// @return false (why) when a transition has no motion.
  bool assemble(const std::vector<State>& states, Motion& motion, std::string& why);
  double seconds() const { return seconds_; }  ///< spent planning motions
  int transitionsPlanned() const { return planned_; }

 private:
  struct Entry;
  const TransitionSamples* find(const State& from, const State& to) const;
  TransitionPlanner planner_;
  std::vector<Entry> cache_;
  double seconds_ = 0;
  int planned_ = 0;
};

}  // namespace acyclic
