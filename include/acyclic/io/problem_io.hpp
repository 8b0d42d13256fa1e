#pragma once
/// @file
/// Problem files (YAML; format and defaults in docs/problem-format.md).
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/planner/problem.hpp"

namespace acyclic {

/// Loads a problem file, its robot description, URDF, meshes and scene. Paths in the file are
/// relative to it. Missing keys take the documented defaults; unknown keys are errors.
/// @throws InputError naming the file, the dotted field and what was expected — also for a
/// start or goal outside the bounds, an unknown limb, a bad quaternion or a non-finite number.
Problem loadProblem(const std::string& path);

/// Parses problem YAML text; `name` stands for the file in messages and relative paths are
/// resolved against `name`'s folder.
Problem loadProblemFromString(const std::string& text, const std::string& name);

}  // namespace acyclic
