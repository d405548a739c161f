// The end-on contact of a long pusher coming over an object from behind (contactSeed's
// end-on sides of a push towards the robot, docs/stick-puzzles.md): the pusher placed as
// endOnContact says touches the object on its back-top edge, within the push cone, without
// passing through it.
#include <gtest/gtest.h>

#include <cmath>

#include "collision/signed_distance.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/path_problem.hpp"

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
