// The end-on contact of a long pusher coming over an object from behind (contactSeed's
// end-on sides of a push towards the robot, docs/stick-puzzles.md): the pusher placed as
// endOnContact says touches the object on its back-top edge, within the push cone, without
// passing through it.
#include <gtest/gtest.h>

#include <cmath>

#include "collision/signed_distance.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/path_problem.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

struct Placed {
  collision::DistanceResult r;
  Eigen::Vector3d normal;  ///< unit, from the object's witness point to the pusher's
};

// The push goes along d = -x (towards a robot at -x); the object is at the origin.
Placed place(const EndOnContact& c, const geometry::Shape& object, const geometry::Shape& stick) {
  const Eigen::Vector3d d(-1, 0, 0);
  const Eigen::Vector3d end = c.end.x() * d + Eigen::Vector3d(0, 0, c.end.y());
  const Eigen::Vector3d axis = c.axis.x() * d + Eigen::Vector3d(0, 0, c.axis.y());
  const double half = 0.5 * stick.size.x();
  // The stick's local +x points from its centre to the end that meets the object.
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), -axis);
  const geometry::Pose stickPose(end + half * axis, q);
  Placed p;
  p.r = collision::shapeDistance(object, geometry::Pose(), stick, stickPose);
  const Eigen::Vector3d a = p.r.pointA, b = p.r.pointB;
  p.normal = (b - a).normalized();
  return p;
}

TEST(EndOnContact, StickTouchesTheBallsBackTopEdgeInsideTheCone) {
  // RSS'18 p2/p3: the red ball (0.06 box, radius 0.02) and the straight stick.
  const geometry::Shape ball = geometry::Shape::ssBox(Eigen::Vector3d(0.06, 0.06, 0.06), 0.02);
  const geometry::Shape stick = geometry::Shape::ssBox(Eigen::Vector3d(0.8, 0.025, 0.04), 0.01);
  for (double cone : {M_PI / 4, M_PI / 3, M_PI / 2}) {
    const EndOnContact c = endOnContact(0.03, 0.03, 0.02, stick, 0, cone);
    EXPECT_NEAR(c.normalAngle, std::min(cone - 15 * M_PI / 180, 50 * M_PI / 180), 1e-12);
    EXPECT_NEAR(c.tilt + c.normalAngle, M_PI / 2 + 5 * M_PI / 180, 1e-12);
    EXPECT_NEAR(c.axis.norm(), 1.0, 1e-12);
    const Placed p = place(c, ball, stick);
    // 2 mm off the surface, as placed; no overlap of the cores.
    EXPECT_NEAR(p.r.distance, 0.002, 2e-4) << "cone " << cone;
    EXPECT_FALSE(p.r.coresOverlap);
    // The normal points backwards (+x, against d = -x) and up, at normalAngle, in the
    // vertical plane of the push: inside the cone.
    EXPECT_NEAR(p.normal.y(), 0.0, 1e-6);
    EXPECT_GT(p.normal.x(), 0.0);
    EXPECT_NEAR(std::atan2(p.normal.z(), p.normal.x()), c.normalAngle, 0.02) << "cone " << cone;
    EXPECT_LT(std::acos(p.normal.x()), cone);
    // The witness on the stick is at its end: the end face's lower edge, not its lower face
    // resting on the ball (the pusher-on-top contact).
    EXPECT_GT(p.r.pointB.x(), 0.02);
    EXPECT_GT(p.r.pointB.z(), 0.0);
  }
}

TEST(EndOnContact, TheOldFortyDegreeTiltAtTheBallsHeightPassedThroughIt) {
  // The seed before: the end 1 cm behind the ball at its centre's height, the stick tilted
  // 40 degrees over it. Its lower face cuts the ball's back-top edge; endOnContact's does not.
  const geometry::Shape ball = geometry::Shape::ssBox(Eigen::Vector3d(0.06, 0.06, 0.06), 0.02);
  const geometry::Shape stick = geometry::Shape::ssBox(Eigen::Vector3d(0.8, 0.025, 0.04), 0.01);
  EndOnContact old;
  old.end = Eigen::Vector2d(-0.04, 0.0);
  old.tilt = 40 * M_PI / 180;
  old.axis = Eigen::Vector2d(std::cos(old.tilt), std::sin(old.tilt));
  EXPECT_LT(place(old, ball, stick).r.distance, -0.005);
  EXPECT_GT(place(endOnContact(0.03, 0.03, 0.02, stick, 0, M_PI / 2), ball, stick).r.distance, 0.0);
}

