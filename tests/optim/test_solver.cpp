#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <thread>
#include <vector>

#ifdef CORVID_MUMPS_SKIP_SAVE_SIZE
#include <dlfcn.h>

#include <cstdint>
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void*, std::int64_t*,
                                                                     std::int64_t*);
#endif

#include "lambda_term.hpp"
#include "optim/finite_difference.hpp"
#include "optim/solver.hpp"

namespace corvid::optim {
namespace {

using testing::makeTerm;

// Rosenbrock as sum of squares: r = (10 (y - x^2), 1 - x), minimum 0 at (1, 1). `wait`
// runs before every evaluation.
Problem rosenbrock(std::function<void()> wait = {}) {
  Problem p;
  p.addVariables("x", 2);
  p.addTerm(makeTerm("rosen", 2, {0, 1},
                     [wait](const Eigen::VectorXd& x, auto v, auto j) {
                       if (wait) wait();
                       v[0] = 10 * (x[1] - x[0] * x[0]);
                       v[1] = 1 - x[0];
                       j(0, 0) = -20 * x[0];
                       j(0, 1) = 10;
                       j(1, 0) = -1;
                     },
                     {{0, 0}, {0, 1}, {1, 0}}),
            TermKind::kCost);
  return p;
}

// min (x-2)^2 + (y-1)^2  s.t.  x + y = 1  ->  (1, 0), cost 2.
Problem projectionOntoLine() {
  Problem p;
  p.addVariables("x", 2);
  p.addTerm(makeTerm("dist", 2, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] - 2;
                       v[1] = x[1] - 1;
                       j(0, 0) = 1;
                       j(1, 1) = 1;
                     },
                     {{0, 0}, {1, 1}}),
            TermKind::kCost);
  p.addTerm(makeTerm("line", 1, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] + x[1] - 1;
                       j(0, 0) = 1;
                       j(0, 1) = 1;
                     }),
            TermKind::kEquality);
  return p;
}

// min (x - cx)^2 + (y - cy)^2 with x^2 + y^2 - 1 as an equality or an inequality (<= 0).
Problem nearestToOnUnitCircle(double cx, double cy, TermKind kind) {
  Problem p;
  p.addVariables("x", 2);
  p.addTerm(makeTerm("dist", 2, {0, 1},
                     [cx, cy](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] - cx;
                       v[1] = x[1] - cy;
                       j(0, 0) = 1;
                       j(1, 1) = 1;
                     },
                     {{0, 0}, {1, 1}}),
            TermKind::kCost);
  p.addTerm(makeTerm("circle", 1, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] * x[0] + x[1] * x[1] - 1;
                       j(0, 0) = 2 * x[0];
                       j(0, 1) = 2 * x[1];
                     }),
            kind);
  return p;
}

class BothHessians : public ::testing::TestWithParam<HessianMode> {};

TEST_P(BothHessians, RosenbrockReachesMinimum) {
  Problem p = rosenbrock();
  SolverOptions o;
  o.hessian = GetParam();
  o.tolerance = 1e-10;
  o.acceptableTolerance = 1e-10;
  SolverResult r = solve(p, Eigen::Vector2d(-1.2, 1.0), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-5);
  EXPECT_NEAR(r.x[1], 1.0, 1e-5);
  EXPECT_LT(r.cost, 1e-10);
  EXPECT_GT(r.iterations, 0);
}

TEST_P(BothHessians, EqualityConstrainedProjection) {
  Problem p = projectionOntoLine();
  SolverOptions o;
  o.hessian = GetParam();
  SolverResult r = solve(p, Eigen::Vector2d(0, 0), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], 0.0, 1e-6);
  EXPECT_NEAR(r.cost, 2.0, 1e-6);
  EXPECT_LT(r.violation.total(), 1e-8);
}

