#pragma once
/// @file
/// Scene files: YAML (yaml-cpp) describing a robot from a URDF and the objects around it.
/// The format is documented in docs/geometry.md ("Scene files"); errors name file:line:col.

#include <string>

#include "geometry/scene.hpp"

namespace corvid::io {

/// Loads a scene file. Throws corvid::InputError with the file and line for: malformed YAML,
/// unknown keys, unknown parent frames, missing or bad sizes, non-positive masses, objects
/// without a mass, URDF files that do not parse, joint names the robot does not have, and
/// initial joint values outside their limits.
geometry::Scene loadScene(const std::string& path);

/// Same, from text; `path` names the source in messages and is the base of relative paths.
geometry::Scene loadSceneFromString(const std::string& text, const std::string& path);

}  // namespace corvid::io
