#pragma once
/// @file
/// Joint types of the kinematic tree and their generalised coordinates.

#include <Eigen/Core>
#include <limits>
#include <string>

namespace corvid::geometry {

/// Joint types. The motion J(q) of a joint acts between the frame's `origin` and `post`
/// transforms (see Frame):
/// - kFixed (0 q entries): J = identity.
/// - kRevolute (1): rotation by q about the unit `axis` (origin coordinates).
/// - kPrismatic (1): translation q * axis.
/// - kFree (7): q = (x, y, z, qw, qx, qy, qz): translation then rotation by the quaternion.
///   Forward kinematics NORMALISES the quaternion entries, R = R(qquat / |qquat|), and the
///   Jacobians are the exact derivatives of that map (they include the projection
///   (I - u u^T)/|qquat|), so the Jacobian columns of the 4 entries span 3 directions and
///   moving along the quaternion itself changes nothing. Keep |qquat| near 1 with a
///   constraint or cost in the optimiser; precondition |qquat| > 1e-9.
/// - kPlanar (3): q = (x, y, phi): translation in the origin's x-y plane, then rotation
///   by phi about the origin's z axis (the seed's x-y-phi joint on a support).
/// - kTransX (1): translation by q along the origin's x axis (the actuated push joint).
enum class JointType { kFixed, kRevolute, kPrismatic, kFree, kPlanar, kTransX };

/// Number of q entries of a joint type (0, 1, 1, 7, 3, 1).
int jointDim(JointType t);
/// "fixed", "revolute", "prismatic", "free", "planar", "transX".
const char* jointTypeName(JointType t);

/// Upper bound on the number of q entries one joint has.
constexpr int kMaxJointDim = 7;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJointDim, 1>;

/// One joint: its type, axis, per-entry limits and identity.
struct Joint {
  JointType type = JointType::kFixed;
  /// URDF joint name for robot joints; for switch-created joints "<frame>#<generation>".
  std::string name;
  /// Unit axis in origin coordinates (kRevolute, kPrismatic only).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Lower/upper limit per q entry (size jointDim(type)); +-infinity when unlimited.
  JointVector lower, upper;
  /// 0 for joints of the loaded scene; k for the joint created by the k-th switch applied
  /// to this frame. (frame index, generation) identifies a joint across configurations.
  int generation = 0;

  int dim() const { return jointDim(type); }
  /// Sets lower/upper to +-infinity with the right size for `type`.
  void setUnlimited();
};

}  // namespace corvid::geometry
