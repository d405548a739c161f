#pragma once
/// @file
/// Sphere-swept convex shapes: a convex core (point, segment, box, cylinder, convex hull of
/// vertices) swept by a sphere of radius `radius`. All shapes are centred on their frame's
/// origin; capsules and cylinders are aligned with the frame's z axis.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace corvid::geometry {

enum class ShapeType {
  kNone,        ///< no geometry (pure frame)
  kSphere,      ///< core: the origin
  kCapsule,     ///< core: a segment along z
  kSsBox,       ///< core: a box (the outer extents shrunk by 2 * radius)
  kCylinder,    ///< core: a cylinder along z (outer radius and height shrunk by the radius)
  kConvexMesh,  ///< core: the convex hull of `vertices`
};

/// "sphere", "capsule", "ssBox", "cylinder", "mesh" or "none".
const char* shapeTypeName(ShapeType t);

/// One sphere-swept convex shape.
///
/// `size` always holds the full outer extents of the shape's bounding box in its own frame
/// (metres), radius included: sphere (2r,2r,2r); capsule (2r,2r, L+2r) with L the distance
/// between the two cap centres; ssBox (x,y,z); cylinder (2R,2R,h). For a convex mesh `size`
/// is the extent of the vertices plus 2*radius. `radius` is the sweep radius (>= 0).
struct Shape {
  ShapeType type = ShapeType::kNone;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  /// Vertices of the core hull (frame coordinates), only for kConvexMesh; shared so that
  /// copying a Scene stays cheap.
  std::shared_ptr<const std::vector<Eigen::Vector3d>> vertices;

  static Shape sphere(double r);
  /// `length` = distance between the cap centres (core segment length), r = radius.
  static Shape capsule(double length, double r);
  /// Full outer extents and rounding radius; precondition 0 <= r <= min(extents)/2.
  static Shape ssBox(const Eigen::Vector3d& extents, double r);
  /// Outer height h along z, outer radius R, rounding radius r (0 = sharp edges).
  static Shape cylinder(double h, double R, double r = 0.0);
  /// Convex hull of `verts` (frame coordinates) swept by r.
  static Shape convexMesh(std::vector<Eigen::Vector3d> verts, double r = 0.0);

  bool hasGeometry() const { return type != ShapeType::kNone; }
  /// Half extents of the core (the inner box for ssBox; (R-r, R-r, h/2-r) for cylinders;
  /// (0,0,L/2) for capsules; 0 for spheres; for meshes the vertex bounding box).
  Eigen::Vector3d coreHalfExtents() const;
  /// Checks the invariants above; returns an empty string or what is wrong.
  std::string validate() const;
};

}  // namespace corvid::geometry
