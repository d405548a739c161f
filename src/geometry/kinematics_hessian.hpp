#pragma once
/// @file
/// Second derivatives of forward kinematics with respect to q, contracted with a weight
/// vector: lam^T d2y/dq2 for a world point, a body-fixed world vector or the world
/// quaternion y of a frame. These are what exact Hessians of Lagrangians of kinematic
/// constraints are assembled from.
///
/// The formulas: for two q entries i, j moving frame f with i acting before j along the
/// chain (i's joint an ancestor of j's, or the same joint with the lower entry index),
/// d/dq_i of J_j is omega_i x J_j (omega_i the world angular velocity per unit q_i, zero for
/// translations), which is exact for revolute, prismatic, planar and translational joints
/// and for every pair that is not two quaternion entries of the same free joint. For those
/// pairs the normalisation R(u/|u|) is differentiated twice explicitly.
///
/// Every function ADDS into H, which must be scene.numQ() square; H stays symmetric. The
/// state must be current (setQ done); cost O(|dofsOf(f)|^2).

#include <Eigen/Core>

#include "geometry/scene_state.hpp"

namespace corvid::geometry {

/// H += sum_c lam_c d2 p_c / dq dq, p the world position of the point rigidly attached to
/// frame f that is at `worldPoint` now (metres; lam in the unit of the caller's rows per m).
void addPointHessian(const SceneState& s, int f, const Eigen::Vector3d& worldPoint,
                     const Eigen::Vector3d& lam, Eigen::Ref<Eigen::MatrixXd> H);

/// H += sum_c lam_c d2 v_c / dq dq for the world vector v = R_f * localVector.
void addVectorHessian(const SceneState& s, int f, const Eigen::Vector3d& localVector,
                      const Eigen::Vector3d& lam, Eigen::Ref<Eigen::MatrixXd> H);

/// H += sum_c lam_c d2 r_c / dq dq for the world quaternion r = (w, x, y, z) of f (the one
/// SceneState::pose(f).rot holds; lam in the same order).
void addQuaternionHessian(const SceneState& s, int f, const Eigen::Vector4d& lam,
                          Eigen::Ref<Eigen::MatrixXd> H);

/// H += d2 (lam^T R_a^T (p_b - p_a)) / dq dq: the position of frame b's point `localB` in
/// frame a's coordinates (SceneState::relativePosition) contracted with lam (a coordinates).
void addRelativePositionHessian(const SceneState& s, int a, int b, const Eigen::Vector3d& lam,
                                Eigen::Ref<Eigen::MatrixXd> H,
                                const Eigen::Vector3d& localB = Eigen::Vector3d::Zero());

}  // namespace corvid::geometry
