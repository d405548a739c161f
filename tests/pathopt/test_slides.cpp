// Slides after a hit: translational (the struck object keeps its orientation, as in flight)
// and, on the P2 keyframes, one velocity from the hit to the end of the slide; and P3's start
// of a hit by a held striker (the wind-up), on two puzzle scenes.

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "geometry/inertia.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"
#include "optim/problem.hpp"
#include "pathopt/bound.hpp"
#include "pathopt/path_problem.hpp"
#include "test_programs.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;

/// The held ball strikes ball2, which slides on the table while the gripper puts the ball
/// down, and arrives at the goal block.
struct HitSlideThenPlace {
  Scene scene = armScene(with({&SceneSpec::secondBall, &SceneSpec::goalBlock}));
  Skeleton skeleton{{grasp("gripper", "ball"), hitSlide("ball", "ball2", "table"),
                     place("gripper", "ball", "table"), land("ball2", "goal")}};
};

/// Turns ball2 by `angle` about the vertical in every slice where it slides (its planar
/// joint's yaw), i.e. a spin it picked up at the hit.
Eigen::VectorXd turnSlidingBall(const PathProblem& pp, Eigen::VectorXd x, double angle, int* turned) {
  *turned = 0;
  const auto& p = pp.problem();
  for (int i = 0; i < p.numVariables(); ++i) {
    const std::string& n = p.variableName(i);
    if (n.rfind("ball2", 0) == 0 && n.find(".phi@") != std::string::npos) {
      x[i] += angle;
      ++*turned;
    }
  }
  return x;
}

TEST(PhysicsSlides, StruckObjectCannotTurnAtTheHit) {
  const HitSlideThenPlace c;
  for (BoundLevel level : {BoundLevel::kSequence, BoundLevel::kPath}) {
    PathProblem pp(c.scene, c.skeleton, level, testOptions());
    const Eigen::VectorXd x = pp.initialGuess();
    int turned = 0;
    const Eigen::VectorXd y = turnSlidingBall(pp, x, 0.3, &turned);
    ASSERT_GT(turned, 1) << "ball2 slides over several slices";
    // The same turn in every sliding slice: a constant yaw rate (the old P3 model) and free
    // keyframe yaws (the old P2 model) both allowed it; the rotation hold at the hit does not.
    EXPECT_GT(equalityViolation(pp, y) - equalityViolation(pp, x), 0.1)
        << "level " << static_cast<int>(level);
  }
}

