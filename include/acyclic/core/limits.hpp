#pragma once
/// @file
/// The resource policy of acyclic (docs/reliability.md, "Resource policy"): upper bounds on
/// every input whose size drives time or memory. Each is checked when the input is read, before
/// the work it would cause, and a violation is bad input (InputError, exit code 2) naming the
/// file and the field. The bounds are far above anything the shipped robots, scenes and
/// problems need, and low enough that a rejected input costs well under 200 MB.
#include <cstddef>

#include "acyclic/core/error.hpp"

namespace acyclic::limits {

/// Input text files read whole (YAML problem/robot/scene files, URDF, SRDF, plan JSON,
/// equilibrium JSON, three.js): checked with fstat() before reading a byte.
constexpr std::size_t kMaxInputFileBytes = std::size_t(16) << 20;  // 16 MiB
/// YAML files: yaml-cpp keeps ~1 KB per node, so a node budget bounds the parser's memory;
/// counted by a streaming pre-pass before the tree is built.
constexpr std::size_t kMaxYamlFileBytes = std::size_t(1) << 20;  // 1 MiB
constexpr std::size_t kMaxYamlNodes = 100000;
/// Mesh files (STL, OBJ, ...) given to assimp.
constexpr std::size_t kMaxMeshFileBytes = std::size_t(256) << 20;  // 256 MiB
/// Triangles of one mesh (robot collision or visual mesh, scene mesh): checked from a binary
/// STL's header before its triangles are read, else right after parsing, before any BVH.
constexpr int kMaxMeshTriangles = 2000000;
/// Cache files written by acyclic itself (ROMs, limb sample databases).
constexpr std::size_t kMaxCacheFileBytes = std::size_t(2) << 30;  // 2 GiB

/// Robot model: links (URDF <link> elements) and joints.
constexpr int kMaxLinks = 10000;

/// Problem parameters (docs/problem-format.md gives each range).
constexpr int kMaxSamples = 1000000;           ///< limb samples per limb database
constexpr int kMaxThreads = 256;               ///< parallel attempts
constexpr int kMaxTries = 1000;                ///< MAX_TRIES of Algorithm 1
constexpr int kMaxReplans = 1000;              ///< guides discarded and replanned
constexpr int kMaxKeyConfigurations = 100000;  ///< key configurations of one guide path (length / step); also the guide
                                               ///< waypoints and key configurations of a plan file
constexpr int kMaxSceneEdits = 1000;           ///< entries of `edits`
constexpr int kMaxPlanStates = 100000;         ///< states of a plan file
constexpr int kMaxMotionSamples = 1000000;     ///< samples of a plan file's motion
constexpr double kMaxCoordinate = 1e4;         ///< |x|, |y|, |z| of any position or bound [m]
constexpr double kMaxTimeLimit = 7 * 24 * 3600.0;  ///< any time limit [s]
constexpr std::size_t kMaxNameLength = 256;        ///< problem, obstacle, limb names [characters]

/// Longest message text printed for one error (a quoted value is cut to fit).
constexpr std::size_t kMaxMessageLength = 1000;

}  // namespace acyclic::limits
