#pragma once
/// @file
/// The parameters of a limb ROM build (reachability/rom_builder.hpp, paper Appendix A). Light:
/// the planner's options (planner.hpp) carry them without the builder's headers.
#include <cstdint>
#include <memory>

#include "acyclic/core/termination.hpp"

namespace acyclic {

class SamplingHullCache;  // acyclic/reachability/limb_self_collision.hpp

/// How mesh geometries are tested by the sampling check (limb_self_collision.hpp).
enum class MeshTest {
  Exact,  ///< hulls first, meshes when the hulls touch (the mesh-mesh verdict)
  Hull,   ///< hulls only (conservative)
};

struct RomParameters {
  /// Most valid (collision-free) limb configurations; the paper's ~100000. With convergence 0
  /// exactly this many are drawn, uniformly within the joint limits (the paper's method).
  long samples = 100000;
  /// > 0: firstCheckpoint uniform samples, then refinement rounds: 4 configurations drawn
  /// around each of (at most 512, evenly spread) hull vertices' (normal, sigma 0.1 of each joint's range, x0.7 per
  /// round, at least 0.01), until a round grows the hull volume by less than this share of it (docs/reachability.md:
  /// the criterion and the coverage it gives). 0: uniform only.
  double convergence = 0.01;
  long firstCheckpoint = 4096;
  /// > 0 (with convergence > 0), for limbs of at least supportMinJoints joints: when the
  /// refinement first converges, the hull is pushed outwards along this many directions (a
  /// Fibonacci sphere; from the sample farthest along each, steepest ascent of the effector's
  /// extent along it in joint space within the limits, each step a configuration checked like
  /// any other), then refined again until a round grows it by less than `convergence`
  /// (docs/reachability.md). 0: no push.
  int supportDirections = 256;
  /// Limbs with fewer joints are not pushed: the refinement alone covers >= 98 % of the
  /// reference for 3-joint legs (HyQ, Solo12), where the push doubles the samples for < 1 % of
  /// volume; 6-joint limbs (Talos' legs: 93 % without it) need it.
  int supportMinJoints = 6;
  int faces = 38;             ///< face bound of the simplified hull; the paper's 38 for HRP-2
  std::uint64_t seed = 0;     ///< seeds the core Rng drawing the configurations
  bool selfCollision = true;  ///< reject samples where the limb hits the robot (reference posture)
  /// How mesh geometries are tested (limb_self_collision.hpp): hulls first, meshes when the hulls
  /// touch (Exact, the default) or hulls only (conservative).
  MeshTest meshTest = MeshTest::Exact;
  /// Give up when fewer than samples valid configurations are found in maxAttemptsFactor *
  /// samples draws.
  long maxAttemptsFactor = 50;
  bool progress = false;  ///< core/progress.hpp stage "rom LIMB"
  /// Polled while sampling; when it fires the build throws Interrupted (nothing is cached).
  /// Not part of the cache key.
  TerminationCondition stop;
  /// Hulls shared with the other limbs' builds (used when it belongs to the description built;
  /// null: computed by the build). Not part of the cache key: it changes no result.
  std::shared_ptr<const SamplingHullCache> hulls;
};

}  // namespace acyclic
