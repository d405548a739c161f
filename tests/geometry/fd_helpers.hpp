#pragma once
// Central finite differences of scene-state quantities, shared by the geometry tests.

#include <Eigen/Core>
#include <functional>
#include <random>

#include "geometry/scene.hpp"
#include "geometry/scene_state.hpp"

namespace corvid::geometry::testing {

/// Central-difference step and tolerance: truncation error ~ h^2 * |f'''| ~ 1e-12 and
/// round-off ~ eps / h ~ 1e-10 for O(1) quantities, so 1e-7 leaves a wide margin while a
/// wrong column (errors of order 1) cannot pass.
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-7;

/// d value(q) / dq by central differences; value evaluated on `st` after setQ.
inline Eigen::MatrixXd numericJacobian(
    SceneState& st, const Eigen::VectorXd& q,
    const std::function<Eigen::VectorXd(const SceneState&)>& value) {
  st.setQ(q);
  const Eigen::VectorXd v0 = value(st);
  Eigen::MatrixXd J(v0.size(), q.size());
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp(i) += kFdStep;
    qm(i) -= kFdStep;
    st.setQ(qp);
    Eigen::VectorXd vp = value(st);
    st.setQ(qm);
    Eigen::VectorXd vm = value(st);
    J.col(i) = (vp - vm) / (2 * kFdStep);
  }
  st.setQ(q);
  return J;
}

inline Eigen::Quaterniond randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond r(n(rng), n(rng), n(rng), n(rng));
  return r.normalized();
}

inline Eigen::Vector3d randomVec(std::mt19937& rng, double s = 1.0) {
  std::uniform_real_distribution<double> u(-s, s);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

inline Pose randomPose(std::mt19937& rng, double s = 0.5) {
  return Pose(randomVec(rng, s), randomQuat(rng));
}

}  // namespace corvid::geometry::testing
