// Finite-difference checks of every term of the built programs (every feature in its real
// context), at random configurations and at solutions (in contact), and of the assembled
// Jacobian against the declared sparsity.

#include <gtest/gtest.h>

#include <random>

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
};

std::vector<Case> cases() {
  const SceneSpec tray = with({&SceneSpec::tray});
  const SceneSpec two = with({&SceneSpec::secondBall});
  const SceneSpec throwSpec = with({&SceneSpec::target});
  const SceneSpec slideGoal = with({&SceneSpec::secondBall, &SceneSpec::goalBlock});
  const SceneSpec flyTarget = with({&SceneSpec::secondBall, &SceneSpec::target});
  return {
      // A hit followed by another step: P2 holds the exchange on the keyframes as well
      // (slide: constant velocity, flight: a ballistic arc between them).
      {"hitSlideLand", slideGoal, {{grasp("gripper", "ball"), hitSlide("ball", "ball2", "table"), land("ball2", "goal")}}},
      {"hitFlyLand", flyTarget, {{grasp("gripper", "ball"), hit("ball", "ball2"), land("ball2", "target")}}},
      {"graspPlace", tray, {{grasp("gripper", "ball"), place("gripper", "ball", "tray")}}},
      {"throwLand", throwSpec, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), land("ball", "target")}}},
      {"hitFlying", two, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), hit("ball", "ball2")}}},
      {"hitSlide", two, {{grasp("gripper", "ball"), throwStep("gripper", "ball"), hitSlide("ball", "ball2", "table")}}},
      {"graspPush", two, {{grasp("gripper", "ball"), push("ball", "ball2", "table"), place("gripper", "ball", "table")}}},
      {"heldHit", two, {{grasp("gripper", "ball"), hit("ball", "ball2")}}},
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

TEST(Features, EveryPredicateAppearsInTheCheckedPrograms) {
  std::set<std::string> groups;
  PathOptions o;
  o.slicesPerPhase = 4;
  for (const Case& c : cases()) {
    const Scene scene = armScene(c.spec);
    PathProblem pp(scene, c.skeleton, BoundLevel::kPath, o);
    for (size_t i = 0; i < pp.problem().terms().size(); ++i) groups.insert(pp.termGroup(i));
  }
  for (const char* g : {"control", "homing", "static", "quaternion", "dynamics", "touch", "impulse",
                        "inside", "above", "collision", "push"})
    EXPECT_TRUE(groups.count(g)) << g;
}

// Box pairs (the two-arm robot's wrist boxes, the box, the table, the tray) get corner rows
// in P3, next to their relaxed distance rows; both match finite differences.
TEST(Features, CornerRowsOfBoxPairsMatchFiniteDifferences) {
  const Scene scene =
      io::loadScene(std::string(CORVID_SOURCE_DIR) + "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  const Skeleton sk{{grasp("gripperR", "box"), place("gripperR", "box", "tray")}};
  PathOptions o;
  o.slicesPerPhase = 4;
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

}  // namespace
}  // namespace corvid::pathopt
