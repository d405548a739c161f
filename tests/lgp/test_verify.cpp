// `corvid verify` checks on synthetic trajectories built from closed-form physics: they pass,
// and each kind of perturbation fails the check it targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "lgp/trajectory.hpp"
#include "common/diagnostics.hpp"
#include "lgp/verify.hpp"

namespace corvid::lgp {
namespace {

using pathopt::ModeEffect;
using pathopt::Predicate;

/// A gripper carries a ball (slices 0-9), throws it at slice 10 (free flight under
/// gravity), the ball lands resting on the bucket at slice 20, whose top is at z = 0.72.
Trajectory throwAndLand() {
  Trajectory t;
  t.dt = 0.05;
  t.slices = 26;
  TrajectoryFrame gripper{"gripperR", "sphere", {0.02}, 0.01, 0, {1, 1, 0}, "gripper", {}, {}};
  TrajectoryFrame ball{"blueBall", "sphere", {0.1}, 0.05, 0.2, {0, 0, 1}, "object", {}, {}};
  TrajectoryFrame bucket{"bucket", "ssBox", {0.3, 0.3, 0.04, 0.01}, 0.01, 0, {0, 1, 0}, "fixed", {}, {}};
  const double vx = 1.0, vz = 2.0, g = 9.81;
  for (int s = 0; s < t.slices; ++s) {
    double x, z;
    std::string mode;
    if (s <= 10) {
      // Carried at the release velocity (constant velocity: zero acceleration at release).
      double tt = (s - 10) * t.dt;
      x = 0.2 + vx * tt;
      z = 1.0 + vz * tt;
      mode = "stable:gripperR";
    }
    if (s > 10 && s < 20) {
      double tt = (s - 10) * t.dt;
      x = 0.2 + vx * tt;
      z = 1.0 + vz * tt - 0.5 * g * tt * tt;
      mode = "free";
    }
    if (s >= 20) {
      double tt = 10 * t.dt;
      x = 0.2 + vx * tt;
      z = 1.0 + vz * tt - 0.5 * g * tt * tt;
      mode = "stable:bucket";
    }
    if (s == 20) mode = "stable:bucket";
    gripper.poses.push_back({s <= 10 ? x : 0.2 + vx * 0.0, 0, s <= 10 ? z + 0.06 : 1.06, 1, 0, 0, 0});
    ball.poses.push_back({x, 0, z, 1, 0, 0, 0});
    ball.modes.push_back(mode);
  }
  // Place the bucket so that the ball's final position rests on its top.
  const auto& last = ball.poses.back();
  for (int s = 0; s < t.slices; ++s) bucket.poses.push_back({last[0], 0, last[2] - 0.05 - 0.02, 1, 0, 0, 0});
  t.frames = {gripper, ball, bucket};
  t.skeleton.push_back({"grasp", {"gripperR", "blueBall"}, 0,
                        {ModeEffect{Predicate::kInside, {"gripperR", "blueBall"}, false},
                         ModeEffect{Predicate::kStaFree, {"gripperR", "blueBall"}, true}}});
  t.skeleton.push_back({"throw", {"gripperR", "blueBall"}, 10,
                        {ModeEffect{Predicate::kDynFree, {"blueBall"}, true}}});
  t.skeleton.push_back({"sit", {"blueBall", "bucket"}, 20,
                        {ModeEffect{Predicate::kStaOn, {"bucket", "blueBall"}, true}}});
  t.goal.push_back({"(on blueBall bucket)", "on", {"blueBall", "bucket"}, false});
  return t;
}

const CheckResult& find(const std::vector<CheckResult>& c, const std::string& name) {
  for (const auto& r : c)
    if (r.name == name) return r;
  throw std::runtime_error("no check " + name);
}

TEST(Verify, ClosedFormThrowPasses) {
  Trajectory t = throwAndLand();
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  for (const auto& c : checks) EXPECT_TRUE(c.ok()) << c.name << " " << c.worst << " " << c.where;
  EXPECT_GT(find(checks, "free flight").count, 5);
  EXPECT_LT(find(checks, "free flight").worst, 1e-9);
  EXPECT_GT(find(checks, "stable position").count, 5);
}

TEST(Verify, WrongGravityFailsFreeFlight) {
  Trajectory t = throwAndLand();
  for (int s = 11; s < 20; ++s) {
    double tt = (s - 10) * t.dt;
    t.frames[1].poses[s][2] += 0.5 * 2.0 * tt * tt;  // as if g were 7.81
  }
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_FALSE(find(checks, "free flight").ok());
  EXPECT_NEAR(find(checks, "free flight").worst, 2.0, 1e-6);
}

TEST(Verify, SlippingGraspFailsStable) {
  Trajectory t = throwAndLand();
  t.frames[1].poses[5][1] += 0.01;
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_FALSE(find(checks, "stable position").ok());
  EXPECT_NEAR(find(checks, "stable position").worst, 0.01, 1e-9);
}

TEST(Verify, SinkingIntoTheBucketFailsPenetrationAndGoalMiss) {
  Trajectory t = throwAndLand();
  for (int s = 20; s < t.slices; ++s) t.frames[1].poses[s][2] -= 0.03;
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "interpenetration").worst, 0.03, 1e-6);
  EXPECT_FALSE(find(checks, "interpenetration").ok());
  EXPECT_FALSE(find(checks, "goal (on blueBall bucket)").ok());