TEST_P(BothHessians, InequalityHalfPlaneIsActive) {
  // min (x-2)^2 + (y-2)^2  s.t.  x + y <= 1  ->  (0.5, 0.5), cost 4.5.
  Problem p;
  p.addVariables("x", 2);
  p.addTerm(makeTerm("dist", 2, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] - 2;
                       v[1] = x[1] - 2;
                       j(0, 0) = 1;
                       j(1, 1) = 1;
                     },
                     {{0, 0}, {1, 1}}),
            TermKind::kCost);
  p.addTerm(makeTerm("half", 1, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] + x[1] - 1;
                       j(0, 0) = 1;
                       j(0, 1) = 1;
                     }),
            TermKind::kInequality);
  SolverOptions o;
  o.hessian = GetParam();
  SolverResult r = solve(p, Eigen::Vector2d(-3, 0.2), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_NEAR(r.x[0], 0.5, 1e-6);
  EXPECT_NEAR(r.x[1], 0.5, 1e-6);
  EXPECT_NEAR(r.cost, 4.5, 1e-6);
}

TEST_P(BothHessians, LinearInfeasibilityIsDetected) {
  // x in [0, 1] but x = 2: the restoration phase ends at a stationary point of violation.
  Problem p;
  p.addVariable("x", 0.0, 1.0);
  p.addTerm(makeTerm("two", 1, {0},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] - 2;
                       j(0, 0) = 1;
                     }),
            TermKind::kEquality);
  SolverOptions o;
  o.hessian = GetParam();
  SolverResult r = solve(p, Eigen::VectorXd::Constant(1, 0.5), o);
  EXPECT_EQ(r.status, SolverStatus::kInfeasible) << r.fullReport();
  EXPECT_NEAR(r.violation.equalitySum, 1.0, 1e-4);
}

// Gauss-Newton ignores constraint curvature, which dominates here (multiplier ~1.8 on a
// unit circle): only the quasi-Newton Hessian converges reliably on this one.
TEST(Solver, CurvedInequalityWithLimitedMemory) {
  // min (x-2)^2 + (y-2)^2  s.t.  x^2 + y^2 <= 1  ->  (1/sqrt2, 1/sqrt2).
  const Problem p = nearestToOnUnitCircle(2, 2, TermKind::kInequality);
  SolverOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  SolverResult r = solve(p, Eigen::Vector2d(0.1, -0.3), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_NEAR(r.x[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(r.x[1], std::sqrt(0.5), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Hessians, BothHessians,
                         ::testing::Values(HessianMode::kGaussNewton, HessianMode::kLimitedMemory));

TEST(Solver, VariableBoundIsRespected) {
  Problem p;
  p.addVariable("x", -1.0, 1.0);
  p.addTerm(makeTerm("pull", 1, {0},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] - 3;
                       j(0, 0) = 1;
                     }),
            TermKind::kCost);
  SolverResult r = solve(p, Eigen::VectorXd::Constant(1, 5.0));
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.cost, 4.0, 1e-5);
}

// x^2 + 1 = 0 with a small cost on x: no real solution, the violation is at least 1.
Problem unreachableCircle() {
  Problem p;
  p.addVariable("x");
  p.addTerm(makeTerm("circle", 1, {0},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] * x[0] + 1;
                       j(0, 0) = 2 * x[0];
                     }),
            TermKind::kEquality);
  p.addTerm(makeTerm("reg", 1, {0},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = 0.1 * x[0];
                       j(0, 0) = 0.1;
                     }),
            TermKind::kCost);
  return p;
}

TEST(Solver, InconsistentEqualityIsInfeasible) {
  // x^2 + 1 = 0 has no real solution: Ipopt reports local infeasibility.
  Problem p = unreachableCircle();
  SolverOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  SolverResult r = solve(p, Eigen::VectorXd::Constant(1, 0.5), o);
  EXPECT_EQ(r.status, SolverStatus::kInfeasible) << r.fullReport();
  EXPECT_GT(r.violation.equalitySum, 0.5);
}

