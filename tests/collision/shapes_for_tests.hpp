#pragma once
// One instance of every shape type, used by the collision tests.

#include <string>
#include <utility>
#include <vector>

#include "geometry/shape.hpp"

namespace corvid::collision::testing {

inline std::vector<Eigen::Vector3d> octahedron(double a, double b, double c) {
  return {{a, 0, 0}, {-a, 0, 0}, {0, b, 0}, {0, -b, 0}, {0, 0, c}, {0, 0, -c}};
}

/// Faces of octahedron() in FCL's encoding (count, indices...), counter-clockwise outside.
inline std::vector<int> octahedronFaces() {
  return {3, 0, 2, 4, 3, 2, 1, 4, 3, 1, 3, 4, 3, 3, 0, 4,
          3, 2, 0, 5, 3, 1, 2, 5, 3, 3, 1, 5, 3, 0, 3, 5};
}

inline std::vector<std::pair<std::string, geometry::Shape>> allShapes() {
  using geometry::Shape;
  return {
      {"sphere", Shape::sphere(0.05)},
      {"capsule", Shape::capsule(0.2, 0.04)},
      {"ssBox", Shape::ssBox(Eigen::Vector3d(0.2, 0.1, 0.15), 0.02)},
      {"cylinder", Shape::cylinder(0.2, 0.06, 0.01)},
      {"mesh", Shape::convexMesh(octahedron(0.08, 0.06, 0.1), 0.01)},
  };
}

}  // namespace corvid::collision::testing
