#pragma once
/// @file
/// P2, the contact sequence planner (paper Section V-B, Algorithms 1-3): along the key root
/// configurations of the guide, a sequence of whole-body states, each collision-free (scene and
/// self), within joint limits and in robust static equilibrium (r >= threshold), two consecutive
/// states differing by at most one contact broken and one created (the same limb may do both).
///
///  - Interpolate (Alg. 1): for each key configuration, GenFullBody from the last state; when it
///    fails, IntermediateContactState at the last state's root and GenFullBody again, at most
///    MAX_TRIES times, then failure (with the key configuration, limb and reason).
///  - GenFullBody (Alg. 2): the previous state's configuration at the new root; MaintainContact
///    for every contact, oldest first (a contact that cannot be kept is broken, at most one);
///    then GenerateContact for the free limbs, longest free first, until one contact is made;
///    then the whole state is checked (collision of the free limbs and the trunk, self-collision,
///    equilibrium with every contact).
///  - IntermediateContactState (Alg. 3), root unchanged: a contact for a free limb, else the
///    oldest contact repositioned (broken and made elsewhere by the same limb), else only broken.
///
/// Free limbs take a collision-free configuration: their joints kept when still free of
/// collision, else the reference posture's limb joints, else the limb's samples closest to the
/// reference posture (deterministic order).
///
/// Holds references to the description, scene and databases (immutable, shared) and its own
/// ContactGenerator and scratch: one planner per thread. Deterministic: no random choice.
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/contact/key_repair.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/termination.hpp"

namespace acyclic {

struct SequencePlannerParameters {
  int maxTries = 5;                     ///< MAX_TRIES of Algorithm 1
  ContactGeneratorParameters contacts;  ///< epsilon, robustness threshold, friction, ...
  /// Limbs (indices in RobotDescription::limbs) that may make contacts; empty: every limb with
  /// a sample database.
  std::vector<int> limbs;
  /// Per robot limb: heuristic name overriding the description's (empty or "": keep).
  std::vector<std::string> heuristics;
  /// IntermediateContactState looks for a repositioned contact at the key root ahead first.
  bool repositionTowardTarget = true;
  /// A free limb in collision is first raised: its effector moved up by this much (m, IK from
  /// its posture), then set to the reference posture, then to samples, highest effector first.
  double freeLimbLift = 0.08;
  /// Free-limb fallback: samples tried at most.
  int freeLimbSamples = 200;
  /// A repositioned contact must move at least this far (m) or turn by the normal tolerance.
  double minReposition = 0.01;
  /// Planning stops (status TimeLimit) when the steady clock passes this many seconds from the
  /// call of plan(); infinity: no limit.
  double timeLimit = std::numeric_limits<double>::infinity();
  /// Also ends P2 when it fires (checked with the time limit: before each attempt at a key
  /// configuration); the result is then SequenceStatus::TimeLimit. Planner::solve passes
  /// PlannerOptions::stop.
  TerminationCondition stop;
  /// Called before each key configuration is planned: (key index, number of keys, states so
  /// far). Planner::solve turns it into PlanProgress (planner.hpp).
  std::function<void(int key, int keys, int states)> onKey;
  /// GenFullBody extension: when every contact is maintained but the state is not valid (the
  /// COM left the support), reposition the oldest contact that can be at the new root.
  bool repositionAtNewRoot = true;
  /// At the start, a planned limb whose contact point lies within this distance (m) of a usable
  /// surface is projected onto it (IK) and starts in contact.
  double startProjection = 0.03;
  /// Key-configuration repair (key_repair.hpp, docs/key-repair.md): when Algorithm 1 fails at a
  /// key, a small neighbourhood of its root is searched before the guide is given up.
  KeyRepairParameters repair;
  /// P3 (motion/transition_planner.hpp) as a test of every transition: called for a candidate
  /// state once it is valid; false rejects it (`why`: the transition's phase and failed test),
  /// and P2 goes on as after any rejected candidate (another candidate, an intermediate state,
  /// key repair). Unset: transitions are not tested.
  std::function<bool(const State& from, const State& to, std::string& why)> transitionCheck;
};

enum class SequenceStatus { Success, InvalidStart, Failed, TimeLimit };
/// "success", "invalid_start", "failed", "time_limit".
const char* toString(SequenceStatus status);

/// Where and why P2 stopped, and what it spent (seconds).
struct SequenceDiagnostics {
  int keyConfiguration = -1;                        ///< key configuration index that could not be reached (-1: none)
  int limb = -1;                                    ///< limb of the last failure (-1: not limb-specific)
  std::string reason;                               ///< one line, e.g. "2 contacts cannot be maintained (rleg, lleg)"
  ContactOutcomeCounts outcomes;                    ///< every generate/maintain call (Table III)
  ContactOutcomeCounts maintainOutcomes;            ///< the MaintainContact calls only
  int intermediateStates = 0;                       ///< states added by IntermediateContactState
  int motionRejections = 0;                         ///< candidate states refused by transitionCheck
  KeyRepairCounts keyRepair;                        ///< key-configuration repairs (key_repair.hpp)
  double generateSeconds = 0, maintainSeconds = 0;  ///< in GenerateContact / MaintainContact (IK, their tests)
  double collisionSeconds = 0, equilibriumSeconds = 0;  ///< whole-state checks
};

struct SequenceResult {
  SequenceStatus status = SequenceStatus::Failed;
  std::vector<State> states;  ///< the sequence (on failure: as far as it got)
  /// The key roots as used: the input keys with the repaired ones replaced (key_repair.hpp).
  std::vector<RootConfiguration> keys;
  std::vector<int> repairedKeys;  ///< indices of the repaired keys in `keys`, increasing
  SequenceDiagnostics diagnostics;
  bool success() const { return status == SequenceStatus::Success; }
};

class ContactSequencePlanner {
 public:
  /// @param databases one per limb of the description (nullptr for limbs without one).
  /// @throws InputError for an unknown heuristic name or a planned limb without database.
  ContactSequencePlanner(const RobotDescription& description, const Scene& scene,
                         std::vector<const LimbSampleDatabase*> databases, const SequencePlannerParameters& parameters);
  ~ContactSequencePlanner();