TEST(Solver, IterationObserverSeesEveryIterationFromTheStart) {
  // From (0, 0): the start violates the line by 1.
  Problem p = projectionOntoLine();
  std::vector<IterationInfo> seen;
  SolverOptions o;
  o.iterationObserver = [&seen](const IterationInfo& i) { seen.push_back(i); };
  SolverResult r = solve(p, Eigen::Vector2d(0, 0), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(r.iterations) + 1);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].iteration, static_cast<int>(k));
    EXPECT_FALSE(seen[k].restoration);
    EXPECT_GT(seen[k].mu, 0);
  }
  EXPECT_NEAR(seen.front().primalInfeasibility, 1.0, 1e-12);
  EXPECT_NEAR(seen.front().objective, 5.0, 1e-12);  // (0 - 2)^2 + (0 - 1)^2
  EXPECT_LT(seen.back().primalInfeasibility, 1e-8);
  EXPECT_NEAR(seen.back().objective, r.cost, 1e-9);
}

// Both early stops end such a solve as infeasible at the iteration their rule names, before
// Ipopt itself gives up.
TEST(Solver, EarlyStopsEndAnUnreachableSolveWhereTheirRuleSays) {
  const Problem p = unreachableCircle();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 0.5);
  SolverOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  const SolverResult free = solve(p, x0, o);
  ASSERT_GT(free.iterations, 6) << free.fullReport();  // Ipopt alone takes longer (8)
  SolverOptions progress = o;
  progress.progressIterations = 3;  // 2 x 3 entries (iterations 0..5), then it compares
  SolverResult r = solve(p, x0, progress);
  EXPECT_EQ(r.status, SolverStatus::kInfeasible) << r.fullReport();
  EXPECT_EQ(r.message, "violation stalled");
  EXPECT_EQ(r.iterations, 5);
  SolverOptions schedule = o;
  schedule.violationSchedule = {{7, 2.0}, {4, 0.5}};  // the second entry ends it
  r = solve(p, x0, schedule);
  EXPECT_EQ(r.status, SolverStatus::kInfeasible) << r.fullReport();
  EXPECT_EQ(r.message, "violation above schedule");
  EXPECT_EQ(r.iterations, 4);
  schedule.violationSchedule = {{2, 1.5}};  // the start's violation is 1.25: never above
  r = solve(p, x0, schedule);
  EXPECT_EQ(r.iterations, free.iterations) << r.fullReport();
  EXPECT_EQ(r.message, free.message);
  schedule.violationSchedule = {{-1, 1.0}};
  EXPECT_NE(schedule.validate().find("violationSchedule"), std::string::npos);
  schedule.violationSchedule = {{3, -0.5}};
  EXPECT_EQ(solve(p, x0, schedule).status, SolverStatus::kInvalidProblem);
}

// min (x - 3)^2 + y^2 on the unit circle, from (0, 1) on it: Ipopt's first step runs along
// the tangent and leaves the circle, later ones come back to (1, 0).
TEST(Solver, KeepsTheBestFeasibleIterateWhenTheSolveEndsOffTheConstraints) {
  const Problem p = nearestToOnUnitCircle(3, 0, TermKind::kEquality);
  const Eigen::Vector2d x0(0, 1);
  SolverOptions o;
  o.maxIterations = 1;
  const SolverResult cut = solve(p, x0, o);
  ASSERT_EQ(cut.status, SolverStatus::kIterationLimit) << cut.fullReport();
  ASSERT_GT(cut.violation.equalitySum, 1e-3) << "the first step stays on the circle";
  o.keepFeasibleSum = 1e-6;
  const SolverResult kept = solve(p, x0, o);
  EXPECT_EQ(kept.status, SolverStatus::kConverged) << kept.fullReport();
  EXPECT_EQ(kept.message.rfind("feasible iterate kept (iteration 0;", 0), 0u) << kept.message;
  EXPECT_LT((kept.x - x0).norm(), 1e-12);
  EXPECT_NEAR(kept.cost, 10.0, 1e-12);  // (0 - 3)^2 + 1^2, at the kept point
  EXPECT_EQ(kept.multipliers.constraints.size(), 0);
  // A solve that ends feasible returns its own end point (the projection onto x + y = 1
  // from (1, 0), feasible at the start, converges to (1, 0) with cost 2).
  SolverOptions ok;
  ok.keepFeasibleSum = 1e-6;
  const SolverResult line = solve(projectionOntoLine(), Eigen::Vector2d(1, 0), ok);
  ASSERT_EQ(line.status, SolverStatus::kConverged) << line.fullReport();
  EXPECT_EQ(line.message.find("kept"), std::string::npos) << line.message;
  EXPECT_NEAR(line.x[0], 1.0, 1e-6);
  EXPECT_NEAR(line.cost, 2.0, 1e-6);
}

