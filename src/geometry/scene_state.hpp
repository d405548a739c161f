#pragma once
/// @file
/// Per-thread data of a Scene: the configuration q, the world poses of all frames and the
/// joint axes that the Jacobians are assembled from, computed in one forward pass.
///
/// Jacobian conventions: every Jacobian is dense, rows x scene.numQ(), and is the exact
/// derivative of the corresponding forward-kinematics quantity with respect to the raw q
/// entries (quaternion entries included, see JointType::kFree). Only the columns listed in
/// scene.dofsOf(frame) can be non-zero. Angular Jacobians map qdot to the world-frame
/// angular velocity omega (dR/dq_i = [omega_i]x R).

#include <Eigen/Core>
#include <vector>

#include "geometry/scene.hpp"

namespace corvid::geometry {

class SceneState {
 public:
  /// Binds to `scene` (which must outlive this state) and computes FK at scene.q0().
  explicit SceneState(const Scene& scene);

  const Scene& scene() const { return *scene_; }
  /// Sets q and recomputes all world poses and joint axes. Throws std::invalid_argument
  /// naming both sizes when q.size() != scene.numQ().
  void setQ(const Eigen::VectorXd& q);
  const Eigen::VectorXd& q() const { return q_; }

  /// World pose of frame f (quaternion normalised).
  const Pose& pose(int f) const { return world_[static_cast<size_t>(f)]; }
  /// World rotation matrix of frame f.
  const Eigen::Matrix3d& rotation(int f) const { return rotW_[static_cast<size_t>(f)]; }
  /// World position of a point given in f's coordinates.
  Eigen::Vector3d position(int f, const Eigen::Vector3d& local = Eigen::Vector3d::Zero()) const;

  /// 3 x n: d(world position of the point `local` of frame f)/dq.
  void jacobianPosition(int f, const Eigen::Vector3d& local, Eigen::MatrixXd& J) const;
  /// 3 x n: d(p)/dq for the point rigidly attached to frame f that is at world position
  /// `worldPoint` now (used for witness points of distances).
  void jacobianWorldPoint(int f, const Eigen::Vector3d& worldPoint, Eigen::MatrixXd& J) const;
  /// 3 x n: world angular velocity of frame f per unit qdot.
  void jacobianAngular(int f, Eigen::MatrixXd& J) const;
  /// 4 x n: d(world quaternion (w,x,y,z) of f)/dq, i.e. 0.5 * (0, omega_i) (x) quat.
  void jacobianQuaternion(int f, Eigen::MatrixXd& J) const;
  /// 9 x n: d(vec(R_f))/dq with vec column-major (rows 0-2 = first column of R).
  void jacobianRotation(int f, Eigen::MatrixXd& J) const;
  /// 3 x n: d(R_f * v)/dq for the body-fixed vector v (f coordinates).
  void jacobianVector(int f, const Eigen::Vector3d& v, Eigen::MatrixXd& J) const;

  /// Position of the point `localB` of frame b in the coordinates of frame a:
  /// r = R_a^T (p_b - p_a). When J is non-null it receives dr/dq (3 x n).
  Eigen::Vector3d relativePosition(int a, int b, Eigen::MatrixXd* J,
                                   const Eigen::Vector3d& localB = Eigen::Vector3d::Zero()) const;

  /// Position and angular Jacobians of all frames' origins (what "FK and Jacobians of all
  /// frames in one pass" means here); Jpos[f], Jang[f] are 3 x n.
  void allJacobians(std::vector<Eigen::MatrixXd>& Jpos, std::vector<Eigen::MatrixXd>& Jang) const;

 private:
  /// One q entry's instantaneous motion: a linear velocity `axis` (isAngular = false) or an
  /// angular velocity `axis` about the world point `point`.
  struct DofAxis {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    bool isAngular = false;
  };

  const Scene* scene_;
  Eigen::VectorXd q_;
  std::vector<Pose> world_;
  std::vector<Eigen::Matrix3d> rotW_;
  std::vector<DofAxis> axes_;  ///< one per q entry
};

}  // namespace corvid::geometry
