// Finite-difference checks of every term of the built programs (every feature in its real
// context), at random configurations and at solutions (in contact), and of the assembled
// Jacobian against the declared sparsity.

#include <gtest/gtest.h>

#include <cstring>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>

#include "collision/signed_distance.hpp"
#include "io/scene_loader.hpp"
#include "optim/finite_difference.hpp"
#include "optim/solver.hpp"
#include "pathopt/path_problem.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;

struct Case {
  const char* name;
  SceneSpec spec;
  Skeleton skeleton;
  bool slideSpin = false;  ///< PathOptions::slideSpin
};

std::vector<Case> cases() {
  const SceneSpec tray = with({&SceneSpec::tray});
  const SceneSpec two = with({&SceneSpec::secondBall});
  const SceneSpec throwSpec = with({&SceneSpec::target});
  const SceneSpec slideGoal = with({&SceneSpec::secondBall, &SceneSpec::goalBlock});
  const SceneSpec flyTarget = with({&SceneSpec::secondBall, &SceneSpec::target});
  const SceneSpec hook = with({&SceneSpec::secondBall, &SceneSpec::hook});
  return {
      // A hit followed by another step: P2 holds the exchange on the keyframes as well
      // (slide: constant velocity, flight: a ballistic arc between them).
      {"hitSlideLand", slideGoal, {{grasp("gripper", "ball"), hitSlide("ball", "ball2", "table"), land("ball2", "goal")}}},
      {"hitFlyLand", flyTarget, {{grasp("gripper", "ball"), hit("ball", "ball2"), land("ball2", "target")}}},
      // The thrown ball flies on through the grasp of ball2: P2's flight continuity.
      {"throwFlyAcross", flyTarget, {{grasp("gripper", "ball"), throwStep("gripper", "ball"),
                                      grasp("gripper", "ball2"), land("ball", "target")}}},
      {"graspPlace", tray, {{grasp("gripper", "ball"), place("gripper", "ball", "tray")}}},
      {"throwLand", throwSpec, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), land("ball", "target")}}},
      {"hitFlying", two, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), hit("ball", "ball2")}}},
      {"hitSlide", two, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), hitSlide("ball", "ball2", "table")}}},
      {"graspPush", two, {{grasp("gripper", "ball"), push("ball", "ball2", "table"), place("gripper", "ball", "table")}}},
      {"heldHit", two, {{grasp("gripper", "ball"), hit("ball", "ball2")}}},
      // A struck hook spins (its centre of mass is off its origin and off the line of the
      // impulse), and its tip strikes a ball and then a block while it slides: the spin
      // exchanges of the struck and of the sliding striker's body (through a ball's centre,
      // or at a point of the patch of two flat bodies), the tilt hold, the constant spin.
      {"hookSpins", hook, {{grasp("gripper", "ball"), hitSlide("ball", "bar", "table"),
                            hitSlide("barTip", "ball2", "table"), hitSlide("barTip", "block", "table")}},
       true},
  };
}

/// Perturbs x so that checks are not at the special initial point (quaternions stay
/// non-degenerate).
Eigen::VectorXd jitter(const Eigen::VectorXd& x, double amount, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  Eigen::VectorXd y = x;
  for (int i = 0; i < y.size(); ++i) y[i] += u(rng);
  return y;
}

void checkEveryTerm(const PathProblem& pp, const Eigen::VectorXd& x, const std::string& where) {
  const auto& terms = pp.problem().terms();
  ASSERT_FALSE(terms.empty());
  for (size_t i = 0; i < terms.size(); ++i) {
    const optim::JacobianCheck c = optim::checkTerm(*terms[i].term, x, 1e-6, 2e-4);
    EXPECT_TRUE(c.ok) << where << " term " << terms[i].term->name() << ": " << c.report();
  }
}

class EveryFeature : public ::testing::TestWithParam<int> {};

