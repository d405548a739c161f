// Forward kinematics and finite-difference checks of every Jacobian for every joint type.

#include <gtest/gtest.h>

#include <cmath>

#include "fd_helpers.hpp"
#include "geometry/scene.hpp"
#include "geometry/scene_state.hpp"

namespace corvid::geometry {
namespace {

using testing::kFdTol;
using testing::numericJacobian;

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)); }

/// A chain that uses every joint type, with random origins and posts, plus a side branch.
Scene mixedChain(std::mt19937& rng) {
  Scene sc;
  const JointType types[] = {JointType::kRevolute, JointType::kPrismatic, JointType::kFixed,
                             JointType::kPlanar,   JointType::kTransX,    JointType::kFree,
                             JointType::kRevolute};
  int parent = -1;
  int k = 0;
  for (JointType t : types) {
    Frame f;
    f.name = "f" + std::to_string(k++);
    f.parent = parent;
    f.origin = testing::randomPose(rng);
    f.post = testing::randomPose(rng, 0.2);
    f.joint.type = t;
    f.joint.name = f.name;
    f.joint.axis = testing::randomVec(rng).normalized();
    parent = sc.addFrame(f);
  }
  Frame side;
  side.name = "side";
  side.parent = 3;
  side.origin = testing::randomPose(rng);
  side.joint.type = JointType::kFree;
  side.joint.name = "side";
  sc.addFrame(side);
  return sc;
}

Eigen::VectorXd randomQ(const Scene& sc, std::mt19937& rng) {
  Eigen::VectorXd q = Eigen::VectorXd::Random(sc.numQ());
  for (const auto& b : sc.jointBlocks())
    if (b.type == JointType::kFree) {
      // Deliberately not unit length: the Jacobians must include the normalisation.
      Eigen::Quaterniond r = testing::randomQuat(rng);
      q.segment<4>(b.start + 3) = 1.3 * Eigen::Vector4d(r.w(), r.x(), r.y(), r.z());
    }
  return q;
}

void checkAllJacobians(const Scene& sc, const Eigen::VectorXd& q, std::mt19937& rng) {
  SceneState st(sc);
  for (int f = 0; f < sc.numFrames(); ++f) {
    SCOPED_TRACE("frame " + sc.frame(f).name);
    const Eigen::Vector3d local = testing::randomVec(rng, 0.3);
    const Eigen::Vector3d v = testing::randomVec(rng);
    Eigen::MatrixXd J;
    st.setQ(q);

    st.jacobianPosition(f, local, J);
    auto Jn = numericJacobian(
        st, q, [&](const SceneState& s) { return Eigen::VectorXd(s.position(f, local)); });
    EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol) << "position\n" << J << "\n--\n" << Jn;

    st.jacobianAngular(f, J);
    const Eigen::Matrix3d R0 = st.rotation(f);
    Jn = numericJacobian(st, q, [&](const SceneState& s) {
      Eigen::Map<const Eigen::VectorXd> m(s.rotation(f).data(), 9);
      return Eigen::VectorXd(m);
    });
    Eigen::MatrixXd Jw(3, sc.numQ());
    for (int i = 0; i < sc.numQ(); ++i) {
      Eigen::Map<const Eigen::Matrix3d> dR(Jn.col(i).data());
      Jw.col(i) = vee(dR * R0.transpose());
    }
    EXPECT_LT((J - Jw).lpNorm<Eigen::Infinity>(), kFdTol) << "angular";

    st.jacobianRotation(f, J);
    EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol) << "rotation";

    st.jacobianQuaternion(f, J);
    const Eigen::Quaterniond r0 = st.pose(f).rot;
    Jn = numericJacobian(st, q, [&](const SceneState& s) {
      Eigen::Quaterniond r = s.pose(f).rot;
      if (r.coeffs().dot(r0.coeffs()) < 0) r.coeffs() = -r.coeffs();
      return Eigen::VectorXd(Eigen::Vector4d(r.w(), r.x(), r.y(), r.z()));
    });
    EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol) << "quaternion";

    st.jacobianVector(f, v, J);
    Jn = numericJacobian(st, q,
                         [&](const SceneState& s) { return Eigen::VectorXd(s.rotation(f) * v); });
    EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol) << "vector";

    for (int a = 0; a < sc.numFrames(); ++a) {
      st.relativePosition(a, f, &J, local);
      Jn = numericJacobian(st, q, [&](const SceneState& s) {
        return Eigen::VectorXd(s.relativePosition(a, f, nullptr, local));
      });
      EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol) << "relative to " << sc.frame(a).name;
    }

    // Sparsity: columns outside dofsOf(f) are zero in every Jacobian.
    st.jacobianPosition(f, local, J);
    Eigen::MatrixXd Ja;
    st.jacobianAngular(f, Ja);
    std::vector<bool> allowed(static_cast<size_t>(sc.numQ()), false);
    for (int i : sc.dofsOf(f)) allowed[static_cast<size_t>(i)] = true;
    for (int i = 0; i < sc.numQ(); ++i)
      if (!allowed[static_cast<size_t>(i)]) {
        EXPECT_EQ(J.col(i).norm(), 0.0);
        EXPECT_EQ(Ja.col(i).norm(), 0.0);
      }
  }
}

TEST(Kinematics, EveryJointTypeJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    Scene sc = mixedChain(rng);
    ASSERT_EQ(sc.numQ(), 1 + 1 + 0 + 3 + 1 + 7 + 1 + 7);
    checkAllJacobians(sc, randomQ(sc, rng), rng);
  }
}

TEST(Kinematics, ForwardKinematicsOfSimpleChainIsExact) {
  Scene sc;
  Frame a;
  a.name = "a";
  a.origin = Pose::translation(1, 0, 0);
  a.joint.type = JointType::kRevolute;
  a.joint.axis = Eigen::Vector3d::UnitZ();
  sc.addFrame(a);
  Frame b;
  b.name = "b";
  b.parent = 0;
  b.origin = Pose::translation(0.5, 0, 0);
  b.joint.type = JointType::kPrismatic;
  b.joint.axis = Eigen::Vector3d::UnitX();
  sc.addFrame(b);
  SceneState st(sc);
  st.setQ(Eigen::Vector2d(M_PI / 2, 0.25));
  EXPECT_NEAR((st.pose(1).pos - Eigen::Vector3d(1, 0.75, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR(
      (st.rotation(1) - Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())))
          .norm(),
      0, 1e-14);
}

TEST(Kinematics, FreeJointQuaternionIsNormalised) {
  Scene sc;
  Frame a;
  a.name = "a";
  a.joint.type = JointType::kFree;
  sc.addFrame(a);
  SceneState st(sc);
  Eigen::VectorXd q(7);
  q << 1, 2, 3, 2, 0, 0, 2;  // 90 degrees about z, scaled by 2*sqrt(2)
  st.setQ(q);
  EXPECT_NEAR(st.pose(0).rot.norm(), 1.0, 1e-15);
  EXPECT_NEAR((st.rotation(0) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0,
              1e-14);
  Eigen::MatrixXd J;
  st.jacobianAngular(0, J);
  // Moving along the quaternion itself does not rotate.
  EXPECT_NEAR((J.rightCols<4>() * q.tail<4>()).norm(), 0, 1e-14);
}

TEST(Kinematics, SetQChecksTheSize) {
  std::mt19937 rng(1);
  Scene sc = mixedChain(rng);
  SceneState st(sc);
  EXPECT_THROW(st.setQ(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace corvid::geometry
