#pragma once
/// @file
/// Rigid transforms (SE(3)) as translation + unit quaternion, the currency of the scene model.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace corvid::geometry {

/// A rigid transform X mapping points of a child frame into a parent frame:
/// p_parent = rot * p_child + pos. Quaternions use Eigen's Hamilton convention; when stored
/// in q vectors or files the order is (w, x, y, z).
struct Pose {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();

  Pose() = default;
  Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& r) : pos(p), rot(r) {}

  static Pose identity() { return Pose(); }
  static Pose translation(double x, double y, double z) {
    return Pose(Eigen::Vector3d(x, y, z), Eigen::Quaterniond::Identity());
  }
  /// Rotation about the unit `axis` by `angle` radians, no translation.
  static Pose rotation(const Eigen::Vector3d& axis, double angle) {
    return Pose(Eigen::Vector3d::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));
  }
  /// Roll-pitch-yaw as in URDF: R = Rz(yaw) * Ry(pitch) * Rx(roll).
  static Pose fromRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

  /// Composition: (this * other) maps other's child frame into this pose's parent frame.
  Pose operator*(const Pose& o) const { return Pose(pos + rot * o.pos, rot * o.rot); }
  /// Maps a point of the child frame into the parent frame.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return pos + rot * p; }
  Pose inverse() const {
    Eigen::Quaterniond ri = rot.conjugate();
    return Pose(-(ri * pos), ri);
  }
  Eigen::Matrix3d rotationMatrix() const { return rot.toRotationMatrix(); }
};

}  // namespace corvid::geometry
