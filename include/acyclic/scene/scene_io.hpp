#pragma once
/// @file
/// Scene files (YAML, documented in docs/scene-format.md): a list of obstacles, each a mesh
/// file (STL, OBJ, DAE, PLY through core loadMesh) or a primitive (box, cylinder), with a
/// pose, an optional friction coefficient and a contact flag.
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

/// Loads a scene file; mesh paths are relative to the file's folder.
/// @throws InputError naming the file and the field (e.g. `obstacles[2].box.size`) for
/// missing or unknown keys, not exactly one of box/cylinder/mesh, non-positive sizes,
/// non-finite numbers, duplicate names, missing or triangle-less meshes.
Scene loadScene(const std::string& path);

/// Parses scene YAML text; `name` stands for the file in messages, relative mesh paths are
/// resolved against `baseDir`.
Scene loadSceneFromString(const std::string& text, const std::string& name = "<scene>",
                          const std::string& baseDir = ".");

}  // namespace acyclic