TEST_P(EveryFeature, MatchesFiniteDifferencesOnEveryLevel) {
  const Case c = cases()[GetParam()];
  const Scene scene = armScene(c.spec);
  PathOptions o;
  o.slicesPerPhase = 4;
  o.throwSwingWeight = 10.0;  // the throws' P2s carry the swing term (any positive weight)
  o.slideSpin = c.slideSpin;
  for (BoundLevel level : {BoundLevel::kPose, BoundLevel::kSequence, BoundLevel::kPath}) {
    PathProblem pp(scene, c.skeleton, level, o);
    const std::string where = std::string(c.name) + " P" + std::to_string(static_cast<int>(level));
    checkEveryTerm(pp, jitter(pp.initialGuess(), 0.05, 7), where + " random");
    const optim::JacobianCheck all =
        optim::checkProblem(pp.problem(), jitter(pp.initialGuess(), 0.05, 8), 1e-6, 2e-4);
    EXPECT_TRUE(all.ok) << where << " assembled: " << all.report();
  }
}

INSTANTIATE_TEST_SUITE_P(Skeletons, EveryFeature, ::testing::Range(0, static_cast<int>(cases().size())));

// P2's swept clearance rows (chosen at a point; here every pair, with a candidate distance
// of 10 m): a thrown ball's arc against the resting ball, the struck ball's flight against
// the thrown one; a sliding bar and its tip against the resting balls and the block. The
// struck balls of hitSlideLand and hitFlyLand meet only what they are meant to touch (their
// goal, the table), exempt.
TEST(Features, SweptClearanceMatchesFiniteDifferences) {
  PathOptions o;
  o.sweptCollisions = true;
  o.collisionCandidateDistance = 10;
  o.throwSwingWeight = 10.0;
  int rows = 0;
  for (const char* name : {"hitSlideLand", "hitFlyLand", "throwFlyAcross", "hookSpins"}) {
    Case c;
    for (const Case& k : cases())
      if (std::string(k.name) == name) c = k;
    const Scene scene = armScene(c.spec);
    o.slideSpin = c.slideSpin;
    const PathProblem plain(scene, c.skeleton, BoundLevel::kSequence, o);
    for (unsigned seed : {11u, 12u}) {
      const Eigen::VectorXd x = jitter(plain.initialGuess(), 0.05, seed);
      PathProblem pp(scene, c.skeleton, BoundLevel::kSequence, o, nullptr, nullptr, &x);
      int here = 0;
      for (const auto& t : pp.problem().terms()) here += t.term->name().rfind("swept:", 0) == 0;
      EXPECT_EQ(here > 0, std::string(name) == "throwFlyAcross" || std::string(name) == "hookSpins")
          << name << ": " << here;
      rows += here;
      checkEveryTerm(pp, jitter(x, 0.05, seed + 10), std::string(name) + " swept");
    }
    // Without a point to choose them at, P2 has none (its first solve).
    int none = 0;
    for (const auto& t : plain.problem().terms()) none += t.term->name().rfind("swept:", 0) == 0;
    EXPECT_EQ(none, 0) << name;
  }
  EXPECT_GT(rows, 8);
}

TEST(Features, EveryPredicateAppearsInTheCheckedPrograms) {
  std::set<std::string> groups;
  PathOptions o;
  o.slicesPerPhase = 4;
  for (const Case& c : cases()) {
    const Scene scene = armScene(c.spec);
    o.slideSpin = c.slideSpin;
    PathProblem pp(scene, c.skeleton, BoundLevel::kPath, o);
    for (size_t i = 0; i < pp.problem().terms().size(); ++i) {
      groups.insert(pp.termGroup(i));
      // The impulse group's rows: the exchange, its restitution bound (P3 only) and a flying
      // striker's rebound off a sliding object; and the switch rule's angular rows.
      const std::string name = pp.problem().terms()[i].term->name();
      for (const char* row : {"restitution:", "rebound:", "zeroAngAcc:", "spin:", "spinImpulse:",
                              "strikerSpin:", "tiltHold:", "patch:"})
        if (name.rfind(row, 0) == 0) groups.insert(std::string(row, std::strlen(row) - 1));
    }
  }
  for (const char* g : {"control", "homing", "static", "quaternion", "dynamics", "touch", "impulse",
                        "restitution", "rebound", "zeroAngAcc", "spin", "spinImpulse", "strikerSpin",
                        "tiltHold", "patch", "inside", "above", "collision", "push"})
    EXPECT_TRUE(groups.count(g)) << g;
}