  Trajectory away = throwAndLand();
  for (int s = 20; s < away.slices; ++s) away.frames[1].poses[s][0] += 0.5;
  checks = verifyTrajectory(away, VerifyTolerances{});
  EXPECT_FALSE(find(checks, "goal (on blueBall bucket)").ok());
}

/// A box rests (slices 0-9), the gripper takes it at slice 10 and lifts it with a constant
/// acceleration from there: zero velocity change across the grasp slice. `turn` (rad) and
/// `shift` (m) are added to the box's rotation about z and its x from slice 10 on, as a
/// hand moving or turning at the grasp would carry it; the gripper stays on the box.
Trajectory graspFromRest(double turn, double shift) {
  Trajectory t;
  t.dt = 0.05;
  t.slices = 20;
  TrajectoryFrame gripper{"gripperR", "sphere", {0.02}, 0.01, 0, {1, 1, 0}, "gripper", {}, {}};
  TrajectoryFrame box{"box", "ssBox", {0.1, 0.1, 0.1, 0.02}, 0.02, 0.2, {0, 0, 1}, "object", {}, {}};
  for (int s = 0; s < t.slices; ++s) {
    const int k = std::max(0, s - 10);
    const double z = 0.77 + 0.5 * 2.0 * (k * t.dt) * (k * t.dt);
    const double a = s >= 10 ? turn : 0.0, x = 0.5 + (s >= 10 ? shift : 0.0);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    box.poses.push_back({x, 0, z, q.w(), q.x(), q.y(), q.z()});
    box.modes.push_back(s >= 10 ? "stable:gripperR" : "stable:world");
    gripper.poses.push_back({x, 0, z + 0.07, q.w(), q.x(), q.y(), q.z()});
  }
  t.frames = {gripper, box};
  t.skeleton.push_back({"grasp", {"gripperR", "box"}, 10,
                        {ModeEffect{Predicate::kInside, {"gripperR", "box"}, false},
                         ModeEffect{Predicate::kStaFree, {"gripperR", "box"}, true}}});
  return t;
}

TEST(Verify, AnObjectTakenFromRestDoesNotJumpInVelocityOrStartToTurn) {
  auto checks = verifyTrajectory(graspFromRest(0, 0), VerifyTolerances{});
  for (const auto& c : checks) EXPECT_TRUE(c.ok()) << c.name << " " << c.worst << " " << c.where;
  EXPECT_EQ(find(checks, "switch velocity").count, 1);
  EXPECT_LT(find(checks, "switch velocity").worst, 1e-12);
  EXPECT_LT(find(checks, "switch angular velocity").worst, 1e-12);
  // Turned by 0.02 rad in the grasp slice: 0.4 rad/s (2 sin(0.01) / dt), after none.
  checks = verifyTrajectory(graspFromRest(0.02, 0), VerifyTolerances{});
  EXPECT_FALSE(find(checks, "switch angular velocity").ok());
  EXPECT_NEAR(find(checks, "switch angular velocity").worst, 2 * std::sin(0.01) / 0.05, 1e-9);
  EXPECT_EQ(find(checks, "switch angular velocity").where, "box at slice 10");
  EXPECT_TRUE(find(checks, "switch velocity").ok());
  // Moved by 1 cm in the grasp slice: 0.2 m/s.
  checks = verifyTrajectory(graspFromRest(0, 0.01), VerifyTolerances{});
  EXPECT_FALSE(find(checks, "switch velocity").ok());
  EXPECT_NEAR(find(checks, "switch velocity").worst, 0.2, 1e-9);
  EXPECT_TRUE(find(checks, "switch angular velocity").ok());
}