// contactSeed's end-on side towards the robot on the 5-joint test arm: a 0.6 m stick on the
// table, ball2 beyond it; the stick's nearer end goes over ball2 from behind as endOnContact
// says, its centre up along the tilt, and the gripper is pulled to the stick's other end at
// the grasp.
TEST(EndOnContact, EndOnSeedPutsTheStickOverTheBallAndTheGripperAtItsFarEnd) {
  using namespace testing;
  Scene scene = armScene(with({&SceneSpec::secondBall}));
  const geometry::Shape stickShape = Shape::ssBox(Eigen::Vector3d(0.6, 0.025, 0.04), 0.01);
  addFixed(scene, "stick", -1, Pose::translation(0.45, -0.45, 0.42), stickShape,
           geometry::kRoleObject | geometry::kRolePusher, 0.2);
  Skeleton sk;
  // A last step after the push, so that the push has a keyframe at its end.
  sk.steps = {grasp("gripper", "stick"), push("stick", "ball2", "table"), land("ball2", "table")};
  PathOptions o;
  o.pushNormalCone = M_PI / 4;
  PathProblem pp(scene, sk, BoundLevel::kSequence, o);
  const ContactSeed seed = pp.contactSeed(0, 8, true);
  const int stick = scene.find("stick"), gripper = scene.find("gripper"), ball = scene.find("ball2");
  const Eigen::Vector3d p(0.75, -0.25, 0.43);
  Eigen::Vector3d d(-0.75, 0.25, 0);  // from ball2 towards the pedestal at the origin
  d.normalize();
  ASSERT_FALSE(seed.guides.empty());
  // The seed takes the half extent of ball2's outer box along d; ball2 is a sphere (radius
  // 0.03), so at this oblique d the stick ends up (along - 0.03) further off.
  const double along = 0.03 * (std::abs(d.x()) + std::abs(d.y()));
  const EndOnContact c = endOnContact(along, 0.03, 0.03,
                                      stickShape, 0, o.pushNormalCone);
  const Eigen::Vector3d end = p + c.end.x() * d + Eigen::Vector3d(0, 0, c.end.y());
  const Eigen::Vector3d centre = end + 0.3 * (c.axis.x() * d + Eigen::Vector3d(0, 0, c.axis.y()));
  const int s0 = pp.switchSlices()[0], s1 = pp.switchSlices()[1];
  int grasps = 0, ends = 0, centres = 0, relative = 0;
  for (const auto& g : seed.guides) {
    if (g.frame == gripper) {
      ++grasps;
      EXPECT_TRUE(g.slice == s0 - 1 || g.slice == s0);
      EXPECT_NEAR((g.target - Eigen::Vector3d(0.2, -0.45, 0.42)).norm(), 0.0, 1e-9);
    } else if (g.frame == stick && g.relativeTo < 0) {
      EXPECT_TRUE(g.slice == s1 - 1 || g.slice == s1);
      if (g.local.norm() > 0) {
        ++ends;
        EXPECT_NEAR((g.local - Eigen::Vector3d(0.3, 0, 0)).norm(), 0.0, 1e-12);
        EXPECT_NEAR((g.target - end).norm(), 0.0, 1e-9);
      } else {
        ++centres;
        EXPECT_NEAR((g.target - centre).norm(), 0.0, 1e-9);
      }
    } else if (g.frame == stick) {
      EXPECT_EQ(g.relativeTo, ball);
      ++relative;
    }
  }
  EXPECT_EQ(grasps, 2);
  EXPECT_EQ(ends, 2);
  EXPECT_EQ(centres, 2);
  EXPECT_EQ(relative, 2);
  // Placed there, the stick is 2 mm off the ball, touching it from behind and above.
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(),
                                                                  (end - centre).normalized());
  const collision::DistanceResult r = collision::shapeDistance(
      scene.frame(ball).shape, Pose::translation(p.x(), p.y(), p.z()), stickShape, Pose(centre, q));
  // (The seed leaves the stick's roll free: rolled this way its core's corner comes 0.3 mm
  // nearer than its face would.)
  EXPECT_NEAR(r.distance, 0.002 + (along - 0.03) * std::cos(c.normalAngle), 5e-4);
  const Eigen::Vector3d n = (r.pointB - r.pointA).normalized();
  EXPECT_LT(std::acos(-n.dot(d) / std::hypot(n.dot(d), n.z()) ), o.pushNormalCone);
  EXPECT_GT(n.z(), 0.0);
  // Pushing away from the robot (side 4 of 8) the stick lies flat behind the ball: no grasp guide.
  for (const auto& g : pp.contactSeed(4, 8, true).guides) EXPECT_NE(g.frame, gripper);
}

TEST(EndOnContact, PushConeOfTheEndOnSidesIsValidated) {
  PathOptions o;
  EXPECT_EQ(o.validate(), "");
  EXPECT_DOUBLE_EQ(o.endOnPushCone, M_PI / 4);
  o.endOnPushCone = 0;
  EXPECT_NE(o.validate().find("endOnPushCone"), std::string::npos);
  o.endOnPushCone = 2.0;
  EXPECT_NE(o.validate().find("endOnPushCone"), std::string::npos);
}

}  // namespace
}  // namespace corvid::pathopt
