// Scene model invariants: frame checks, q layout, rigid bodies and collision filtering.

#include <gtest/gtest.h>

#include "geometry/kinematic_switch.hpp"
#include "geometry/scene.hpp"

namespace corvid::geometry {
namespace {

Frame makeFrame(const std::string& name, int parent, JointType t, Shape s = Shape()) {
  Frame f;
  f.name = name;
  f.parent = parent;
  f.joint.type = t;
  f.joint.name = name;
  f.shape = s;
  return f;
}

TEST(SceneModel, RejectsBadFrames) {
  Scene sc;
  sc.addFrame(makeFrame("a", -1, JointType::kRevolute));
  EXPECT_THROW(sc.addFrame(makeFrame("a", -1, JointType::kFixed)), std::invalid_argument);
  EXPECT_THROW(sc.addFrame(makeFrame("b", 5, JointType::kFixed)), std::invalid_argument);
  EXPECT_THROW(sc.addFrame(makeFrame("", -1, JointType::kFixed)), std::invalid_argument);
  EXPECT_THROW(sc.addFrame(makeFrame("c", -1, JointType::kFixed,
                                     Shape::ssBox(Eigen::Vector3d(0.1, 0.1, 0.1), 0.06))),
               std::invalid_argument);
  EXPECT_THROW(sc.addFrame(makeFrame("d", -1, JointType::kPlanar), Eigen::VectorXd::Zero(2)),
               std::invalid_argument);
  EXPECT_THROW(sc.index("zzz"), std::out_of_range);
  EXPECT_EQ(sc.find("zzz"), -1);
}

TEST(SceneModel, QLayoutFollowsFrameOrder) {
  Scene sc;
  sc.addFrame(makeFrame("a", -1, JointType::kRevolute), Eigen::VectorXd::Constant(1, 0.5));
  sc.addFrame(makeFrame("b", 0, JointType::kFixed));
  sc.addFrame(makeFrame("c", 1, JointType::kPlanar));
  sc.addFrame(makeFrame("d", -1, JointType::kFree));
  ASSERT_EQ(sc.numQ(), 11);
  ASSERT_EQ(sc.jointBlocks().size(), 3u);
  EXPECT_EQ(sc.qStart(0), 0);
  EXPECT_EQ(sc.qStart(1), -1);
  EXPECT_EQ(sc.qStart(2), 1);
  EXPECT_EQ(sc.qStart(3), 4);
  EXPECT_EQ(sc.q0()(0), 0.5);
  EXPECT_EQ(sc.q0()(7), 1.0);  // identity quaternion w
  EXPECT_EQ(sc.dofsOf(2), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(sc.dofsOf(3), (std::vector<int>{4, 5, 6, 7, 8, 9, 10}));
  auto names = sc.qNames();
  EXPECT_EQ(names[0], "a");
  EXPECT_EQ(names[3], "c.phi");
  EXPECT_EQ(names[7], "d.qw");
  EXPECT_TRUE(std::isinf(sc.qLower()(0)));
}

TEST(SceneModel, RigidBodiesAndCollisionPairs) {
  const Shape box = Shape::ssBox(Eigen::Vector3d(0.1, 0.1, 0.1), 0.01);
  Scene sc;
  int link1 = sc.addFrame(makeFrame("link1", -1, JointType::kRevolute, box));
  int link2 = sc.addFrame(makeFrame("link2", link1, JointType::kRevolute, box));
  int link3 = sc.addFrame(makeFrame("link3", link2, JointType::kRevolute, box));
  int stick = sc.addFrame(makeFrame("stick", -1, JointType::kFixed, box));
  int tip = sc.addFrame(makeFrame("tip", stick, JointType::kFixed, box));
  int ball = sc.addFrame(makeFrame("ball", -1, JointType::kFixed, Shape::sphere(0.03)));
  EXPECT_EQ(sc.bodyRoot(tip), stick);
  EXPECT_FALSE(sc.collisionPairActive(stick, tip));    // same rigid body
  EXPECT_FALSE(sc.collisionPairActive(link1, link2));  // attached bodies
  EXPECT_TRUE(sc.collisionPairActive(link1, link3));
  EXPECT_TRUE(sc.collisionPairActive(tip, ball));
  EXPECT_TRUE(sc.collisionPairActive(link3, tip));
  sc.excludeCollision(link1, link3);
  EXPECT_FALSE(sc.collisionPairActive(link3, link1));
  // Grasping the stick with link3 makes stick and tip a body attached to link3.
  KinematicSwitch grasp{"stick", "link3", JointType::kFree, Eigen::Vector3d::UnitZ(), {}, {},
                        {},      {}};
  Configuration c = applySwitch(sc, sc.q0(), grasp);
  EXPECT_FALSE(c.scene.collisionPairActive(link3, tip));
  EXPECT_TRUE(c.scene.collisionPairActive(link2, tip));
}

}  // namespace
}  // namespace corvid::geometry
