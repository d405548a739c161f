#pragma once
/// @file
/// Signed distance between the sphere-swept convex shapes of two frames, with its exact
/// Jacobian with respect to q.

#include <Eigen/Core>

#include "collision/gjk.hpp"
#include "geometry/scene_state.hpp"

namespace corvid::collision {

/// Signed distance of two sphere-swept shapes: core distance (or minus core penetration)
/// minus both radii. `distance` > 0 separated, 0 touching, < 0 penetrating (metres).
/// pointA / pointB are world points on the outer surfaces of A and B (for penetration: the
/// deepest points), `normal` is unit and points from B to A, and
/// pointA - pointB = distance * normal.
struct DistanceResult {
  double distance = 0;
  Eigen::Vector3d pointA = Eigen::Vector3d::Zero();
  Eigen::Vector3d pointB = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool coresOverlap = false;  ///< the cores themselves overlap (penetration deeper than rA+rB)
};

/// Signed distance of two shapes at world poses Xa, Xb. Precondition: both have geometry.
DistanceResult shapeDistance(const geometry::Shape& a, const geometry::Pose& Xa,
                             const geometry::Shape& b, const geometry::Pose& Xb,
                             const GjkOptions& opt = {});

/// Signed distance between the shapes of frames a and b at the state's configuration.
/// Throws std::invalid_argument when a frame has no shape.
DistanceResult frameDistance(const geometry::SceneState& s, int a, int b,
                             const GjkOptions& opt = {});

/// Signed distance of a sphere of radius `radius` centred at world point p to shape b at
/// world pose Xb, with the same conventions as shapeDistance (the sphere is shape a; the
/// normal points from b towards p). Closed form for sphere, capsule and box cores (the point's
/// distance to a convex core is smooth outside it, unlike the distance of two boxes), GJK for
/// the other cores.
DistanceResult pointShapeDistance(double radius, const Eigen::Vector3d& p,
                                  const geometry::Shape& b, const geometry::Pose& Xb);

/// 1 x n Jacobian of the signed distance: normal^T (J_pA - J_pB) with the witness points
/// held fixed on their bodies. Exact wherever the distance is differentiable (unique witness
/// points, e.g. everywhere for strictly convex cores, and for positive radii also through
/// touching); `r` must come from frameDistance(s, a, b) at the same configuration.
void distanceJacobian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                      Eigen::MatrixXd& J);

}  // namespace corvid::collision
