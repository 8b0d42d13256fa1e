#pragma once
/// @file
/// P3's output: the whole-body motion of a contact plan (docs/motion.md). For each transition
/// i -> i+1 of the contact sequence, a path from q_i to q_{i+1} in phases (shift the root with
/// every contact held, lift the moving limb along its contact normal, swing it, land it along
/// the new contact's normal, shift again), every sample collision-free, within joint limits and
/// in robust static equilibrium on the contacts held at that moment; the samples are a
/// trajectory at a fixed time step within the joint velocity limits and a root speed limit
/// (quasi-static: slow). Written as the plan file's `motion` section (docs/plan-format.md).
#include <string>
#include <vector>

#include "acyclic/core/types.hpp"

namespace acyclic {

/// What a phase of a transition does.
enum class MotionPhaseKind {
  Shift,  ///< every held contact fixed, the root moves (the COM over the contacts that stay)
  Lift,   ///< the moving limb's contact point leaves its surface along the contact normal
  Swing,  ///< the moving limb travels from above its old contact to above its new one (or to / from its free posture)
  Land    ///< the moving limb's contact point reaches its new surface along the contact normal
};
/// "shift", "lift", "swing", "land".
const char* toString(MotionPhaseKind kind);

/// One phase: samples [begin, end) of Motion::q (the last phase of the motion also owns its end
/// sample), the contacts held throughout, the limb that moves.
struct MotionPhase {
  MotionPhaseKind kind = MotionPhaseKind::Shift;
  int begin = 0, end = 0;
  std::string limb;  ///< moving limb ("" for Shift)
  /// Held contacts: limb names; their patches are those of state `contactsOf` (the
  /// transition's `from` or `to`).
  std::vector<std::string> held;
  int contactsOf = 0;
};

/// The motion of one transition: samples [begin, end] of Motion::q, q[begin] = q_from and
/// q[end] = q_to (consecutive transitions share their boundary sample).
struct TransitionMotion {
  int from = 0, to = 1;  ///< state indices
  int begin = 0, end = 0;
  bool planned = false;  ///< true: found by the sampling-based fallback (limb RRT), not the interpolation
  std::vector<MotionPhase> phases;
};

/// The whole motion: samples at times k * dt (k = 0 .. q.size() - 1), full configurations in
/// the robot model's layout.
struct Motion {
  double dt = 0.04;  ///< s between samples
  std::vector<VecX> q;
  std::vector<TransitionMotion> transitions;
  bool empty() const { return q.empty(); }
  double duration() const { return q.empty() ? 0.0 : dt * static_cast<double>(q.size() - 1); }
};

/// Parameters of P3 (docs/motion.md, "Parameters").
struct MotionParameters {
  double approach = 0.04;     ///< m: lift-off and landing along the contact normal
  double swingHeight = 0.05;  ///< m: first apex of a swing above the straight line (higher ones tried after)
  int swingApexes = 4;        ///< apex heights tried: swingHeight * (1, 2, 3, ..) then 0
  double dt = 0.04;           ///< s: the trajectory's fixed time step
  double pointSpeed = 0.2;    ///< m/s: the fastest a point of the robot moves (so at most pointSpeed * dt per sample)
  double rootSpeed = 0.1;     ///< m/s: root translation
  double rootAngularSpeed = 0.3;  ///< rad/s: root rotation
  double velocityScale = 0.5;     ///< fraction of each URDF joint velocity limit used
  int shiftIterations = 3;        ///< COM-shift iterations when searching the support root of a swing
  double timeBudget = 0.25;       ///< s per transition (the interpolation and the fallback together)
  int rrtIterations = 2000;       ///< limb-RRT fallback: tree extensions at most
};

}  // namespace acyclic
