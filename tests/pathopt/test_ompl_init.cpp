// The OMPL initialisation of P3: a joint-space segment whose straight line sweeps the arm
// through a post gets a planned free path (checked densely), repeatably for a seed; a
// grasp-and-place whose straight interpolation passes through the post starts P3 from a
// free path and ends feasible.

#include <gtest/gtest.h>

#include "collision/signed_distance.hpp"
#include "geometry/scene_state.hpp"
#include "optim/solver.hpp"
#include "pathopt/bound.hpp"
#include "pathopt/ompl_init.hpp"
#include "pathopt/path_problem.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;

/// The arm scene with a post standing on the table in front of the pedestal: sweeping the
/// arm's yaw from -1 to 1 at its loaded pose drives the hand (at x 0.66, z 0.84) through the
/// post.
Scene postScene() {
  SceneSpec spec;
  spec.tray = true;
  Scene s = armScene(spec);
  addFixed(s, "post", -1, Pose::translation(0.66, 0.0, 0.63),
           Shape::ssBox(Eigen::Vector3d(0.06, 0.06, 0.5), 0.01), geometry::kRoleSupport);
  return s;
}

std::vector<int> robotQ(const Scene& s) {
  std::vector<int> q;
  for (const char* j : {"yaw", "shoulder", "elbow", "wrist", "roll"}) q.push_back(s.qStart(s.index(j)));
  return q;
}

JointPathQuery sweep(const Scene& s) {
  JointPathQuery q;
  q.config = &s;
  q.base = s.q0();
  q.robotQ = robotQ(s);
  q.start.resize(5);
  for (int i = 0; i < 5; ++i) q.start[i] = q.base[q.robotQ[i]];
  q.goal = q.start;
  q.start[0] = -1.0;
  q.goal[0] = 1.0;
  q.timeLimit = 5.0;
  q.seed = 7;
  return q;
}

TEST(OmplInit, PlansAroundThePostWhereTheStraightLineCollides) {
  const Scene s = postScene();
  const JointPathQuery q = sweep(s);
  ASSERT_TRUE(jointStateValid(q, q.start));
  ASSERT_TRUE(jointStateValid(q, q.goal));
  Eigen::VectorXd mid = 0.5 * (q.start + q.goal);
  EXPECT_FALSE(jointStateValid(q, mid)) << "the straight line must hit the post";

  std::vector<Eigen::VectorXd> path;
  ASSERT_EQ(planJointPath(q, path), SegmentPlan::kPlanned);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), q.start);
  EXPECT_EQ(path.back(), q.goal);
  for (size_t i = 1; i < path.size(); ++i) {
    const int steps = 50;
    for (int k = 0; k <= steps; ++k) {
      const Eigen::VectorXd p = path[i - 1] + (path[i] - path[i - 1]) * (double(k) / steps);
      ASSERT_TRUE(jointStateValid(q, p)) << "segment " << i << " step " << k;
    }
  }

  std::vector<Eigen::VectorXd> again;
  ASSERT_EQ(planJointPath(q, again), SegmentPlan::kPlanned);
  ASSERT_EQ(again.size(), path.size()) << "same seed, same path";
  for (size_t i = 0; i < path.size(); ++i) EXPECT_EQ(again[i], path[i]);
}

TEST(OmplInit, KeepsAFreeStraightLine) {
  const Scene s = postScene();
  JointPathQuery q = sweep(s);
  q.start[0] = 0.6;  // both sides beyond the post: nothing in between
  q.goal[0] = 1.0;
  std::vector<Eigen::VectorXd> path;
  EXPECT_EQ(planJointPath(q, path), SegmentPlan::kStraight);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_EQ(path[1], q.goal);
}

/// Smallest signed distance of the post to the hand and the ball over the slices of x.
double postClearance(const Scene& s, const PathProblem& p, const Eigen::VectorXd& x) {
  const int post = s.index("post");
  double least = 1e9;
  for (const SliceState& st : p.sliceStates(x))
    for (const char* f : {"hand", "ball", "foreArm"}) {
      const int i = s.index(f);
      least = std::min(least, collision::shapeDistance(s.frame(post).shape, st.poses[post],
                                                       s.frame(i).shape, st.poses[i])
                                  .distance);
    }
  return least;
}

TEST(OmplInit, GraspAndPlaceAroundThePostStartsFreeAndEndsFeasible) {
  SceneSpec spec;
  spec.tray = true;
  Scene s = armScene(spec);
  // Between the ball (yaw 0.32) and the tray (yaw -0.46), in the way of the carried ball.
  addFixed(s, "post", -1, Pose::translation(0.55, -0.05, 0.6),
           Shape::ssBox(Eigen::Vector3d(0.05, 0.05, 0.4), 0.01), geometry::kRoleSupport);
  const Skeleton sk{{grasp("gripper", "ball"), place("gripper", "ball", "tray")}};
  PathOptions o;
  o.slicesPerPhase = 10;
  o.seed = 3;
  PathProblem coarse(s, sk, BoundLevel::kSequence, o);
  const optim::SolverResult p2 = optim::solve(coarse.problem(), coarse.initialGuess(), o.solver);
  ASSERT_LT(p2.violation.total(), 1e-3) << p2.fullReport();
  PathProblem fine(s, sk, BoundLevel::kPath, o, &coarse, &p2.x);
  const Eigen::VectorXd straight = fine.initialGuess();
  OmplInitReport rep;
  const Eigen::VectorXd planned = omplInitialGuess(s, sk, o, p2.x, straight, &rep);
  EXPECT_LT(postClearance(s, fine, straight), 0.0) << "the straight interpolation hits the post";
  EXPECT_GE(rep.planned, 1) << rep.summary();
  EXPECT_EQ(rep.failed, 0) << rep.summary();
  EXPECT_GE(postClearance(s, fine, planned), -1e-6) << rep.summary();
  EXPECT_EQ(omplInitialGuess(s, sk, o, p2.x, straight), planned) << "repeatable for a seed";

  o.omplInit = true;
  const BoundResult r = solveBound(s, sk, BoundLevel::kPath, o);
  ASSERT_TRUE(r.feasible) << r.briefReport();
  EXPECT_NE(r.message.find("re-planned"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace corvid::pathopt
