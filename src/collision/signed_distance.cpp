#include "collision/signed_distance.hpp"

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

void distanceJacobian(const geometry::SceneState& s, int a, int b, const DistanceResult& r,
                      Eigen::MatrixXd& J) {
  Eigen::MatrixXd Ja, Jb;
  s.jacobianWorldPoint(a, r.pointA, Ja);
  s.jacobianWorldPoint(b, r.pointB, Jb);
  J = r.normal.transpose() * (Ja - Jb);
}

}  // namespace corvid::collision