  /// The initial state at `root`: q = `start` when given (its contacts: the planned limbs whose
  /// contact frame lies on a usable surface), else the reference posture at `root` with the
  /// limbs already on a surface kept there and a contact generated for every other planned limb
  /// that can make one. @return false (diagnostics.reason) when no valid state results.
  bool initialState(const RootConfiguration& root, const VecX* start, State& state);
  /// Algorithm 2. `keyIndex` only labels diagnostics. @return false when no valid state.
  bool genFullBody(const State& previous, const RootConfiguration& root, State& next, int keyIndex = -1);
  /// Algorithm 3. With `target` (the key root the plan is heading for), a repositioned contact is
  /// first sought where the limb will need it: generated at `target` and kept (IK) at the
  /// current root, so that the next GenFullBody can maintain it; else generated at the current
  /// root as published. @return false when no valid state.
  bool intermediateContactState(const State& previous, State& next, int keyIndex = -1,
                                const RootConfiguration* target = nullptr);
  /// Algorithm 1 from an initial state along keys (keys[0] is the initial state's root).
  SequenceResult interpolate(const State& initial, const std::vector<RootConfiguration>& keys);
  /// initialState at keys[0] (or `start`), then interpolate.
  SequenceResult plan(const std::vector<RootConfiguration>& keys, const VecX* start = nullptr);

  /// MaintainContact: ContactGenerator::maintain (the limb's IK from its joints in q onto the
  /// contact, position and orientation for surface contacts, then the acceptance rule's
  /// collision tests of the limb, contact_acceptance.hpp). No equilibrium test: Algorithm 2
  /// checks equilibrium once, for the whole state. On success q holds the new limb joints.
  ContactStatus maintainContact(const LimbContact& contact, VecX& q, const std::vector<LimbContact>* others = nullptr);
  /// The whole-state test: joint limits, free limbs and trunk against the scene, self-collision,
  /// equilibrium with every contact (fills com, b0, robustness). Exposed for tests.
  bool validState(State& state);

  const ContactGenerator& generator() const { return *generator_; }
  const SequenceDiagnostics& diagnostics() const { return diagnostics_; }
  const SequencePlannerParameters& parameters() const { return parameters_; }

 private:
  struct Scratch;
  bool freeLimbFree(int limb, VecX& q);  // gives a free limb a collision-free configuration
  ContactStatus generateContact(const ContactRequest& request, ContactResult& result);
  ContactOutcomeCounts outcomes() const;                  // GenerateContact and MaintainContact calls
  static constexpr std::size_t kMaxRemembered = 1 << 14;  // GenerateContact answers kept per run
  bool limbCollides(int limb, const VecX& q);             // limb geometries vs scene and robot
  void fail(int key, int limb, std::string reason);
  bool timeUp() const;
  bool repairFailedKey(SequenceResult& result, std::size_t key);  // key_repair.hpp; true: states appended

  const RobotDescription& description_;
  const Scene& scene_;
  std::vector<const LimbSampleDatabase*> databases_;
  SequencePlannerParameters parameters_;
  std::unique_ptr<ContactGenerator> generator_;
  std::unique_ptr<Scratch> s_;
  SequenceDiagnostics diagnostics_;
};

}  // namespace acyclic
