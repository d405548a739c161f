// Kinematic switches: world pose kept, q layout and joint identity, Jacobians after switches.

#include <gtest/gtest.h>

#include "fd_helpers.hpp"
#include "geometry/kinematic_switch.hpp"
#include "geometry/scene_state.hpp"

namespace corvid::geometry {
namespace {

using testing::kFdTol;
using testing::numericJacobian;

/// A 2-link arm (revolute, revolute) with a gripper, a table and a box on the table.
Scene armAndBox() {
  Scene sc;
  Frame l1;
  l1.name = "l1";
  l1.origin = Pose::translation(0, 0, 0.5);
  l1.joint.type = JointType::kRevolute;
  l1.joint.name = "j1";
  l1.joint.axis = Eigen::Vector3d::UnitZ();
  sc.addFrame(l1, Eigen::VectorXd::Constant(1, 0.3));
  Frame l2;
  l2.name = "l2";
  l2.parent = 0;
  l2.origin = Pose::translation(0.4, 0, 0);
  l2.joint.type = JointType::kRevolute;
  l2.joint.name = "j2";
  l2.joint.axis = Eigen::Vector3d::UnitY();
  sc.addFrame(l2, Eigen::VectorXd::Constant(1, -0.2));
  Frame g;
  g.name = "gripper";
  g.parent = 1;
  g.origin = Pose::translation(0.3, 0, 0);
  g.roles = kRoleGripper;
  sc.addFrame(g);
  Frame t;
  t.name = "table";
  t.origin = Pose::translation(0.8, 0, 0.35);
  t.shape = Shape::ssBox(Eigen::Vector3d(1, 1, 0.1), 0.01);
  t.roles = kRoleSupport;
  sc.addFrame(t);
  Frame b;
  b.name = "box";
  b.origin = Pose(Eigen::Vector3d(0.7, 0.1, 0.45),
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ())));
  b.shape = Shape::ssBox(Eigen::Vector3d(0.1, 0.1, 0.1), 0.01);
  b.mass = 0.2;
  b.roles = kRoleObject;
  sc.addFrame(b);
  return sc;
}

void expectSamePose(const Pose& a, const Pose& b, double tol = 1e-12) {
  EXPECT_LT((a.pos - b.pos).norm(), tol);
  EXPECT_LT(a.rot.angularDistance(b.rot), tol);
}

TEST(Switches, EveryJointTypeKeepsTheWorldPose) {
  Scene sc = armAndBox();
  SceneState before(sc);
  const int box = sc.index("box");
  for (JointType t : {JointType::kFree, JointType::kPlanar, JointType::kTransX, JointType::kFixed,
                      JointType::kRevolute, JointType::kPrismatic}) {
    SCOPED_TRACE(jointTypeName(t));
    for (const char* parent : {"gripper", "table", "world"}) {
      KinematicSwitch sw;
      sw.frame = "box";
      sw.parent = parent;
      sw.type = t;
      sw.axis = Eigen::Vector3d(1, 2, 3).normalized();
      Configuration c = applySwitch(sc, sc.q0(), sw);
      ASSERT_EQ(c.scene.numQ(), sc.numQ() + jointDim(t));
      ASSERT_EQ(c.q.size(), c.scene.numQ());
      SceneState after(c.scene);
      after.setQ(c.q);
      for (int f = 0; f < sc.numFrames(); ++f) expectSamePose(after.pose(f), before.pose(f));
      EXPECT_EQ(c.scene.frame(box).joint.generation, 1);
      if (jointDim(t) > 0) {
        int k = c.scene.findBlock(box, 1);
        ASSERT_GE(k, 0);
        EXPECT_EQ(c.scene.jointBlocks()[static_cast<size_t>(k)].dim, jointDim(t));
      }
      EXPECT_EQ(c.scene.frame(box).parent, std::string(parent) == "world" ? -1 : sc.index(parent));
    }
  }
}

