#pragma once
/// @file
/// Internal: quaternion helpers for rotation differences and their derivatives with respect
/// to world angular velocities (dq = 0.5 (0, w) q).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace corvid::pathopt::internal {

/// 3x3 matrix whose column i is vec(left * (0, e_i) * right).
inline Eigen::Matrix3d sandwich(const Eigen::Quaterniond& left, const Eigen::Quaterniond& right) {
  Eigen::Matrix3d M;
  for (int i = 0; i < 3; ++i) {
    Eigen::Quaterniond e(0, 0, 0, 0);
    e.vec()[i] = 1.0;
    M.col(i) = (left * e * right).vec();
  }
  return M;
}

/// Sign that makes the scalar part of q non-negative (q and -q are one rotation).
inline double hemisphere(const Eigen::Quaterniond& q) { return q.w() < 0 ? -1.0 : 1.0; }

}  // namespace corvid::pathopt::internal