TEST(Solver, KeptPatienceEndsTheSolveAtTheKeptIterate) {
  // From (0, 1) on the circle, Ipopt's first step leaves it (see the test above) and the
  // solve goes on to (1, 0). With a patience of one iteration it ends at that first step,
  // returning the start. (L-BFGS: the Gauss-Newton Hessian, 2 I, misses the circle's
  // curvature times its multiplier, 4 I at (1, 0), and cycles around the optimum.)
  const Problem p = nearestToOnUnitCircle(3, 0, TermKind::kEquality);
  const Eigen::Vector2d x0(0, 1);
  SolverOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  o.keepFeasibleSum = 1e-6;
  const SolverResult full = solve(p, x0, o);
  ASSERT_EQ(full.status, SolverStatus::kConverged) << full.fullReport();
  EXPECT_EQ(full.message.find("kept"), std::string::npos) << full.message;
  EXPECT_NEAR(full.cost, 4.0, 1e-6);  // (1 - 3)^2 at (1, 0)
  ASSERT_GT(full.iterations, 2);
  o.keptPatience = 1;
  const SolverResult cut = solve(p, x0, o);
  EXPECT_EQ(cut.status, SolverStatus::kConverged) << cut.fullReport();
  EXPECT_EQ(cut.message.rfind("feasible iterate kept (iteration 0; none better in 1 iterations", 0),
            0u)
      << cut.message;
  EXPECT_EQ(cut.iterations, 1);
  EXPECT_LT((cut.x - x0).norm(), 1e-12);
  EXPECT_NEAR(cut.cost, 10.0, 1e-12);
  // Without keepFeasibleSum there is no kept iterate, and the patience does nothing.
  o.keepFeasibleSum = 0;
  const SolverResult none = solve(p, x0, o);
  EXPECT_EQ(none.iterations, full.iterations);
  EXPECT_NEAR(none.cost, full.cost, 1e-12);
  // A solve that stays feasible and lowers its objective renews its kept iterate at every
  // iteration: the projection onto x + y = 1 from (5, -4), on the line, ends as without the
  // patience, at (1, 0).
  SolverOptions line;
  line.hessian = HessianMode::kLimitedMemory;
  line.keepFeasibleSum = 1e-6;
  const SolverResult plain = solve(projectionOntoLine(), Eigen::Vector2d(5, -4), line);
  line.keptPatience = 1;
  const SolverResult patient = solve(projectionOntoLine(), Eigen::Vector2d(5, -4), line);
  ASSERT_EQ(patient.status, SolverStatus::kConverged) << patient.fullReport();
  EXPECT_EQ(patient.iterations, plain.iterations);
  EXPECT_NEAR(patient.x[0], 1.0, 1e-6);
  EXPECT_NEAR(patient.cost, 2.0, 1e-6);
}

TEST(Solver, IterationLimitIsReported) {
  Problem p = rosenbrock();
  SolverOptions o;
  o.maxIterations = 2;
  SolverResult r = solve(p, Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kIterationLimit) << r.fullReport();
  EXPECT_EQ(r.iterations, 2);
}

TEST(Solver, TimeLimitIsReported) {
  Problem p = rosenbrock();
  SolverOptions o;
  o.timeLimit = 1e-9;
  SolverResult r = solve(p, Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kTimeLimit) << r.fullReport();
}

TEST(Solver, TimeLimitCountsCpuSecondsNotWaiting) {
  // Every evaluation sleeps 2 ms: the Rosenbrock solve waits far longer than its limit of
  // 0.05 s but uses little CPU, so it converges (a wall-clock limit would cut it).
  Problem p = rosenbrock([] { std::this_thread::sleep_for(std::chrono::milliseconds(2)); });
  SolverOptions o;
  o.timeLimit = 0.05;
  SolverResult r = solve(p, Eigen::Vector2d(-1.2, 1.0), o);
  ASSERT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  EXPECT_GT(r.seconds, o.timeLimit);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
}