/// A stick pushes a ball 0.2 m along +x on the table (slices 2-10, then it rests in the push
/// mode), touching it from behind
/// at `elevation` (rad) above the horizontal: 0 from straight behind, pi/2 from on top.
Trajectory pushAt(double elevation) {
  Trajectory t;
  t.dt = 0.05;
  t.slices = 12;
  TrajectoryFrame stick{"stick", "ssBox", {0.2, 0.02, 0.02, 0.01}, 0.01, 0.1, {1, 0, 0}, "tool", {}, {}};
  TrajectoryFrame ball{"ball", "sphere", {0.06}, 0.03, 0.1, {1, 0, 0}, "object", {}, {}};
  const double touch = 0.03 + 0.01 + 0.09;  // ball radius + stick radius + stick core half length
  for (int s = 0; s < t.slices; ++s) {
    const double x = 0.5 + 0.2 * std::clamp((s - 2) / 8.0, 0.0, 1.0);
    ball.poses.push_back({x, 0, 0.75, 1, 0, 0, 0});
    // The stick's axis points at the ball's centre from behind and above.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(elevation, Eigen::Vector3d::UnitY()));
    stick.poses.push_back({x - touch * std::cos(elevation), 0, 0.75 + touch * std::sin(elevation),
                           q.w(), q.x(), q.y(), q.z()});
    ball.modes.push_back(s >= 2 ? "push:table" : "stable:table");
  }
  t.frames = {stick, ball};
  t.skeleton.push_back({"push", {"stick", "ball", "table"}, 2,
                        {ModeEffect{Predicate::kPush, {"stick", "ball", "table"}, true}}});
  return t;
}

TEST(Verify, APushTouchesItsObjectFromBehindNotFromAbove) {
  for (double elevation : {0.0, 0.5, 1.0}) {
    auto checks = verifyTrajectory(pushAt(elevation), VerifyTolerances{});
    EXPECT_EQ(find(checks, "push normal").count, 10);  // slices 2-11
    EXPECT_NEAR(find(checks, "push normal").worst, elevation, 1e-6);
    EXPECT_TRUE(find(checks, "push normal").ok()) << elevation;
  }
  auto checks = verifyTrajectory(pushAt(M_PI / 2), VerifyTolerances{});
  EXPECT_FALSE(find(checks, "push normal").ok());
  EXPECT_NEAR(find(checks, "push normal").worst, M_PI / 2, 1e-6);
}

/// A flying stick (mass 0.5, 1 m/s along +x) strikes a resting ball (0.25) at slice 3 and
/// leaves at vStick; the ball leaves at vBall.
Trajectory strike(double vStick, double vBall, const std::string& strikerMode = "free") {
  Trajectory t;
  t.dt = 0.1;
  t.slices = 5;
  t.gravity = {0, 0, 0};
  TrajectoryFrame stick{"stick", "ssBox", {0.4, 0.04, 0.04, 0.01}, 0.01, 0.5, {}, "object", {}, {}};
  TrajectoryFrame ball{"redBall", "sphere", {0.06}, 0.03, 0.25, {}, "object", {}, {}};
  const double xs[5] = {0.0, 0.1, 0.2, 0.2 + 0.1 * vStick, 0.2 + 0.2 * vStick};
  const double xb[5] = {0.4, 0.4, 0.4, 0.4 + 0.1 * vBall, 0.4 + 0.2 * vBall};
  for (int s = 0; s < 5; ++s) {
    stick.poses.push_back({xs[s], 0, 1, 1, 0, 0, 0});
    ball.poses.push_back({xb[s] + 0.03, 0, 1, 1, 0, 0, 0});
    stick.modes.push_back(strikerMode);
    ball.modes.push_back(s < 3 ? "stable:table" : "free");
  }
  t.frames = {stick, ball};
  t.skeleton.push_back({"hit", {"stick", "redBall"}, 3,
                        {ModeEffect{Predicate::kTouch, {"stick", "redBall"}, false},
                         ModeEffect{Predicate::kImpulse, {"stick", "redBall"}, false},
                         ModeEffect{Predicate::kDynFree, {"redBall"}, true}}});
  return t;
}