// The switch rule's angular rows: at a grasp and a place (the ball then held fixed to its
// new parent), not at a release into flight (no spin in flight) nor at a landing (exempt
// like an impulse); none with the linear rule only.
TEST(Features, AngularSwitchRowsAreWhereTheObjectIsThenHeldFixed) {
  auto angularRows = [](const char* name, bool rule) {
    Case c;
    for (const Case& k : cases())
      if (std::string(k.name) == name) c = k;
    const Scene scene = armScene(c.spec);
    PathOptions o;
    o.slicesPerPhase = 4;
    o.angularSwitchRule = rule;
    PathProblem pp(scene, c.skeleton, BoundLevel::kPath, o);
    std::vector<std::string> rows;
    for (const auto& t : pp.problem().terms())
      if (t.term->name().rfind("zeroAngAcc:", 0) == 0) rows.push_back(t.term->name());
    return std::make_pair(rows, pp.switchSlices());
  };
  const auto [place, ps] = angularRows("graspPlace", true);
  EXPECT_EQ(place, (std::vector<std::string>{"zeroAngAcc:ball@" + std::to_string(ps[0]),
                                             "zeroAngAcc:ball@" + std::to_string(ps[1])}));
  const auto [thrown, ts] = angularRows("throwLand", true);
  EXPECT_EQ(thrown, (std::vector<std::string>{"zeroAngAcc:ball@" + std::to_string(ts[0])}));
  EXPECT_TRUE(angularRows("graspPlace", false).first.empty());
}

