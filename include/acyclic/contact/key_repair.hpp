#pragma once
/// @file
/// P2 key-configuration repair (issue 17; docs/key-repair.md). Algorithm 1 of the paper
/// (Interpolate) fails a guide as soon as one key root configuration admits no contact
/// transition after MAX_TRIES intermediate states; the planner then discards the whole guide
/// and plans another (Section V-B, "replanning"). The repair searches, before giving up, a small
/// neighbourhood of the failing key's root for a placement from which the contacts can be kept
/// or made: the root lowered or raised, tilted towards the normals of the supports in contact,
/// moved a little along the path, then a few seeded random placements in the same box. Each
/// candidate runs Algorithm 1's loop for that one key (GenFullBody, then intermediate states,
/// MAX_TRIES at most). The first candidate that gets through replaces the key.
///
/// Bounded (at most `maxCandidates` candidates per failing key and `maxRepairs` repaired keys
/// per guide), seeded (the same seed, key and states give the same candidates), and counted in
/// SequenceDiagnostics (attempts, candidates tried, keys repaired).
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "acyclic/guide/root_path.hpp"
#include "acyclic/reachability/root_configuration.hpp"

namespace acyclic {

class ContactSequencePlanner;
struct State;

struct KeyRepairParameters {
  bool enabled = true;
  /// Candidates tried per failing key (deterministic ones first, then seeded random ones).
  int maxCandidates = 12;
  /// Repaired keys per guide at most (a guide needing more is left to a new guide).
  int maxRepairs = 6;
  /// Root height changes tried: -1, -2, +1, +2 times this (m).
  double heightStep = 0.04;
  /// Largest tilt of the root towards the mean normal of the supports in contact (rad).
  double maxTilt = 0.2;
  /// Largest move along the path, as a fraction of the distance to the previous key (the key is
  /// moved back towards it) or to the next one (moved ahead).
  double alongFraction = 0.4;
  std::uint64_t seed = 0;  ///< the random candidates' seed (the planner passes the problem's)
  /// Position bounds of the root (the guide's); candidates outside are skipped. Empty: none.
  Eigen::AlignedBox3d positionBounds;
  /// Roll/pitch/yaw bounds of the root (the guide's); candidates outside are skipped.
  Vec3 rpyLower{-4, -2, -4}, rpyUpper{4, 2, 4};
  /// Optional root validity (the planner passes the reachability condition, eq. 5), so that a
  /// repaired key still satisfies what every key of the guide satisfies.
  std::function<bool(const RootConfiguration&)> rootValid;
};

/// Counters of the repair, accumulated over a P2 run.
struct KeyRepairCounts {
  int attempts = 0;    ///< failing keys a repair was tried for
  int candidates = 0;  ///< candidate roots tried (within bounds and valid)
  int repaired = 0;    ///< keys replaced by a repaired root
  KeyRepairCounts& operator+=(const KeyRepairCounts& o) {
    attempts += o.attempts;
    candidates += o.candidates;
    repaired += o.repaired;
    return *this;
  }
};

/// The candidate roots for key `key` (in order of trial): `previous` is the last state reached,
/// `keys` the guide's keys. Exposed for tests; at most p.maxCandidates, bounds and rootValid
/// applied.
std::vector<RootConfiguration> keyRepairCandidates(const KeyRepairParameters& p, const State& previous,
                                                   const std::vector<RootConfiguration>& keys, std::size_t key);

/// Tries the candidates of key `key` from states.back() with Algorithm 1's loop for one key
/// (GenFullBody, else an intermediate state and again, at most maxTries intermediate states).
/// On success the new states are appended to `states` and the repaired root is returned; on
/// failure `states` is unchanged and std::nullopt returned. `counts` is updated either way.
std::optional<RootConfiguration> repairKey(ContactSequencePlanner& planner, const KeyRepairParameters& p, int maxTries,
                                           std::vector<State>& states, const std::vector<RootConfiguration>& keys,
                                           std::size_t key, KeyRepairCounts& counts);

/// The guide as executed after repairs: `guide` with the keys `keys` (the input keys `original`
/// with the repaired ones, `repaired` indices, replaced) on it. Between two unrepaired keys the
/// guide's own waypoints are kept; a repaired key is joined to its neighbours by straight
/// segments (interpolate()). So every state root, which is a key root, lies on the result.
/// Without repairs, `guide` itself.
RootPath spliceRepairedKeys(const RootPath& guide, const std::vector<RootConfiguration>& original,
                            const std::vector<RootConfiguration>& keys, const std::vector<int>& repaired);

}  // namespace acyclic
