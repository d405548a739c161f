#include "geometry/shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace corvid::geometry {

const char* shapeTypeName(ShapeType t) {
  switch (t) {
    case ShapeType::kNone:
      return "none";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kCapsule:
      return "capsule";
    case ShapeType::kSsBox:
      return "ssBox";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kConvexMesh:
      return "mesh";
  }
  return "unknown";
}

Shape Shape::sphere(double r) {
  Shape s;
  s.type = ShapeType::kSphere;
  s.radius = r;
  s.size = Eigen::Vector3d::Constant(2 * r);
  return s;
}

Shape Shape::capsule(double length, double r) {
  Shape s;
  s.type = ShapeType::kCapsule;
  s.radius = r;
  s.size = Eigen::Vector3d(2 * r, 2 * r, length + 2 * r);
  return s;
}

Shape Shape::ssBox(const Eigen::Vector3d& extents, double r) {
  Shape s;
  s.type = ShapeType::kSsBox;
  s.radius = r;
  s.size = extents;
  return s;
}

Shape Shape::cylinder(double h, double R, double r) {
  Shape s;
  s.type = ShapeType::kCylinder;
  s.radius = r;
  s.size = Eigen::Vector3d(2 * R, 2 * R, h);
  return s;
}

Shape Shape::convexMesh(std::vector<Eigen::Vector3d> verts, double r) {
  Shape s;
  s.type = ShapeType::kConvexMesh;
  s.radius = r;
  if (!verts.empty()) {
    Eigen::Vector3d lo = verts[0], hi = verts[0];
    for (const auto& v : verts) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    s.size = (hi - lo) + Eigen::Vector3d::Constant(2 * r);
  }
  s.vertices = std::make_shared<const std::vector<Eigen::Vector3d>>(std::move(verts));
  return s;
}

Eigen::Vector3d Shape::coreHalfExtents() const {
  switch (type) {
    case ShapeType::kNone:
    case ShapeType::kSphere:
      return Eigen::Vector3d::Zero();
    case ShapeType::kCapsule:
      return Eigen::Vector3d(0, 0, 0.5 * size.z() - radius);
    case ShapeType::kSsBox:
      return 0.5 * size - Eigen::Vector3d::Constant(radius);
    case ShapeType::kCylinder:
      return Eigen::Vector3d(0.5 * size.x() - radius, 0.5 * size.x() - radius,
                             0.5 * size.z() - radius);
    case ShapeType::kConvexMesh: {
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      if (vertices)
        for (const auto& v : *vertices) m = m.cwiseMax(v.cwiseAbs());
      return m;
    }
  }
  return Eigen::Vector3d::Zero();
}

std::string Shape::validate() const {
  std::ostringstream err;
  if (!(radius >= 0) || !std::isfinite(radius)) {
    err << "radius must be finite and >= 0 (got " << radius << ")";
    return err.str();
  }
  switch (type) {
    case ShapeType::kNone:
      break;
    case ShapeType::kSphere:
      if (!(radius > 0)) err << "a sphere needs a positive radius";
      break;
    case ShapeType::kCapsule:
      if (!(radius > 0))
        err << "a capsule needs a positive radius";
      else if (size.z() < 2 * radius)
        err << "capsule length must be >= 0";
      break;
    case ShapeType::kSsBox:
      if (!(size.minCoeff() > 0))
        err << "ssBox extents must be positive";
      else if (2 * radius > size.minCoeff() + 1e-12)
        err << "ssBox radius " << radius << " exceeds half the smallest extent "
            << 0.5 * size.minCoeff();
      break;
    case ShapeType::kCylinder:
      if (!(size.x() > 0 && size.z() > 0))
        err << "cylinder height and radius must be positive";
      else if (radius > 0.5 * size.x() + 1e-12 || 2 * radius > size.z() + 1e-12)
        err << "cylinder rounding radius exceeds its radius or half height";
      break;
    case ShapeType::kConvexMesh:
      if (!vertices || vertices->empty()) err << "a convex mesh needs at least one vertex";
      break;
  }
  return err.str();
}

}  // namespace corvid::geometry