TEST(PhysicsSlides, SequenceBoundKeepsOneSlideVelocityAcrossKeyframes) {
  const HitSlideThenPlace c;
  const BoundResult r = solveBound(c.scene, c.skeleton, BoundLevel::kSequence, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int b = c.scene.index("ball2");
  // P2 slices: 2j before and 2j + 1 after step j's switch. ball2 slides from the hit
  // (slice 3) over the place (slices 4, 5) to its arrival (slice 6).
  ASSERT_EQ(r.slices[3].modes[b], "slide:table");
  ASSERT_EQ(r.slices[6].modes[b], "slide:table");
  auto velocity = [&](int t) {
    return Eigen::Vector3d((r.slices[t].poses[b].pos - r.slices[t - 1].poses[b].pos) /
                           (r.slices[t].time - r.slices[t - 1].time));
  };
  const Eigen::Vector3d v = velocity(4);
  EXPECT_GT(v.norm(), 0.05) << "ball2 must be struck";
  for (int t = 5; t <= 6; ++t)
    EXPECT_LT((velocity(t) - v).norm(), 1e-3 * v.norm()) << "keyframe " << t << ": "
                                                         << velocity(t).transpose() << " vs "
                                                         << v.transpose();
  for (int t = 3; t <= 6; ++t)
    EXPECT_LT(r.slices[t].poses[b].rot.angularDistance(r.slices[0].poses[b].rot), 1e-6)
        << "keyframe " << t;
}

TEST(PhysicsSlides, PathBoundSlidesWithoutTurning) {
  const HitSlideThenPlace c;
  const BoundResult r = solveBound(c.scene, c.skeleton, BoundLevel::kPath, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int b = c.scene.index("ball2");
  const int s = r.switchSlices[1];
  const Eigen::Vector3d v0 = (r.slices[s].poses[b].pos - r.slices[s - 1].poses[b].pos) / r.dt;
  EXPECT_GT(v0.norm(), 0.05);
  for (int t = s; t < static_cast<int>(r.slices.size()); ++t) {
    const Eigen::Vector3d v = (r.slices[t].poses[b].pos - r.slices[t - 1].poses[b].pos) / r.dt;
    EXPECT_LT((v - v0).norm(), 1e-4) << "constant velocity at slice " << t;
    EXPECT_LT(r.slices[t].poses[b].rot.angularDistance(r.slices[0].poses[b].rot), 1e-6)
        << "slice " << t;
  }
}

/// A puzzle's scene (problems/DIR/scene.yaml), a skeleton there and its P2 point (with the
/// default options unless given): the start of the P3 solves below.
struct PuzzleStart {
  geometry::Scene scene;
  Skeleton skeleton;
  BoundResult p2;
  PuzzleStart(const std::string& dir, Skeleton sk, const PathOptions& p2Options = PathOptions())
      : scene(io::loadScene(std::string(CORVID_SOURCE_DIR) + "/problems/" + dir + "/scene.yaml")),
        skeleton(std::move(sk)),
        p2(solveBound(scene, skeleton, BoundLevel::kSequence, p2Options)) {}
  BoundResult path(const PathOptions& o) const {
    return solveBound(scene, skeleton, BoundLevel::kPath, o, &p2);
  }
};

TEST(PhysicsSlides, HeldHookSwingsIntoTheHitAtP3) {
  // RSS'18 p1's hitSlide: the right arm pulls the ball towards the robot with the hook's tip,
  // the left gripper takes it. P2 holds the robot still at its keyframes; on the joint-space
  // line between them the tip reaches the ball sideways, at no speed along the ball's new
  // velocity, and P3 stalls on the restitution bound. With the wind-up (the tip's contact
  // point swung into the hit at 2/3 of the ball's velocity, and following through) P3 is
  // feasible from the same P2 point.
  const PuzzleStart p("rss18/p1", {{grasp("gripperR", "stick"),
                                     hitSlide("stickTip", "redBall", "table"),
                                     grasp("gripperL", "redBall")}});
  ASSERT_TRUE(p.p2.feasible) << p.p2.briefReport();
  PathOptions o;
  o.hitWindUpRetry = false;  // the contact point's wind-up alone
  const BoundResult swing = p.path(o);
  EXPECT_TRUE(swing.feasible) << swing.briefReport();
  // Ipopt passes a feasible iterate and leaves it for a lower cost; the kept iterate's
  // patience (15 iterations by default) ends the solve 15 iterations later with it. The
  // solve without it runs on through the same iterates, so it keeps that point or a
  // cheaper one (here it comes back to a cheaper feasible point 135 iterations later: the
  // patience trades the cost of this path for its time; docs/pathopt.md, "Session 15").
  int kept = -1;
  ASSERT_EQ(std::sscanf(swing.message.c_str(), "feasible iterate kept (iteration %d; none better in 15", &kept), 1)
      << swing.message;
  EXPECT_EQ(swing.iterations, kept + 15);
  PathOptions patient = o;
  patient.solver.keptPatience = 0;
  const BoundResult whole = p.path(patient);
  EXPECT_TRUE(whole.feasible) << whole.briefReport();
  EXPECT_GT(whole.iterations, swing.iterations);
  EXPECT_LE(whole.cost, swing.cost);
  o.hitWindUp = false;
  const BoundResult line = p.path(o);
  EXPECT_FALSE(line.feasible) << line.briefReport();
  ASSERT_FALSE(line.worstTerms.empty());
  EXPECT_EQ(line.worstTerms.front().first.rfind("restitution:stickTip,redBall@", 0), 0u)
      << line.briefReport();
}

TEST(PhysicsSlides, ReachPoseMovesNoJointMoreThanItsStepLimitPerStep) {
  // P3's initial guesses move the arm onto a wind-up, a follow-through or a push slice by
  // slice with internal::reachPose. A full damped least-squares step towards a target 15 cm
  // away turns joints by more than kReachMaxStep; reachPose cuts every step to it, and
  // still reaches the target within its 50 steps.
  const geometry::Scene scene = io::loadScene(std::string(CORVID_SOURCE_DIR) +
                                              "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  const int f = scene.find("gripperR");
  const std::vector<int> arm = scene.dofsOf(f);
  ASSERT_GE(arm.size(), 6u);
  const Eigen::VectorXd lo = scene.qLower(), hi = scene.qUpper();
  geometry::SceneState st(scene);
  const Eigen::VectorXd q0 = scene.q0();
  st.setQ(q0);
  geometry::Pose target = st.pose(f);
  target.pos += Eigen::Vector3d(0.1, -0.1, 0.05);
  const double before = (st.pose(f).pos - target.pos).norm();
  Eigen::VectorXd q1 = q0;
  internal::reachPose(st, f, target, arm, lo, hi, q1, 1.0, 1);
  EXPECT_NEAR((q1 - q0).cwiseAbs().maxCoeff(), internal::kReachMaxStep, 1e-12);
  st.setQ(q1);
  EXPECT_LT((st.pose(f).pos - target.pos).norm(), before);
  Eigen::VectorXd q = q0;
  internal::reachPose(st, f, target, arm, lo, hi, q);
  st.setQ(q);
  EXPECT_LT((st.pose(f).pos - target.pos).norm(), 1e-6);
  EXPECT_LT(st.pose(f).rot.angularDistance(target.rot), 1e-6);
}

TEST(PhysicsSlides, AFailedP3WithAHeldStrikerTriesTheOtherWindUp) {
  // push-to-pad's hitSlide of the box with the whole stick: from this P2 point the contact
  // point's wind-up fails (the touch row ends centimetres off) and the origin's succeeds.
  // hitWindUpRetry solves P3 with the second after the first fails.
  PathOptions p2Options;
  p2Options.solver.keptPatience = 0;  // the P2 point where the contact point's P3 fails at the hit
  const PuzzleStart p("puzzles/push-to-pad",
                      {{grasp("gripperR", "stick"), hitSlide("stick", "box", "table"),
                        land("box", "pad")}},
                      p2Options);
  ASSERT_TRUE(p.p2.feasible) << p.p2.briefReport();
  PathOptions o;
  o.hitWindUpRetry = false;
  const BoundResult contact = p.path(o);
  EXPECT_FALSE(contact.feasible) << contact.briefReport();
  o.hitWindUpAtOrigin = true;
  const BoundResult origin = p.path(o);
  EXPECT_TRUE(origin.feasible) << origin.briefReport();
  const BoundResult both = p.path(PathOptions());
  EXPECT_TRUE(both.feasible) << both.briefReport();
  EXPECT_NE(both.message.find("(the striker's origin wound up)"), std::string::npos) << both.message;
  EXPECT_EQ(both.iterations, contact.iterations + origin.iterations);
}

// PathOptions::slideSpin: a held ball strikes the small hook (bar and tip, its centre of mass
// off the bar's origin), which then slides as a rigid body while the ball is put down. P3's solution keeps the hook's
// centre of mass at one velocity and its spin about the table's normal constant after the
// hit, and the spin change is the impulse's moment about the centre of mass over the moment
// of inertia, the impulse through the ball's centre (a ball's contact normal passes through
// it): I dw = ((p_ball - o) x M dv) . z.
TEST(PhysicsSlides, WithSlideSpinAStruckHookSpinsByTheImpulsesMoment) {
  const Scene scene = armScene(with({&SceneSpec::hook}));
  const Skeleton sk{{grasp("gripper", "ball"), hitSlide("ball", "bar", "table"),
                     place("gripper", "ball", "table")}};
  PathOptions o = testOptions();
  o.slideSpin = true;
  const BoundResult p2 = solveBound(scene, sk, BoundLevel::kSequence, o);
  ASSERT_TRUE(p2.feasible) << p2.briefReport();
  const BoundResult r = solveBound(scene, sk, BoundLevel::kPath, o, &p2);
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int bar = scene.index("bar"), tip = scene.index("barTip"), ball = scene.index("ball");
  const double mBar = scene.frame(bar).mass, mTip = scene.frame(tip).mass, M = mBar + mTip;
  auto centre = [&](int t) {
    return Eigen::Vector3d((mBar * r.slices[t].poses[bar].pos + mTip * r.slices[t].poses[tip].pos) / M);
  };
  auto spin = [&](int t) {  // about z over t-1..t
    const Eigen::Quaterniond q = r.slices[t].poses[bar].rot * r.slices[t - 1].poses[bar].rot.conjugate();
    return 2 * (q.w() < 0 ? -1.0 : 1.0) * q.z() / r.dt;
  };
  auto dv = [&](int t) {
    return Eigen::Vector3d(((centre(t) - centre(t - 1)) - (centre(t - 1) - centre(t - 2))) / r.dt);
  };
  const int s = r.switchSlices[1];
  ASSERT_EQ(r.slices[s].modes[bar], "slide:table");
  std::vector<geometry::MassPart> parts;
  for (int f : {bar, tip})
    parts.push_back({scene.frame(f).mass, r.slices[s].poses[f].pos,
                     r.slices[s].poses[f].rot.toRotationMatrix(),
                     geometry::shapeInertia(scene.frame(f).shape.type, scene.frame(f).shape.size,
                                            scene.frame(f).mass)});
  const double I = geometry::combineParts(parts).inertia(2, 2);
  const Eigen::Vector3d impulse = M * dv(s);
  EXPECT_GT(impulse.norm(), 1e-3) << "the hook must be struck";
  const double moment = (r.slices[s].poses[ball].pos - centre(s)).cross(impulse).z();
  const double dw = spin(s) - spin(s - 1);
  EXPECT_NEAR(I * dw, moment, 2e-3 * std::abs(moment) + 1e-6) << "spin change " << dw;
  // This solve strikes the hook with the line of the impulse 7 cm from its centre of mass
  // (0.005 kg m/s): it turns at 0.23 rad/s.
  EXPECT_GT(std::abs(dw), 0.05);
  for (int t = s + 1; t < static_cast<int>(r.slices.size()); ++t) {
    EXPECT_LT(dv(t).norm(), 1e-3) << "the centre of mass slides at one velocity, slice " << t;
    EXPECT_NEAR(spin(t), spin(s), 1e-3) << "the hook keeps its spin, slice " << t;
  }
}

}  // namespace
}  // namespace corvid::pathopt

