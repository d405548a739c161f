// The robots of problems/robots: structure, limits and the start posture of rss18.md.

#include <gtest/gtest.h>

#include "collision/pair_distances.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"

namespace corvid::io {
namespace {

const std::string kRobots = std::string(CORVID_SOURCE_DIR) + "/problems/robots/";

const char* kTwoArm = R"(robot:
  urdf: two_arm.urdf
  pos: [-0.4, 0, 0]
  q0: {right_s0: 0.08, right_s1: -1.0, right_e0: 1.17, right_e1: 1.94, right_w0: -0.67, right_w1: 1.02, right_w2: 0.5,
       left_s0: -0.08, left_s1: -1.0, left_e0: -1.17, left_e1: 1.94, left_w0: 0.67, left_w1: 1.02, left_w2: -0.5}
  grippers: [gripperR, gripperL]
)";

TEST(Robots, TwoArmHasFourteenHingesWithTheLimitsOfRss18) {
  geometry::Scene sc = loadSceneFromString(kTwoArm, kRobots + "inline.yaml");
  ASSERT_EQ(sc.numQ(), 14);
  for (const auto& b : sc.jointBlocks()) EXPECT_EQ(b.type, geometry::JointType::kRevolute);
  const auto names = sc.qNames();
  const Eigen::VectorXd lo = sc.qLower(), hi = sc.qUpper();
  for (int i = 0; i < 14; ++i) {
    const std::string& n = names[static_cast<size_t>(i)];
    const std::string j = n.substr(n.find('_') + 1);
    if (j == "s1") {
      EXPECT_NEAR(lo(i), -2.147, 1e-9);
      EXPECT_NEAR(hi(i), 1.047, 1e-9);
    } else if (j == "e1") {
      EXPECT_NEAR(lo(i), -0.05, 1e-9);
      EXPECT_NEAR(hi(i), 2.618, 1e-9);
    } else if (j == "w1") {
      EXPECT_NEAR(lo(i), -1.5708, 1e-4);
      EXPECT_NEAR(hi(i), 2.094, 1e-9);
    } else if (j == "s0") {
      EXPECT_NEAR(hi(i), 1.70, 0.01);
    }
  }
  EXPECT_EQ(sc.framesWithRole(geometry::kRoleGripper).size(), 2u);
}

TEST(Robots, StartPostureGrippersAreWhereRss18SaysAndMirrored) {
  geometry::Scene sc = loadSceneFromString(kTwoArm, kRobots + "inline.yaml");
  geometry::SceneState st(sc);
  const Eigen::Vector3d r = st.pose(sc.index("gripperR")).pos;
  const Eigen::Vector3d l = st.pose(sc.index("gripperL")).pos;
  // rss18.md: near (0.18, -0.19, 1.12) and (0.18, 0.19, 1.12); our reading gives
  // (0.182, -0.191, 1.121).
  EXPECT_LT((r - Eigen::Vector3d(0.18, -0.19, 1.12)).norm(), 0.01) << r.transpose();
  EXPECT_LT((l - Eigen::Vector3d(0.18, 0.19, 1.12)).norm(), 0.01) << l.transpose();
  EXPECT_NEAR(r.y(), -l.y(), 1e-6);  // the URDF's 9-digit angles break exact symmetry
  // Shoulders at base + (0.064, -+0.259, 0.130) with the torso 1.0 m above the footprint.
  const Eigen::Vector3d s = st.pose(sc.index("right_upper_shoulder")).pos;
  EXPECT_LT((s - Eigen::Vector3d(-0.4 + 0.064, -0.259, 1.130)).norm(), 1e-3) << s.transpose();
  // Reach: about 1 m from shoulder to gripper when stretched (q = 0 except a straight elbow).
  geometry::SceneState straight(sc);
  straight.setQ(Eigen::VectorXd::Zero(14));
  const double reach = (straight.pose(sc.index("gripperR")).pos -
                        straight.pose(sc.index("right_upper_shoulder")).pos)
                           .norm();
  EXPECT_GT(reach, 0.9);
  EXPECT_LT(reach, 1.3);
  // No self-collision at the start posture.
  EXPECT_TRUE(collision::pairsWithin(st, 0.0).empty());
}

TEST(Robots, SingleArmLoads) {
  geometry::Scene sc = loadSceneFromString("robot:\n  urdf: arm7.urdf\n  grippers: [gripper]\n",
                                           kRobots + "inline.yaml");
  EXPECT_EQ(sc.numQ(), 7);
  geometry::SceneState st(sc);
  // At q = 0 the arm stretches forward: about 1 m from the mount to the gripper.
  const double reach = (st.pose(sc.index("gripper")).pos - st.pose(sc.index("mount")).pos).norm();
  EXPECT_GT(reach, 0.9);
  EXPECT_LT(reach, 1.3);
}

}  // namespace
}  // namespace corvid::io
