// Physics of solved bounds, checked from the world poses alone: free flight under gravity,
// momentum exchange along the contact normal, planar constant-velocity slides, a grasp and
// place, and an unreachable target.

#include <gtest/gtest.h>

#include <cmath>

#include "collision/signed_distance.hpp"
#include "io/scene_loader.hpp"
#include "pathopt/bound.hpp"
#include "test_programs.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;

Eigen::Vector3d pos(const BoundResult& r, int t, int frame) { return r.slices.at(t).poses.at(frame).pos; }

Eigen::Vector3d velocityChange(const BoundResult& r, int t, int f) {
  return (pos(r, t, f) - 2 * pos(r, t - 1, f) + pos(r, t - 2, f)) / r.dt;
}

TEST(Physics, ThrownBallFollowsGravityAndReachesTheTarget) {
  SceneSpec spec;
  spec.target = true;
  const Scene scene = armScene(spec);
  const Skeleton sk{{grasp("gripper", "ball"), throwStep("gripper", "ball"), land("ball", "target")}};
  const BoundResult r = solveBound(scene, sk, BoundLevel::kPath, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int ball = scene.index("ball"), target = scene.index("target"), grip = scene.index("gripper");
  const int release = r.switchSlices[1], landing = r.switchSlices[2];
  EXPECT_EQ(r.slices[release - 1].modes[ball], "stable:gripper");
  EXPECT_EQ(r.slices[release].modes[ball], "free");
  const Eigen::Vector3d g(0, 0, -9.81);
  for (int t = release + 1; t < static_cast<int>(r.slices.size()); ++t) {
    const Eigen::Vector3d a = velocityChange(r, t, ball) / r.dt;
    EXPECT_LT((a - g).norm() / 9.81, 1e-4) << "slice " << t << " acceleration " << a.transpose();
  }
  // Released with the gripper's velocity (zero acceleration at the switch slice).
  EXPECT_LT(velocityChange(r, release, ball).norm(), 1e-4);
  // The ball left the arm's reach: it travelled over a metre to the target box.
  EXPECT_GT((pos(r, landing, ball) - pos(r, release, grip)).norm(), 0.5);
  const auto d = collision::shapeDistance(scene.frame(ball).shape, r.slices[landing].poses[ball],
                                          scene.frame(target).shape, r.slices[landing].poses[target]);
  EXPECT_NEAR(d.distance, 0.0, 1e-4);
}

TEST(Physics, FlyingBallHitsRestingBallAlongTheNormal) {
  SceneSpec spec;
  spec.standBall = true;
  const Scene scene = armScene(spec);
  const Skeleton sk{{grasp("gripper", "ball"), throwStep("gripper", "ball"), hit("ball", "ball2")}};
  const BoundResult r = solveBound(scene, sk, BoundLevel::kPath, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int a = scene.index("ball"), b = scene.index("ball2");
  const int s = r.switchSlices[2];
  const double ma = scene.frame(a).mass, mb = scene.frame(b).mass;
  const Eigen::Vector3d dva = velocityChange(r, s, a), dvb = velocityChange(r, s, b);
  ASSERT_GT(dvb.norm(), 0.05) << "the struck ball must start moving";
  EXPECT_LT((ma * dva + mb * dvb).norm(), 1e-4 * mb * dvb.norm() + 1e-6) << "momentum";
  const auto d = collision::shapeDistance(scene.frame(a).shape, r.slices[s].poses[a],
                                          scene.frame(b).shape, r.slices[s].poses[b]);
  EXPECT_NEAR(d.distance, 0.0, 1e-4);
  // Impulse on the struck ball along the normal, pointing away from the striker.
  EXPECT_LT(dvb.normalized().cross(d.normal).norm(), 1e-3);
  EXPECT_LT(dvb.dot(d.normal), 0.0);
  EXPECT_EQ(r.slices[s - 1].modes[b], "stable:world");
  EXPECT_EQ(r.slices[s].modes[b], "free");
}

/// The held ball strikes (the robot absorbs the reaction, the impulse lies in the plane);
/// the struck ball must slide over to the goal block within one phase.
struct HitSlideToGoal {
  Scene scene = armScene([] {
    SceneSpec spec;
    spec.secondBall = true;
    spec.goalBlock = true;
    return spec;
  }());
  Skeleton skeleton{{grasp("gripper", "ball"), hitSlide("ball", "ball2", "table"),
                     land("ball2", "goal")}};
};

TEST(Physics, HitBallSlidesPlanarWithConstantVelocity) {
  const HitSlideToGoal c;
  const Scene& scene = c.scene;
  const BoundResult r = solveBound(scene, c.skeleton, BoundLevel::kPath, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int b = scene.index("ball2");
  const int s = r.switchSlices[1];
  const int T = static_cast<int>(r.slices.size());
  EXPECT_EQ(r.slices[s].modes[b], "slide:table");
  const Eigen::Vector3d v0 = (pos(r, s, b) - pos(r, s - 1, b)) / r.dt;
  EXPECT_GT(v0.norm(), 0.05);
  const int arrival = r.switchSlices[2];
  EXPECT_EQ(r.slices[arrival].modes[b], "slide:table");
  for (int t = s; t < T; ++t) {
    EXPECT_NEAR(pos(r, t, b).z(), 0.43, 1e-9) << "planar";
    const Eigen::Vector3d v = (pos(r, t, b) - pos(r, t - 1, b)) / r.dt;
    EXPECT_LT((v - v0).norm(), 1e-4) << "constant velocity at slice " << t;
  }
}

TEST(Physics, SequenceBoundChecksTheImpulseDirectionFromKeyframes) {
  const HitSlideToGoal c;
  const Scene& scene = c.scene;
  const BoundResult r = solveBound(scene, c.skeleton, BoundLevel::kSequence, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  bool hasImpulse = false;
  for (const auto& [group, totals] : r.terms) hasImpulse |= group == "impulse";
  EXPECT_TRUE(hasImpulse) << "P2 must hold the impulse exchange of the hit";
  // P2 slices: 2j before and 2j + 1 after step j's switch. The struck ball slides from its
  // keyframe at the hit (slice 3) to the one before it arrives (slice 4) away from the
  // striker, along the contact normal at the hit, in the table's plane.
  const int a = scene.index("ball"), b = scene.index("ball2");
  const Eigen::Vector3d move = pos(r, 4, b) - pos(r, 3, b);
  ASSERT_GT(move.norm(), 1e-3) << "the struck ball must move";
  const auto d = collision::shapeDistance(scene.frame(a).shape, r.slices[3].poses[a],
                                          scene.frame(b).shape, r.slices[3].poses[b]);
  EXPECT_NEAR(d.distance, 0.0, 1e-4);
  Eigen::Vector3d n = d.normal;
  n.z() = 0;
  EXPECT_LT(move.normalized().cross(n.normalized()).norm(), 1e-3)
      << "move " << move.transpose() << " normal " << d.normal.transpose();
  EXPECT_LT(move.dot(n), 0.0);
}

/// The held ball pushes the second ball along a straight line on the table, then sets it
/// down. The push rows of the model (seed Table I): the pushed ball moves on a line, touches
/// the pusher, and the contact normal has no horizontal component across the line and none
/// against it (the pusher is behind, or above with the default cone of pi/2). The always-run
/// push solved at P3 (RSS'18 p1's designed push, pinned to the session 8 settings, stopped
/// being P3-feasible with session 12's collision pairs; it stays among the puzzle tests).
TEST(Physics, HeldBallPushesTheOtherAlongAStraightLine) {
  SceneSpec spec;
  spec.secondBall = true;
  const Scene scene = armScene(spec);
  const Skeleton sk{{grasp("gripper", "ball"), push("ball", "ball2", "table"),
                     place("gripper", "ball", "table")}};
  const BoundResult r = solveBound(scene, sk, BoundLevel::kPath, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int a = scene.index("ball"), b = scene.index("ball2");
  const int start = r.switchSlices[1], end = r.switchSlices[2];
  const Eigen::Vector3d line = pos(r, end, b) - pos(r, start, b);
  ASSERT_GT(line.norm(), 0.02) << "the pushed ball must move";
  const Eigen::Vector3d d = line.normalized();
  EXPECT_LT(std::abs(d.z()), 1e-6) << "on the table";
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(d);
  int behind = 0;
  for (int t = start; t < end; ++t) {
    EXPECT_EQ(r.slices[t].modes[b], "push:table") << "slice " << t;
    const Eigen::Vector3d off = pos(r, t, b) - pos(r, start, b);
    EXPECT_LT((off - off.dot(d) * d).norm(), 1e-4) << "straight line, slice " << t;
    // normal from the pusher to the pushed ball
    const auto c = collision::shapeDistance(scene.frame(b).shape, r.slices[t].poses[b],
                                            scene.frame(a).shape, r.slices[t].poses[a]);
    EXPECT_NEAR(c.distance, 0.0, 1e-4) << "touching, slice " << t;
    EXPECT_LT(std::abs(c.normal.dot(across)), 1e-3) << "normal across the line, slice " << t;
    EXPECT_GT(c.normal.dot(d), -1e-3) << "pusher ahead of the ball, slice " << t;
    if (c.normal.dot(d) > std::cos(M_PI / 4)) ++behind;
  }
  // Measured: the pusher starts on top of the ball (normal straight down) and comes round
  // behind it; 7 of the 10 push slices have the normal within 45 degrees of d.
  EXPECT_GE(behind, 5);
}

TEST(Physics, GraspAndPlaceIsFeasibleAndRestsOnTheTray) {
  SceneSpec spec;
  spec.tray = true;
  const Scene scene = armScene(spec);
  const Skeleton sk{{grasp("gripper", "ball"), place("gripper", "ball", "tray")}};
  for (BoundLevel level : {BoundLevel::kPose, BoundLevel::kSequence, BoundLevel::kPath}) {
    const BoundResult r = solveBound(scene, sk, level, testOptions());
    ASSERT_TRUE(r.feasible) << r.briefReport();
    EXPECT_LT(r.equalityViolation + r.inequalityViolation, 1e-3);
    const int ball = scene.index("ball"), tray = scene.index("tray");
    const auto& last = r.slices.back();
    EXPECT_EQ(last.modes[ball], "stable:tray");
    const Eigen::Vector3d rel = last.poses[tray].inverse() * last.poses[ball].pos;
    EXPECT_NEAR(rel.z(), 0.5 * (0.02 + 0.06), 1e-6);
    EXPECT_LE(std::abs(rel.x()), 0.1 - 0.02 + 1e-6);
    EXPECT_LE(std::abs(rel.y()), 0.1 - 0.02 + 1e-6);
    if (level == BoundLevel::kPath) {
      // The ball rests on the tray after the place and sat still in the gripper before.
      const int s = r.switchSlices[1];
      for (int t = s; t < static_cast<int>(r.slices.size()); ++t)
        EXPECT_LT((pos(r, t, ball) - pos(r, s, ball)).norm(), 1e-6);
    }
  }
}

TEST(Physics, TwoArmRobotGraspsAndPlacesOnTheTray) {
  const Scene scene =
      io::loadScene(std::string(CORVID_SOURCE_DIR) + "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  const Skeleton sk{{grasp("gripperR", "box"), place("gripperR", "box", "tray")}};
  const int box = scene.index("box"), tray = scene.index("tray"), gripper = scene.index("gripperR");
  for (bool smooth : {false, true})
  for (BoundLevel level : {BoundLevel::kPose, BoundLevel::kSequence, BoundLevel::kPath}) {
    PathOptions o = testOptions();
    o.slicesPerPhase = 20;
    if (smooth) {
      o.collisionVertexRows = true;
      o.pathToRest = true;
      o.pathBoundPush = 1e-4;
    }
    const BoundResult r = solveBound(scene, sk, level, o);
    ASSERT_TRUE(r.feasible) << r.briefReport();
    EXPECT_LT(r.equalityViolation + r.inequalityViolation, 1e-3);
    const auto& last = r.slices.back();
    EXPECT_EQ(last.modes[box], "stable:tray");
    const Eigen::Vector3d rel = last.poses[tray].inverse() * last.poses[box].pos;
    EXPECT_NEAR(rel.z(), 0.5 * (0.04 + 0.08), 1e-4);
    EXPECT_LE(std::abs(rel.x()), 0.125 - 0.02 + 1e-4);
    EXPECT_LE(std::abs(rel.y()), 0.125 - 0.02 + 1e-4);
    if (level == BoundLevel::kPath) {
      const int g = r.switchSlices[0];
      // At the grasp the gripper point is inside the box (2 cm margin to each face).
      const Eigen::Vector3d inBox = r.slices[g].poses[box].inverse() * r.slices[g].poses[gripper].pos;
      EXPECT_LE(inBox.cwiseAbs().maxCoeff(), 0.04 - 0.02 + 1e-4);
      EXPECT_EQ(r.slices[g].modes[box], "stable:gripperR");
      EXPECT_EQ(r.slices[g - 1].modes[box], "stable:world");
      // The switch rule on the whole pose: the box, at rest before the grasp, does not start
      // to turn with the hand at the grasp slice, and stops turning at the place (it rests
      // on the tray from there on). Rows of 1e-3 rad/s allow 2.5e-5 rad per 25 ms slice.
      auto turn = [&](int t) {
        return r.slices[t - 1].poses[box].rot.angularDistance(r.slices[t].poses[box].rot);
      };
      const int p = r.switchSlices[1];
      EXPECT_LT(turn(g), 1e-4);
      EXPECT_LT(turn(p), 1e-4);
      EXPECT_LT(turn(p + 1), 1e-9);
      // With the smooth P3 options the path ends at rest (the control cost runs one slice
      // past the end; without it the gripper still moves at 0.18 m/s at the last slice).
      // Both take few iterations since the angular switch rule (session 13: 31 and 30,
      // their P2 included; without it 100 and 35).
      const std::size_t T = r.slices.size();
      const double endSpeed =
          (r.slices[T - 1].poses[gripper].pos - r.slices[T - 2].poses[gripper].pos).norm() / r.dt;
      if (smooth) {
        EXPECT_LT(endSpeed, 0.05);
      } else {
        EXPECT_GT(endSpeed, 0.1);
      }
      EXPECT_LT(r.iterations, 60) << r.briefReport();
    }
  }
}

TEST(Physics, UnreachableTargetIsInfeasibleWithinBoundedTime) {
  SceneSpec spec;
  spec.farBall = true;
  const Scene scene = armScene(spec);
  const Skeleton sk{{grasp("gripper", "farBall")}};
  PathOptions o = testOptions();
  o.timeLimit = 2.0;
  for (BoundLevel level : {BoundLevel::kPose, BoundLevel::kSequence, BoundLevel::kPath}) {
    const BoundResult r = solveBound(scene, sk, level, o);
    EXPECT_FALSE(r.feasible) << r.briefReport();
    EXPECT_NE(r.status, BoundStatus::kInvalid);
    EXPECT_GT(r.equalityViolation + r.inequalityViolation, 1.0);  // ~2 m short of the ball
    EXPECT_LT(r.seconds, 2 * o.timeLimit + 1.0);
  }
}

TEST(Physics, MalformedSkeletonsAreReportedNotThrown) {
  const Scene scene = armScene();
  const Skeleton sk{{grasp("gripper", "noSuchFrame")}};
  const BoundResult r = solveBound(scene, sk, BoundLevel::kPose, testOptions());
  EXPECT_EQ(r.status, BoundStatus::kInvalid);
  EXPECT_FALSE(r.feasible);
  EXPECT_NE(r.message.find("noSuchFrame"), std::string::npos);
}

}  // namespace
}  // namespace corvid::pathopt