TEST(Switches, JacobiansAfterSwitchesMatchFiniteDifferences) {
  Scene sc = armAndBox();
  std::mt19937 rng(7);
  // Grasp (free joint on the gripper), then place (planar on the table), then a free flight.
  KinematicSwitch grasp{"box", "gripper", JointType::kFree, Eigen::Vector3d::UnitZ(), {}, {},
                        {},    {}};
  Configuration c1 = applySwitch(sc, sc.q0(), grasp);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q = c1.q;
    q.head(2) += testing::randomVec(rng).head<2>();
    q.segment(2, 3) += testing::randomVec(rng, 0.1);
    SceneState st(c1.scene);
    const int box = c1.scene.index("box");
    Eigen::MatrixXd J;
    const Eigen::Vector3d local(0.05, -0.02, 0.03);
    st.setQ(q);
    st.jacobianPosition(box, local, J);
    auto Jn = numericJacobian(
        st, q, [&](const SceneState& s) { return Eigen::VectorXd(s.position(box, local)); });
    EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol);
    // The arm joints move the grasped box.
    EXPECT_GT(J.col(0).norm(), 0.1);
  }
  KinematicSwitch place{"box", "table", JointType::kPlanar, Eigen::Vector3d::UnitZ(), {}, {},
                        {},    {}};
  Configuration c2 = applySwitch(c1.scene, c1.q, place);
  const int box = c2.scene.index("box");
  EXPECT_EQ(c2.scene.frame(box).joint.generation, 2);
  EXPECT_EQ(c2.scene.findBlock(box, 1), -1);
  SceneState st(c2.scene);
  Eigen::VectorXd q = c2.q;
  q.tail(3) += testing::randomVec(rng, 0.2);
  st.setQ(q);
  Eigen::MatrixXd J;
  st.jacobianQuaternion(box, J);
  const Eigen::Quaterniond r0 = st.pose(box).rot;
  auto Jn = numericJacobian(st, q, [&](const SceneState& s) {
    Eigen::Quaterniond r = s.pose(box).rot;
    if (r.coeffs().dot(r0.coeffs()) < 0) r.coeffs() = -r.coeffs();
    return Eigen::VectorXd(Eigen::Vector4d(r.w(), r.x(), r.y(), r.z()));
  });
  EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), kFdTol);
  // Resting on the table, the arm no longer moves the box.
  st.jacobianPosition(box, Eigen::Vector3d::Zero(), J);
  EXPECT_EQ(J.leftCols(2).norm(), 0.0);
}

TEST(Switches, PrescribedOriginFitsTheJoint) {
  Scene sc = armAndBox();
  KinematicSwitch sw;
  sw.frame = "box";
  sw.parent = "table";
  sw.type = JointType::kPlanar;
  sw.origin = Pose::translation(0, 0, 0.1);  // half heights 0.05 + 0.05
  sw.post = Pose();
  Configuration c = applySwitch(sc, sc.q0(), sw);
  const int s = c.scene.qStart(c.scene.index("box"));
  // Box at (0.7, 0.1) in world, table centre (0.8, 0): relative (-0.1, 0.1), yaw 0.4.
  EXPECT_NEAR(c.q(s), -0.1, 1e-12);
  EXPECT_NEAR(c.q(s + 1), 0.1, 1e-12);
  EXPECT_NEAR(c.q(s + 2), 0.4, 1e-12);
}

TEST(Switches, TransferQLinksTheSameJointAcrossConfigurations) {
  Scene sc = armAndBox();
  KinematicSwitch grasp{"box", "gripper", JointType::kFree, Eigen::Vector3d::UnitZ(), {}, {},
                        {},    {}};
  KinematicSwitch fly{"box", "world", JointType::kFree, Eigen::Vector3d::UnitZ(), {}, {}, {}, {}};
  Configuration c1 = applySwitch(sc, sc.q0(), grasp);
  Configuration c2 = applySwitches(sc, sc.q0(), {grasp, fly});
  Eigen::VectorXd q1 = c1.q;
  q1(0) = 1.234;
  q1(3) = 0.5;
  Eigen::VectorXd q2 = transferQ(c1.scene, q1, c2.scene, c2.q);
  EXPECT_EQ(q2(0), 1.234);              // arm joint exists in both
  EXPECT_EQ(q2.tail(7), c2.q.tail(7));  // the box's generation-2 joint is new: from fill
}

TEST(Switches, RejectsCyclesAndUnknownFrames) {
  Scene sc = armAndBox();
  KinematicSwitch sw{"l1", "gripper", JointType::kFree, Eigen::Vector3d::UnitZ(), {}, {}, {}, {}};
  EXPECT_THROW(applySwitch(sc, sc.q0(), sw), std::invalid_argument);
  sw.frame = "nothing";
  EXPECT_THROW(applySwitch(sc, sc.q0(), sw), std::invalid_argument);
  sw.frame = "box";
  sw.parent = "nothing";
  EXPECT_THROW(applySwitch(sc, sc.q0(), sw), std::invalid_argument);
  sw.parent = "table";
  EXPECT_THROW(applySwitch(sc, Eigen::VectorXd::Zero(5), sw), std::invalid_argument);
}

}  // namespace
}  // namespace corvid::geometry