// Box pairs (the two-arm robot's wrist boxes, the box, the table, the tray) get corner rows
// in P3, next to their relaxed distance rows; both match finite differences.
TEST(Features, CornerRowsOfBoxPairsMatchFiniteDifferences) {
  const Scene scene =
      io::loadScene(std::string(CORVID_SOURCE_DIR) + "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  const Skeleton sk{{grasp("gripperR", "box"), place("gripperR", "box", "tray")}};
  PathOptions o;
  o.slicesPerPhase = 4;
  o.collisionVertexRows = true;
  o.collisionCornerDistance = 0.15;
  auto corners = [](const PathProblem& pp) {
    int n = 0;
    for (const auto& t : pp.problem().terms()) n += t.term->name().rfind("corners:", 0) == 0;
    return n;
  };
  // P1 and P2 keep the exact distance (their solves start anywhere and can pass a corner
  // through a plate); P3 starts from a collision-free P2.
  PathProblem coarse(scene, sk, BoundLevel::kSequence, o);
  EXPECT_EQ(corners(coarse), 0);
  const optim::SolverResult p2 = optim::solve(coarse.problem(), coarse.initialGuess(), o.solver);
  PathProblem pp(scene, sk, BoundLevel::kPath, o, &coarse, &p2.x);
  EXPECT_GT(corners(pp), 10);
  for (unsigned seed : {9u, 10u}) {
    const Eigen::VectorXd x = jitter(pp.initialGuess(), 0.02, seed);
    checkEveryTerm(pp, x, "two-arm P3");
    const optim::JacobianCheck all = optim::checkProblem(pp.problem(), x, 1e-6, 2e-4);
    EXPECT_TRUE(all.ok) << all.report();
  }
}

TEST(Features, ContactSideGuidesMatchFiniteDifferencesAndGoRoundTheObject) {
  for (const char* name : {"hitSlideLand", "graspPush"}) {
    Case c;
    for (const Case& k : cases())
      if (std::string(k.name) == name) c = k;
    const Scene scene = armScene(c.spec);
    PathOptions o;
    PathProblem pp(scene, c.skeleton, BoundLevel::kSequence, o);
    const int n = 4;
    std::vector<Eigen::Vector3d> targets;
    for (int k = 0; k < n; ++k) {
      const ContactSeed seed = pp.contactSeed(k, n);
      ASSERT_FALSE(seed.guides.empty()) << name;
      targets.push_back(seed.guides.front().target);
      PathProblem guided(scene, c.skeleton, BoundLevel::kSequence, o);
      guided.addGuides(seed, 1e4);
      EXPECT_EQ(guided.problem().numVariables(), pp.problem().numVariables());
      EXPECT_EQ(guided.problem().terms().size(), pp.problem().terms().size() + seed.guides.size());
      checkEveryTerm(guided, jitter(guided.initialGuess(), 0.05, 11 + k), std::string(name) + " guided");
      if (std::string(name) == "graspPush") {
        ASSERT_EQ(seed.values.size(), 1u);
        EXPECT_EQ(seed.values.front().first, pp.pushAngleVariable(1));
      }
    }
    // The four sides: towards the robot first, then +90, -90 and 180 degrees around ball2,
    // all at the same distance from its centre (0.75, -0.25).
    const Eigen::Vector3d centre(0.75, -0.25, 0.43);
    for (int k = 0; k < n; ++k) EXPECT_NEAR((targets[k] - centre).norm(), (targets[0] - centre).norm(), 1e-9);
    EXPECT_NEAR((targets[0] - centre).normalized().dot((targets[3] - centre).normalized()), -1.0, 1e-9);
    EXPECT_NEAR((targets[1] - centre).normalized().dot((targets[2] - centre).normalized()), -1.0, 1e-9);
    // Side 0 puts the striker beyond the ball, away from the robot at the origin.
    EXPECT_GT((targets[0] - centre).head<2>().dot(centre.head<2>()), 0.0);
  }
}


Case caseNamed(const std::string& name) {
  for (const Case& k : cases())
    if (k.name == name) return k;
  throw std::invalid_argument(name);
}

/// Values of the named terms of pp at x, by term name.
std::map<std::string, Eigen::VectorXd> termValues(const PathProblem& pp, const Eigen::VectorXd& x,
                                                  const std::string& prefix) {
  std::map<std::string, Eigen::VectorXd> out;
  for (const auto& t : pp.problem().terms()) {
    if (t.term->name().rfind(prefix, 0) != 0) continue;
    Eigen::VectorXd v(t.term->dimension());
    Eigen::MatrixXd J(t.term->dimension(), t.term->variables().size());
    t.term->evaluate(x, v, J);
    out[t.term->name()] = v;
  }
  return out;
}

// The push cone: the side row is c . d + cos(cone) <= 0, so that a normal along the
// support's normal (a pusher lying on top of the object) no longer counts as a push.
TEST(Features, PushConeShiftsTheSideRowByItsCosineWithExactJacobians) {
  const Case c = caseNamed("graspPush");
  const Scene scene = armScene(c.spec);
  PathOptions o;
  o.slicesPerPhase = 4;
  o.pushNormalCone = M_PI / 2;  // c . d <= 0
  PathOptions cone = o;
  cone.pushNormalCone = M_PI / 4;
  EXPECT_EQ(cone.validate(), "");
  cone.pushNormalCone = 2.0;
  EXPECT_NE(cone.validate().find("pushNormalCone"), std::string::npos);
  cone.pushNormalCone = M_PI / 4;
  for (BoundLevel level : {BoundLevel::kSequence, BoundLevel::kPath}) {
    PathProblem plain(scene, c.skeleton, level, o), coned(scene, c.skeleton, level, cone);
    const Eigen::VectorXd x = jitter(plain.initialGuess(), 0.05, 21);
    const auto a = termValues(plain, x, "pushSide"), b = termValues(coned, x, "pushSide");
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [name, v] : a) EXPECT_NEAR(b.at(name)[0] - v[0], std::sqrt(0.5), 1e-12) << name;
    EXPECT_EQ(termValues(plain, x, "pushAlign").begin()->second[0],
              termValues(coned, x, "pushAlign").begin()->second[0]);
    checkEveryTerm(coned, x, "push cone");
  }
}

