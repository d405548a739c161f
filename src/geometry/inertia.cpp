#include "geometry/inertia.hpp"

#include <stdexcept>

namespace corvid::geometry {

Eigen::Matrix3d shapeInertia(ShapeType type, const Eigen::Vector3d& size, double mass) {
  const double x = size.x(), y = size.y(), z = size.z();
  switch (type) {
    case ShapeType::kNone: return Eigen::Matrix3d::Zero();
    case ShapeType::kSphere: {
      const double r = x / 2;
      return Eigen::Matrix3d::Identity() * (0.4 * mass * r * r);
    }
    case ShapeType::kCapsule:
    case ShapeType::kCylinder: {
      const double r = x / 2;
      const double side = mass * (3 * r * r + z * z) / 12;
      return Eigen::Vector3d(side, side, 0.5 * mass * r * r).asDiagonal();
    }
    case ShapeType::kSsBox:
    case ShapeType::kConvexMesh:
      return Eigen::Vector3d(mass * (y * y + z * z) / 12, mass * (x * x + z * z) / 12,
                             mass * (x * x + y * y) / 12)
          .asDiagonal();
  }
  return Eigen::Matrix3d::Zero();
}

BodyInertia combineParts(const std::vector<MassPart>& parts) {
  BodyInertia b;
  for (const auto& p : parts) {
    b.mass += p.mass;
    b.centre += p.mass * p.position;
  }
  if (!(b.mass > 0)) throw std::invalid_argument("combineParts: the body has no mass");
  b.centre /= b.mass;
  for (const auto& p : parts) {
    const Eigen::Vector3d d = p.position - b.centre;
    b.inertia += p.rotation * p.inertia * p.rotation.transpose() +
                 p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return b;
}

}  // namespace corvid::geometry