TEST(Solver, InvalidOptionsAreRejectedWithReason) {
  SolverOptions o;
  o.maxIterations = 0;
  o.tolerance = -1;
  const std::string why = o.validate();
  EXPECT_NE(why.find("maxIterations"), std::string::npos);
  EXPECT_NE(why.find("tolerance"), std::string::npos);
  SolverResult r = solve(rosenbrock(), Eigen::Vector2d(0, 0), o);
  EXPECT_EQ(r.status, SolverStatus::kInvalidProblem);
  EXPECT_EQ(SolverOptions{}.validate(), "");
  SolverOptions order;
  order.mumpsPivotOrder = 1;  // reserved in MUMPS (user-given ordering)
  EXPECT_NE(order.validate().find("mumpsPivotOrder"), std::string::npos);
  SolverOptions patience;
  patience.keptPatience = -1;
  EXPECT_NE(patience.validate().find("keptPatience"), std::string::npos);
}

TEST(Solver, WarmStartFromSolutionNeedsFewIterations) {
  const Problem p = nearestToOnUnitCircle(2, 2, TermKind::kInequality);
  SolverOptions o;
  o.hessian = HessianMode::kLimitedMemory;
  SolverResult cold = solve(p, Eigen::Vector2d(-0.5, 0.2), o);
  ASSERT_EQ(cold.status, SolverStatus::kConverged);
  o.warmStart = true;
  o.muInit = 1e-6;
  SolverResult warm = solve(p, cold.x, o, &cold.multipliers);
  ASSERT_EQ(warm.status, SolverStatus::kConverged) << warm.fullReport();
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.x[0], std::sqrt(0.5), 1e-6);
}

TEST(Solver, ReportsNameStatusAndSizes) {
  SolverResult r = solve(rosenbrock(), Eigen::Vector2d(0, 0));
  EXPECT_EQ(r.briefReport().rfind("converged", 0), 0u);
  EXPECT_NE(r.fullReport().find("variables 2"), std::string::npos);
  EXPECT_EQ(r.hessianNonzeros, 3);
  EXPECT_EQ(r.jacobianNonzeros, 0);
}

}  // namespace
}  // namespace corvid::optim

