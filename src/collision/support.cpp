#include "collision/support.hpp"

#include <cmath>

namespace corvid::collision {

namespace {
inline double signOf(double x) { return x < 0 ? -1.0 : 1.0; }
}  // namespace

Eigen::Vector3d coreSupportLocal(const geometry::Shape& s, const Eigen::Vector3d& d) {
  using geometry::ShapeType;
  switch (s.type) {
    case ShapeType::kNone:
    case ShapeType::kSphere:
      return Eigen::Vector3d::Zero();
    case ShapeType::kCapsule:
      return Eigen::Vector3d(0, 0, signOf(d.z()) * (0.5 * s.size.z() - s.radius));
    case ShapeType::kSsBox: {
      const Eigen::Vector3d h = 0.5 * s.size - Eigen::Vector3d::Constant(s.radius);
      return Eigen::Vector3d(signOf(d.x()) * h.x(), signOf(d.y()) * h.y(), signOf(d.z()) * h.z());
    }
    case ShapeType::kCylinder: {
      const double R = 0.5 * s.size.x() - s.radius;
      const double hz = 0.5 * s.size.z() - s.radius;
      const double rho = std::hypot(d.x(), d.y());
      Eigen::Vector3d p(0, 0, signOf(d.z()) * hz);
      if (rho > 1e-300) {
        p.x() = R * d.x() / rho;
        p.y() = R * d.y() / rho;
      }
      return p;
    }
    case ShapeType::kConvexMesh: {
      const auto& vs = *s.vertices;
      size_t best = 0;
      double bestDot = vs[0].dot(d);
      for (size_t i = 1; i < vs.size(); ++i) {
        const double t = vs[i].dot(d);
        if (t > bestDot) {
          bestDot = t;
          best = i;
        }
      }
      return vs[best];
    }
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace corvid::collision