TEST(Verify, ImpulseExchangeMomentum) {
  // A flying stick of mass 0.5 moving at 1 m/s stops; a ball of mass 0.25 leaves at 2 m/s.
  // As in the path optimiser, the exchange at slice s is the velocity change into s:
  // (p_s - p_{s-1}) - (p_{s-1} - p_{s-2}).
  Trajectory t = strike(0.0, 2.0);
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse momentum").count, 1);
  EXPECT_NEAR(find(checks, "impulse momentum").worst, 0.0, 1e-12);
  t.frames[1].mass = 0.5;
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse momentum").worst, 0.5, 1e-9);
  // A part rigidly fixed to the striker (a hook's tip) adds its mass to the striker's.
  t.frames[1].mass = 0.25;
  t.frames[0].mass = 0.4;
  TrajectoryFrame tip{"stickTip", "ssBox", {0.2, 0.04, 0.04, 0.01}, 0.01, 0.1, {}, "object", {}, {}};
  for (int s = 0; s < 5; ++s) {
    tip.poses.push_back({t.frames[0].poses[s][0] + 0.5, 0.2, 1, 1, 0, 0, 0});
    tip.modes.push_back("stable:stick");
  }
  t.frames.push_back(tip);
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse momentum").worst, 0.0, 1e-12);
  // A held striker is moved by the robot, which absorbs the reaction: no balance to check.
  for (auto& m : t.frames[0].modes) m = "stable:gripperR";
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse momentum").count, 0);
}