namespace corvid::optim {
namespace {

// Dennis and Schnabel's large-residual example: r = (x + 1, lambda x^2 + x - 1), minimum at
// x = 0. For |lambda| > 1 the Gauss-Newton step overshoots and alternates around it.
Problem largeResidual(double lambda) {
  Problem p;
  p.addVariables("x", 1);
  p.addTerm(makeTerm("dennis", 2, {0},
                     [lambda](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] + 1;
                       v[1] = lambda * x[0] * x[0] + x[0] - 1;
                       j(0, 0) = 1;
                       j(1, 0) = 2 * lambda * x[0] + 1;
                     }),
            TermKind::kCost);
  return p;
}

TEST(CycleDamping, StopsGaussNewtonAlternatingAroundALargeResidualMinimum) {
  for (double lambda : {-2.0, -4.0}) {
    SolverOptions plain;
    plain.tolerance = 1e-9;
    plain.acceptableTolerance = 1e-9;
    SolverOptions damped = plain;
    damped.cycleDamping = true;
    const SolverResult a = solve(largeResidual(lambda), Eigen::VectorXd::Constant(1, 0.5), plain);
    const SolverResult b = solve(largeResidual(lambda), Eigen::VectorXd::Constant(1, 0.5), damped);
    ASSERT_EQ(b.status, SolverStatus::kConverged) << b.fullReport();
    EXPECT_NEAR(b.x[0], 0.0, 1e-5) << "lambda " << lambda;
    EXPECT_LT(b.iterations, a.iterations) << "lambda " << lambda << ": plain " << a.briefReport()
                                          << ", damped " << b.briefReport();
  }
}

#ifdef CORVID_MUMPS_SKIP_SAVE_SIZE
// The process resolves MUMPS' save-size routine to corvid's definition (solver.cpp), which
// is what libdmumps' calls bind to: the speed-up is in effect, and MUMPS still solves (every
// test above).
TEST(Mumps, SaveSizeRoutineIsTheProcessOwn) {
  void* bound = dlsym(RTLD_DEFAULT, "__dmumps_save_restore_MOD_dmumps_compute_memory_save");
  ASSERT_NE(bound, nullptr) << dlerror();
  EXPECT_EQ(bound, reinterpret_cast<void*>(&__dmumps_save_restore_MOD_dmumps_compute_memory_save));
  std::int64_t file = -1, structure = -1;
  __dmumps_save_restore_MOD_dmumps_compute_memory_save(nullptr, &file, &structure);
  EXPECT_EQ(file, 0);
  EXPECT_EQ(structure, 0);
}
#endif

// Pairs of points on lines, chained by a smoothness cost: 800 variables, a KKT system big
// enough that factorisations in parallel threads overlap.
Problem lineChain(int pairs) {
  Problem p;
  p.addVariables("x", 2 * pairs);
  for (int i = 0; i < pairs; ++i) {
    const int a = 2 * i, b = 2 * i + 1;  // x is the whole point; Jacobian columns are the term's
    p.addTerm(makeTerm("line", 1, {a, b},
                       [a, b](const Eigen::VectorXd& x, auto v, auto j) {
                         v[0] = x[a] + 2 * x[b] - 1;
                         j(0, 0) = 1;
                         j(0, 1) = 2;
                       }),
              TermKind::kEquality);
    if (i + 1 < pairs)
      p.addTerm(makeTerm("chain", 2, {2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3},
                         [a, b, i](const Eigen::VectorXd& x, auto v, auto j) {
                           v[0] = x[a + 2] - x[a] - 0.01 * (i % 7);
                           v[1] = x[b + 2] - x[b];
                           j(0, 0) = -1;
                           j(0, 2) = 1;
                           j(1, 1) = -1;
                           j(1, 3) = 1;
                         },
                         {{0, 0}, {0, 2}, {1, 1}, {1, 3}}),
                TermKind::kCost);
  }
  return p;
}

// Sequential MUMPS is not thread-safe (module state; concurrent factorisations crashed a
// search run with --parallel threads). solve() lets MUMPS solves take turns: from several
// threads at once they all converge to the result of the same solve run alone.
TEST(Solver, MumpsSolvesFromParallelThreadsTakeTurns) {
  const Problem p = lineChain(400);
  Eigen::VectorXd x0(800);
  for (int k = 0; k < 800; ++k) x0[k] = 0.6 + 0.001 * (k % 13);
  const SolverResult alone = solve(p, x0);
  ASSERT_EQ(alone.status, SolverStatus::kConverged) << alone.fullReport();
  std::vector<SolverResult> results(64);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = t; k < results.size(); k += 4) results[k] = solve(p, x0);
    });
  for (auto& th : threads) th.join();
  for (const auto& r : results) {
    EXPECT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
    EXPECT_EQ(r.iterations, alone.iterations);
    EXPECT_EQ(r.cost, alone.cost);
  }
}

TEST(IpoptOptions, AreAppliedByTypeAndRejectedWhenUnknownOrMalformed) {
  SolverOptions o;
  o.ipoptOptions = {{"max_iter", "2"}};
  SolverResult r = solve(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kIterationLimit) << r.fullReport();
  EXPECT_EQ(r.iterations, 2);
  o.ipoptOptions = {{"bound_push", "0.5"}, {"mu_oracle", "probing"}, {"mumps_pivot_order", "0"}};
  r = solve(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kConverged) << r.fullReport();
  o.ipoptOptions = {{"no_such_option", "1"}};
  r = solve(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kInvalidProblem);
  EXPECT_NE(r.message.find("no_such_option"), std::string::npos) << r.message;
  o.ipoptOptions = {{"max_iter", "two"}};
  r = solve(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), o);
  EXPECT_EQ(r.status, SolverStatus::kInvalidProblem);
  EXPECT_NE(r.message.find("max_iter"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace corvid::optim
