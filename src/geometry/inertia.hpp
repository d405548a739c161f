#pragma once
/// @file
/// Mass distribution of rigid bodies: the inertia of a frame's shape and of a body made of
/// several frames rigidly joined (a hook and its tip). A frame's mass sits at its origin
/// (Frame::mass), spread uniformly over the solid its shape's outer extents bound: a box for
/// ssBox and meshes, a ball for spheres, a solid cylinder along z for capsules and cylinders
/// (the rounding of the edges is ignored).

#include <Eigen/Core>
#include <vector>

#include "geometry/shape.hpp"

namespace corvid::geometry {

/// Inertia tensor (kg m^2) about the frame's origin, in the frame's axes, of `mass` spread
/// over a shape of type `type` with full outer extents `size`; zero for kNone.
Eigen::Matrix3d shapeInertia(ShapeType type, const Eigen::Vector3d& size, double mass);

/// One frame of a rigid body: its mass, world position and rotation, and its inertia about
/// its origin in its own axes.
struct MassPart {
  double mass = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// Mass, centre of mass (world) and inertia tensor about it (world axes) of rigid parts.
struct BodyInertia {
  double mass = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

/// Combines the parts by the parallel-axis theorem. Precondition: total mass > 0.
BodyInertia combineParts(const std::vector<MassPart>& parts);

}  // namespace corvid::geometry
