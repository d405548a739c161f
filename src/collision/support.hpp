#pragma once
/// @file
/// Support functions of the convex cores of sphere-swept shapes, analytic for every
/// mesh-free shape.

#include <Eigen/Core>

#include "geometry/pose.hpp"
#include "geometry/shape.hpp"

namespace corvid::collision {

/// The farthest point of the shape's core in direction `dir` (shape frame coordinates).
/// Ties (box faces, cylinder caps) break towards the positive side, deterministically.
Eigen::Vector3d coreSupportLocal(const geometry::Shape& s, const Eigen::Vector3d& dir);

/// A core placed in the world, with the rotation matrix cached for repeated support calls.
struct PlacedCore {
  const geometry::Shape* shape = nullptr;
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();

  PlacedCore() = default;
  PlacedCore(const geometry::Shape& s, const geometry::Pose& X)
      : shape(&s), rot(X.rotationMatrix()), pos(X.pos) {}
  PlacedCore(const geometry::Shape& s, const Eigen::Matrix3d& R, const Eigen::Vector3d& p)
      : shape(&s), rot(R), pos(p) {}

  /// A translation the core is swept along: the core placed at every point of the segment
  /// from `pos` to `pos + sweep` (a convex set: the Minkowski sum of core and segment).
  Eigen::Vector3d sweep = Eigen::Vector3d::Zero();

  /// World support point of the (swept) core in world direction `dir`.
  Eigen::Vector3d support(const Eigen::Vector3d& dir) const {
    const Eigen::Vector3d p = pos + rot * coreSupportLocal(*shape, rot.transpose() * dir);
    return dir.dot(sweep) > 0 ? Eigen::Vector3d(p + sweep) : p;
  }
  /// Sweep radius.
  double radius() const { return shape->radius; }
};

}  // namespace corvid::collision
