#include "collision/signed_distance.hpp"

#include <cmath>
#include <stdexcept>

namespace corvid::collision {

DistanceResult shapeDistance(const geometry::Shape& a, const geometry::Pose& Xa,
                             const geometry::Shape& b, const geometry::Pose& Xb,
                             const GjkOptions& opt) {
  PlacedCore ca(a, Xa), cb(b, Xb);
  CoreDistance c = coreDistance(ca, cb, opt);
  DistanceResult r;
  r.normal = c.normal;
  r.distance = c.distance - a.radius - b.radius;
  r.pointA = c.pointA - a.radius * c.normal;
  r.pointB = c.pointB + b.radius * c.normal;
  r.coresOverlap = c.overlap;
  return r;
}

DistanceResult frameDistance(const geometry::SceneState& s, int a, int b, const GjkOptions& opt) {
  const geometry::Shape& sa = s.scene().frame(a).shape;
  const geometry::Shape& sb = s.scene().frame(b).shape;
  if (!sa.hasGeometry() || !sb.hasGeometry())
    throw std::invalid_argument("frameDistance: frame '" +
                                s.scene().frame(sa.hasGeometry() ? b : a).name + "' has no shape");
  PlacedCore ca(sa, s.rotation(a), s.pose(a).pos), cb(sb, s.rotation(b), s.pose(b).pos);
  CoreDistance c = coreDistance(ca, cb, opt);
  DistanceResult r;
  r.normal = c.normal;
  r.distance = c.distance - sa.radius - sb.radius;
  r.pointA = c.pointA - sa.radius * c.normal;
  r.pointB = c.pointB + sb.radius * c.normal;
  r.coresOverlap = c.overlap;
  return r;
}

DistanceResult pointShapeDistance(double radius, const Eigen::Vector3d& p,
                                  const geometry::Shape& b, const geometry::Pose& Xb) {
  using geometry::ShapeType;
  if (b.type != ShapeType::kSphere && b.type != ShapeType::kCapsule && b.type != ShapeType::kSsBox)
    return shapeDistance(geometry::Shape::sphere(radius),
                         geometry::Pose(p, Eigen::Quaterniond::Identity()), b, Xb);
  const Eigen::Matrix3d R = Xb.rot.toRotationMatrix();
  const Eigen::Vector3d h = b.coreHalfExtents();
  const Eigen::Vector3d u = R.transpose() * (p - Xb.pos);
  const Eigen::Vector3d q = u.cwiseMax(-h).cwiseMin(h);
  Eigen::Vector3d nLocal, wLocal = q;
  double core;
  const double gap = (u - q).norm();
  if (gap > 1e-12) {
    nLocal = (u - q) / gap;
    core = gap;
  } else {
    // Inside the core box (or on it): the nearest face, depth negative.
    int k = 0;
    double depth = h[0] - std::abs(u[0]);
    for (int i = 1; i < 3; ++i)
      if (h[i] - std::abs(u[i]) < depth) depth = h[i] - std::abs(u[i]), k = i;
    nLocal = Eigen::Vector3d::Unit(k) * (u[k] < 0 ? -1.0 : 1.0);
    wLocal[k] = nLocal[k] * h[k];
    core = -depth;
  }
  DistanceResult r;
  r.normal = R * nLocal;
  r.distance = core - radius - b.radius;
  r.pointA = p - radius * r.normal;
  r.pointB = Xb.pos + R * wLocal + b.radius * r.normal;
  r.coresOverlap = core < 0;
  return r;
}

void distanceJacobian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                      Eigen::MatrixXd& J) {
  Eigen::MatrixXd Ja, Jb;
  s.jacobianWorldPoint(a, r.pointA, Ja);
  s.jacobianWorldPoint(b, r.pointB, Jb);
  J = r.normal.transpose() * (Ja - Jb);
}

}  // namespace corvid::collision