TEST(Verify, ImpulseExchangeGainsNoEnergyAndPushesAlongTheNormal) {
  // Elastic: the stick goes on at 1/3 m/s, the ball leaves at 4/3 (momentum and energy kept):
  // the contact separates at exactly the closing speed, 1 m/s.
  auto checks = verifyTrajectory(strike(1.0 / 3, 4.0 / 3), VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse restitution").count, 1);
  EXPECT_LT(find(checks, "impulse restitution").worst, 1e-9);
  EXPECT_LT(find(checks, "impulse direction").worst, 1e-9);
  EXPECT_LT(find(checks, "impulse momentum").worst, 1e-9);
  // The stick stops and the ball leaves at 2 m/s: momentum kept, energy doubled (separating
  // at 2 m/s after closing at 1).
  checks = verifyTrajectory(strike(0.0, 2.0), VerifyTolerances{});
  EXPECT_LT(find(checks, "impulse momentum").worst, 1e-9);
  EXPECT_NEAR(find(checks, "impulse restitution").worst, 1.0, 1e-9);
  EXPECT_FALSE(find(checks, "impulse restitution").ok());
  // A held stick (the robot absorbs the reaction) that draws back and takes the ball with
  // it: the impulse pulls. Momentum is not checked for a held striker; the direction is.
  checks = verifyTrajectory(strike(-2.0, -1.0, "stable:gripperR"), VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse momentum").count, 0);
  EXPECT_NEAR(find(checks, "impulse direction").worst, 2.0, 1e-9);
  EXPECT_FALSE(find(checks, "impulse direction").ok());
  // No closing speed, yet an impulse: the stick stood still at the ball.
  Trajectory still = strike(0.0, 0.5, "stable:gripperR");
  for (int s = 0; s < 3; ++s) still.frames[0].poses[s][0] = 0.2;
  checks = verifyTrajectory(still, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse restitution").worst, 0.5, 1e-9);
}

/// strike() with a table under the ball, on which the ball slides after the hit.
Trajectory slidingStrike(double vStick, double vBall, const std::string& strikerMode = "free") {
  Trajectory t = strike(vStick, vBall, strikerMode);
  TrajectoryFrame table{"table", "ssBox", {2, 2, 0.04, 0.01}, 0.01, 0, {}, "fixed", {}, {}};
  for (int s = 0; s < t.slices; ++s) table.poses.push_back({0, 0, 0.95, 1, 0, 0, 0});
  t.frames.push_back(table);
  for (int s = 3; s < t.slices; ++s) t.frames[1].modes[s] = "slide:table";
  return t;
}

// A held stick comes down onto a ball resting on the table, and the ball slides off at
// 1 m/s: the normal is the table's, so in the table's plane the impulse has nothing to push
// with. (Until session 18 the check skipped a normal without a component in the plane.)
TEST(Verify, AStrikerOnTopOfASlidingObjectCannotPushItAlongTheTable) {
  // From behind, level with the ball (strike()'s geometry): along the normal.
  Trajectory t = slidingStrike(0.0, 1.0, "stable:gripperR");
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse direction").count, 1);
  EXPECT_LT(find(checks, "impulse direction").worst, 1e-9);
  // From above: the stick's centre over the ball's, its bottom on the ball's top.
  for (int s = 0; s < t.slices; ++s)
    t.frames[0].poses[s] = {0.43, 0, 1.05 + 0.1 * std::max(0, 3 - s), 1, 0, 0, 0};
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse direction").worst, 1.0, 1e-9);
  EXPECT_FALSE(find(checks, "impulse direction").ok());
}

TEST(Verify, AFlyingStrikerOfASlidingObjectReboundsOnlyByItsShareOfTheImpulse) {
  // The ball slides on the table after the hit: momentum balances in the table plane, and
  // across it the flying stick changes by lambda n.z / m, zero for this horizontal normal.
  Trajectory t = slidingStrike(1.0 / 3, 4.0 / 3);
  auto checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse momentum").count, 1);
  EXPECT_LT(find(checks, "impulse momentum").worst, 1e-9);
  // The stick came down at 1 m/s and leaves level: 0.5 kg m/s upwards that no impulse
  // along this normal gave it.
  t.frames[0].poses[0][2] += 0.2;
  t.frames[0].poses[1][2] += 0.1;
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse momentum").worst, 0.5, 1e-6);
}

/// A held ball (radius 3 cm) strikes a bar (0.4 x 0.04, 0.5 kg) resting on the table, 0.1 m
/// off the bar's centre, with an impulse of 0.05 kg m/s at slice 3 (the exchange is the
/// velocity change into slice 3, over which the bar already turns): the bar then slides at
/// 0.1 m/s along the contact's normal and spins at `spin` rad/s about the table's normal;
/// the ball draws back. Euler's equation about the bar's centre gives 0.05 * 0.1 / I.
Trajectory offCentreHit(double spin) {
  Trajectory t;
  t.dt = 0.1;
  t.slices = 8;
  t.gravity = {0, 0, -9.81};
  TrajectoryFrame table{"table", "ssBox", {2, 2, 0.04, 0.01}, 0.01, 0, {}, "fixed", {}, {}};
  TrajectoryFrame bar{"bar", "ssBox", {0.4, 0.04, 0.04, 0.01}, 0.01, 0.5, {}, "object", {}, {}};
  TrajectoryFrame ball{"ball", "sphere", {0.06}, 0.03, 0.25, {}, "object", {}, {}};
  auto turn = [](double a) { return Eigen::Rotation2Dd(a).toRotationMatrix(); };
  const Eigen::Vector2d d = turn(spin * t.dt) * Eigen::Vector2d::UnitY();  // the impulse's direction
  const Eigen::Vector2d hit = 0.1 * t.dt * d + turn(spin * t.dt) * Eigen::Vector2d(0.1, -0.05);
  for (int s = 0; s < t.slices; ++s) {
    const double k = std::max(0, s - 2) * t.dt;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(spin * k, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector2d o = 0.1 * k * d;
    table.poses.push_back({0, 0, 0.96, 1, 0, 0, 0});
    bar.poses.push_back({o.x(), o.y(), 1, q.w(), q.x(), q.y(), q.z()});
    bar.modes.push_back(s < 3 ? "stable:table" : "slide:table");
    const Eigen::Vector2d b = hit - 0.05 * std::abs(s - 3) * d;
    ball.poses.push_back({b.x(), b.y(), 1, 1, 0, 0, 0});
    ball.modes.push_back("stable:gripperR");
  }
  t.frames = {table, bar, ball};
  t.skeleton.push_back({"hitSlide", {"ball", "bar", "table"}, 3,
                        {ModeEffect{Predicate::kTouch, {"ball", "bar"}, false},
                         ModeEffect{Predicate::kImpulse, {"ball", "bar"}, false},
                         ModeEffect{Predicate::kDynOn, {"table", "bar"}, true}}});
  return t;
}

TEST(Verify, AStruckBodySpinsByTheMomentOfTheImpulseAndKeepsItsSpin) {
  const double I = 0.5 * (0.4 * 0.4 + 0.04 * 0.04) / 12;
  const double spin = 0.05 * 0.1 / I;
  auto checks = verifyTrajectory(offCentreHit(spin), VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse moment").count, 1);
  EXPECT_LT(find(checks, "impulse moment").worst, 1e-6);
  EXPECT_LT(find(checks, "slide spin").worst, 1e-9);
  EXPECT_LT(find(checks, "slide velocity").worst, 1e-9);
  EXPECT_LT(find(checks, "impulse restitution").worst, 1e-9);
  // Spinning the other way needs the impulse's line 0.1 m on the other side of the centre,
  // 0.2 m from the ball that struck: no contact there.
  checks = verifyTrajectory(offCentreHit(-spin), VerifyTolerances{});
  EXPECT_GT(find(checks, "impulse moment").worst, 0.15);
  EXPECT_FALSE(find(checks, "impulse moment").ok());
  // A translational slide (corvid's default model, which ignores the moment) is not
  // checked; neither is a spin change below 1e-3 rad/s.
  checks = verifyTrajectory(offCentreHit(0.0), VerifyTolerances{});
  EXPECT_EQ(find(checks, "impulse moment").count, 0);
  // Half the spin: the line 5 cm from the centre, 2 cm beside the ball (radius 3 cm).
  checks = verifyTrajectory(offCentreHit(0.5 * spin), VerifyTolerances{});
  EXPECT_NEAR(find(checks, "impulse moment").worst, 0.05 - 0.03, 2e-3);
  // A spin that changes in mid-slide: 0.1 rad/s over one slice of 0.1 s at the bar's radius
  // of gyration sqrt(I / m) = 0.116 m is 0.116 m/s^2.
  Trajectory t = offCentreHit(spin);
  for (int s = 6; s < t.slices; ++s) {
    const Eigen::Quaterniond q(
        Eigen::AngleAxisd(spin * (s - 2) * t.dt + 0.01 * (s - 5), Eigen::Vector3d::UnitZ()));
    auto& p = t.frames[1].poses[s];
    p = {p[0], p[1], 1, q.w(), q.x(), q.y(), q.z()};
  }
  checks = verifyTrajectory(t, VerifyTolerances{});
  EXPECT_NEAR(find(checks, "slide spin").worst, std::sqrt(I / 0.5) * 0.1 / 0.1, 1e-3);
}

TEST(Verify, SignedDistanceClosedForms) {
  TrajectoryFrame a{"a", "sphere", {0.1}, 0.05, 0, {}, "object", {}, {}};
  TrajectoryFrame box{"b", "ssBox", {0.4, 0.2, 0.1, 0.02}, 0.02, 0, {}, "object", {}, {}};
  // Sphere centre 0.3 above the box centre: gap = 0.3 - 0.05 (box half height) - 0.05.
  EXPECT_NEAR(frameSignedDistance(a, {0, 0, 0.3, 1, 0, 0, 0}, box, {0, 0, 0, 1, 0, 0, 0}), 0.2, 1e-9);
  // Rotated box (90 deg about z): its 0.4 extent now along y.
  double c = std::sqrt(0.5);
  EXPECT_NEAR(frameSignedDistance(a, {0, 0.5, 0, 1, 0, 0, 0}, box, {0, 0, 0, c, 0, 0, c}),
              0.5 - 0.2 - 0.05, 1e-6);
  // Penetration of 0.01.
  EXPECT_NEAR(frameSignedDistance(a, {0, 0, 0.09, 1, 0, 0, 0}, box, {0, 0, 0, 1, 0, 0, 0}), -0.01, 1e-9);
}

TEST(Verify, JsonRoundTrip) {
  Trajectory t = throwAndLand();
  Trajectory u = parseTrajectory(trajectoryToJson(t), "mem.json");
  EXPECT_EQ(u.slices, t.slices);
  ASSERT_EQ(u.frames.size(), 3u);
  EXPECT_EQ(u.frames[1].modes, t.frames[1].modes);
  EXPECT_EQ(u.frames[1].poses[15], t.frames[1].poses[15]);
  ASSERT_EQ(u.skeleton.size(), 3u);
  EXPECT_EQ(u.skeleton[1].effects[0].predicate, Predicate::kDynFree);
  EXPECT_EQ(u.goal[0].literal, "(on blueBall bucket)");
  EXPECT_THROW(parseTrajectory("{\"format\": \"other\"}", "x.json"), InputError);
}

// Keyframe paths (a P1 or P2 bound) carry the time of each slice; it must be one per slice.
TEST(Verify, SliceTimesRoundTripAndMustMatchTheSlices) {
  Trajectory t = throwAndLand();
  EXPECT_EQ(trajectoryToJson(t).find("\"times\""), std::string::npos);
  for (int k = 0; k < t.slices; ++k) t.times.push_back(0.5 * k * k);
  const std::string text = trajectoryToJson(t);
  EXPECT_EQ(parseTrajectory(text, "mem.json").times, t.times);
  t.times.pop_back();
  try {
    parseTrajectory(trajectoryToJson(t), "short.json");
    FAIL() << "a times list one short must not parse";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("one per slice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace corvid::lgp