// Guides of a point of a frame, towards a world point or an offset from another frame.
TEST(Features, GuidesOfALocalPointRelativeToAFrameHaveExactValuesAndJacobians) {
  const Case c = caseNamed("graspPush");
  const Scene scene = armScene(c.spec);
  PathOptions o;
  PathProblem pp(scene, c.skeleton, BoundLevel::kSequence, o);
  const int ball = scene.find("ball"), ball2 = scene.find("ball2");
  ContactSeed seed;
  const Eigen::Vector3d local(0.02, -0.01, 0.03), target(-0.1, 0.05, 0.0);
  seed.guides.push_back({ball, 2, target, local, -1});
  seed.guides.push_back({ball, 4, target, local, ball2});
  pp.addGuides(seed, 4.0);
  const Eigen::VectorXd x = jitter(pp.initialGuess(), 0.05, 5);
  checkEveryTerm(pp, x, "guides");
  const auto states = pp.sliceStates(x);
  std::vector<Eigen::VectorXd> values;
  for (const auto& [name, v] : termValues(pp, x, "guide:")) values.push_back(v);
  ASSERT_EQ(values.size(), 2u);
  const geometry::Pose& p2 = states[2].poses[ball];
  const geometry::Pose& p4 = states[4].poses[ball];
  const Eigen::Vector3d world = 2.0 * (p2.pos + p2.rot * local - target);
  const Eigen::Vector3d rel = 2.0 * (p4.pos + p4.rot * local - states[4].poses[ball2].pos - target);
  // Names sort by frame pair: "guide:ball,ball2@4" before "guide:ball,ball@2".
  EXPECT_LT((values[0] - rel).norm(), 1e-12);
  EXPECT_LT((values[1] - world).norm(), 1e-12);
}

