#pragma once
// Private (not installed): reading obstacles from an already-open YAML node, for file
// formats that embed a scene (the problem file). src/<module>/ code includes it as
// "scene/scene_yaml.hpp".
#include <string>

#include "acyclic/scene/scene.hpp"
#include "core/yaml_reader.hpp"

namespace acyclic {

/// Reads one obstacle description (a map: name, exactly one of box/cylinder/mesh, scale,
/// pose, friction, contact). Relative mesh paths are resolved against `baseDir`.
Obstacle readObstacle(const YamlReader& node, const std::string& baseDir);

/// Reads a list of obstacle descriptions and adds them to `scene`; a name already in the
/// scene or repeated in the list is an error at that entry's `name` field.
void readObstacles(const YamlReader& list, const std::string& baseDir, Scene& scene);

/// Reads a scene map (`obstacles:` only) into a new scene.
Scene readScene(const YamlReader& root, const std::string& baseDir);

}  // namespace acyclic
