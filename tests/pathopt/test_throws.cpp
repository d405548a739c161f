// A thrown striker: P2 keeps it in place through the two slices of a switch (one instant),
// and P3 starts with a swing that releases it at the velocity its flight starts with.

#include <gtest/gtest.h>

#include "optim/problem.hpp"
#include "optim/solver.hpp"
#include "pathopt/bound.hpp"
#include "pathopt/path_problem.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;

/// The gripper throws the ball at ball2, which slides on the table to the goal block.
struct ThrowHitSlide {
  Scene scene = armScene(with({&SceneSpec::secondBall, &SceneSpec::goalBlock}));
  Skeleton skeleton{{grasp("gripper", "ball"), throwStep("gripper", "ball"),
                     hitSlide("ball", "ball2", "table"), land("ball2", "goal")}};
};

PathOptions testOptions() {
  PathOptions o;
  o.slicesPerPhase = 10;
  return o;
}

double equalityViolation(const PathProblem& pp, const Eigen::VectorXd& x) {
  optim::Evaluation e;
  pp.problem().evaluate(x, e);
  return e.equality.value.cwiseAbs().sum();
}

/// x with the position entries of `frame`'s joint at slice t moved by d.
Eigen::VectorXd moved(const PathProblem& pp, Eigen::VectorXd x, const std::string& frame, int t,
                      const Eigen::Vector3d& d) {
  const auto& p = pp.problem();
  const std::string at = "@" + std::to_string(t);
  int found = 0;
  for (int i = 0; i < p.numVariables(); ++i) {
    const std::string& n = p.variableName(i);
    // Variables are named JOINT.ENTRY@SLICE; a frame's joint is FRAME or FRAME#GENERATION.
    const char next = n.size() > frame.size() ? n[frame.size()] : '\0';
    if (n.rfind(frame, 0) != 0 || (next != '.' && next != '#') || n.size() < at.size() ||
        n.compare(n.size() - at.size(), at.size(), at) != 0)
      continue;
    for (int k = 0; k < 3; ++k)
      if (n.find(std::string(".") + "xyz"[k] + "@") != std::string::npos) {
        x[i] += d[k];
        ++found;
      }
  }
  EXPECT_EQ(found, 3) << frame << " at slice " << t;
  return x;
}

TEST(PhysicsThrows, SequenceBoundHoldsAFlyingStrikerThroughTheHitSwitch) {
  const ThrowHitSlide c;
  PathProblem pp(c.scene, c.skeleton, BoundLevel::kSequence, testOptions());
  const std::vector<int> s = pp.switchSlices();
  ASSERT_EQ(s.size(), 4u);
  const Eigen::VectorXd x = pp.initialGuess();
  // The ball flies from the release to the hit: at the slice just before the hit switch its
  // position was free before (P2 has no flight dynamics), so it could jump a metre onto
  // ball2 between the two slices of the switch.
  const Eigen::VectorXd y = moved(pp, x, "ball", s[2] - 1, {0.3, 0.0, 0.0});
  EXPECT_GT(equalityViolation(pp, y) - equalityViolation(pp, x), 0.29);

  const BoundResult r = solveBound(c.scene, c.skeleton, BoundLevel::kSequence, testOptions());
  ASSERT_TRUE(r.feasible) << r.briefReport();
  const int ball = c.scene.index("ball");
  ASSERT_EQ(r.slices[s[2] - 1].modes[ball], "free");
  EXPECT_LT((r.slices[s[2]].poses[ball].pos - r.slices[s[2] - 1].poses[ball].pos).norm(), 1e-6);
}

/// Horizontal release velocity mismatch of the P3 start: |v(last held slice) - v(first
/// flight slice)| over the flight's horizontal speed. (A release upwards, as here, swings only
/// horizontally: from below, the ball picked up from the table would pass through it.)
double releaseMismatch(bool windUp) {
  const ThrowHitSlide c;
  PathOptions o = testOptions();
  o.throwWindUp = windUp;
  PathProblem coarse(c.scene, c.skeleton, BoundLevel::kSequence, o);
  const optim::SolverResult sr = optim::solve(coarse.problem(), coarse.initialGuess(), o.solver);
  EXPECT_EQ(sr.status, optim::SolverStatus::kConverged);
  PathProblem fine(c.scene, c.skeleton, BoundLevel::kPath, o, &coarse, &sr.x);
  const auto slices = fine.sliceStates(fine.initialGuess());
  const int ball = c.scene.index("ball");
  const int s = fine.switchSlices()[1];
  EXPECT_EQ(slices[s - 1].modes[ball], "stable:gripper");
  EXPECT_EQ(slices[s].modes[ball], "free");
  auto v = [&](int t) {
    Eigen::Vector3d d = (slices[t].poses[ball].pos - slices[t - 1].poses[ball].pos) / fine.dt();
    d.z() = 0;
    return d;
  };
  const Eigen::Vector3d flight = v(s + 1);
  EXPECT_GT(flight.norm(), 0.5) << "the ball must be thrown sideways";
  return (v(s) - flight).norm() / flight.norm();
}

TEST(PhysicsThrows, PathStartSwingsTheThrownObjectToItsFlightVelocity) {
  // Without the swing the P2 keyframes release the ball from a still hand.
  EXPECT_GT(releaseMismatch(false), 0.7);
  EXPECT_LT(releaseMismatch(true), 0.35) << "with the swing";
}

}  // namespace
}  // namespace corvid::pathopt