// pushContactInit: along the push, P3 starts with the pusher's contact point and rotation
// relative to the pushed object interpolated between the push's two P2 keyframes (the
// straight joint-space line lets them separate).
TEST(PathInit, PushContactInitKeepsThePushersPoseRelativeToTheObject) {
  const Case c = caseNamed("graspPush");
  const Scene scene = armScene(c.spec);
  PathOptions o;
  o.slicesPerPhase = 6;
  // The P2 point this was measured from: the push cone of sessions 4-12 (with pi/3 P2
  // keeps the pusher closer to the ball, and the straight line is off by 3.6 mm only).
  o.pushNormalCone = M_PI / 2;
  PathProblem coarse(scene, c.skeleton, BoundLevel::kSequence, o);
  optim::SolverOptions so = o.solver;
  so.maxIterations = 200;
  const Eigen::VectorXd xc = optim::solve(coarse.problem(), coarse.initialGuess(), so).x;
  const int ball = scene.find("ball"), ball2 = scene.find("ball2");
  const auto keys = coarse.sliceStates(xc);
  // The pusher's contact point in its own frame, averaged over the push's keyframes 3 and 4:
  // the point whose position relative to the object is interpolated.
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  for (int k : {3, 4}) {
    const geometry::Pose& p = keys[k].poses[ball];
    const collision::DistanceResult d = collision::shapeDistance(
        scene.frame(ball).shape, p, scene.frame(ball2).shape, keys[k].poses[ball2]);
    local += 0.5 * (p.rot.conjugate() * (d.pointA - p.pos));
  }
  auto relative = [&](const SliceState& s) {
    const geometry::Pose& y = s.poses[ball2];
    const geometry::Pose& p = s.poses[ball];
    return std::make_pair(Eigen::Vector3d(y.rot.conjugate() * (p.pos + p.rot * local - y.pos)),
                          Eigen::Quaterniond(y.rot.conjugate() * p.rot));
  };
  // P2 slices 2 and 3 are just before and after the push's switch, 4 the push's last.
  const auto r0 = relative(keys[3]), r1 = relative(keys[4]);
  ASSERT_GT((r0.first - r1.first).norm(), 1e-3) << "the keyframes should differ";
  PathOptions on = o;
  on.pushContactInit = true;
  PathProblem line(scene, c.skeleton, BoundLevel::kPath, o, &coarse, &xc);
  PathProblem kept(scene, c.skeleton, BoundLevel::kPath, on, &coarse, &xc);
  const auto sl = line.sliceStates(line.initialGuess()), sk = kept.sliceStates(kept.initialGuess());
  const double t0 = keys[3].time, t1 = keys[4].time;
  int checked = 0;
  double lineError = 0, keptError = 0, lineAngle = 0, keptAngle = 0;
  for (size_t t = 0; t < sk.size(); ++t) {
    if (sk[t].modes[ball2] != "push:table") continue;
    const double lin = std::clamp((sk[t].time - t0) / (t1 - t0), 0.0, 1.0);
    // The kept guess moves the object along the same line, starting and ending at rest.
    const double a = lin * lin * (3 - 2 * lin);
    auto want = [&](double b) { return Eigen::Vector3d((1 - b) * r0.first + b * r1.first); };
    auto wantRot = [&](double b) { return r0.second.slerp(b, r1.second); };
    const auto got = relative(sk[t]), straight = relative(sl[t]);
    keptError = std::max(keptError, (got.first - want(a)).norm());
    keptAngle = std::max(keptAngle, got.second.angularDistance(wantRot(a)));
    lineError = std::max(lineError, (straight.first - want(lin)).norm());
    lineAngle = std::max(lineAngle, straight.second.angularDistance(wantRot(lin)));
    const Eigen::Vector3d p0 = keys[3].poses[ball2].pos, p1 = keys[4].poses[ball2].pos;
    EXPECT_LT((sk[t].poses[ball2].pos - ((1 - a) * p0 + a * p1)).norm(), 1e-12) << "slice " << t;
    EXPECT_LT((sl[t].poses[ball2].pos - ((1 - lin) * p0 + lin * p1)).norm(), 1e-12) << "slice " << t;
    ++checked;
  }
  EXPECT_GE(checked, o.slicesPerPhase);
  // The test arm has five joints: a 6-D relative pose is met as closely as they allow (the
  // puzzles' 7-joint arms meet it exactly).
  std::printf("relative pose error along the push: line %.3g m %.3g rad, kept %.3g m %.3g rad\n",
              lineError, lineAngle, keptError, keptAngle);
  EXPECT_GT(lineError, 5e-3) << "the straight line already keeps the contact";
  EXPECT_LT(keptError, 0.1 * lineError);
  EXPECT_LE(keptAngle, lineAngle + 1e-9);
}


// A pushed object put down on another support is stopped by it, like a landing: no
// zero-acceleration row at that switch (the supports' tops may differ in height: push-to-pad's
// pad is 0.5 mm above the table, a step that row read as 0.02 m/s). Put down on the support
// it was pushed on, the row stays.
TEST(Features, APushedObjectSetOnAnotherSupportIsExemptFromTheSwitchRule) {
  const Scene scene = armScene(with({&SceneSpec::secondBall, &SceneSpec::tray}));
  PathOptions o;
  o.slicesPerPhase = 4;
  auto sit = [](const std::string& support) {
    return SkeletonStep{"sit", {"ball2", support},
                        {effect(Predicate::kAbove, {"ball2", support}),
                         effect(Predicate::kStaOn, {support, "ball2"}, true)}};
  };
  for (const std::string support : {"tray", "table"}) {
    const Skeleton sk{{grasp("gripper", "ball"), push("ball", "ball2", "table"), sit(support)}};
    PathProblem pp(scene, sk, BoundLevel::kPath, o);
    const std::string row = "zeroAcc:ball2@" + std::to_string(pp.switchSlices()[2]);
    int found = 0;
    for (const auto& t : pp.problem().terms()) found += t.term->name() == row;
    EXPECT_EQ(found, support == "tray" ? 0 : 1) << support;
  }
}

}  // namespace
}  // namespace corvid::pathopt
