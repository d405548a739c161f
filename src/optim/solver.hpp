#pragma once
/// @file
/// Solving a Problem with Ipopt (the adapter is internal). Options with defaults and a
/// validator, a status that distinguishes why the solver stopped, brief and full reports.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "optim/problem.hpp"

namespace corvid::optim {

/// CPU seconds used so far by the calling thread (the clock of SolverOptions::timeLimit).
double threadCpuSeconds();


/// How the Hessian of the Lagrangian is formed.
enum class HessianMode {
  kGaussNewton,  ///< 2 J^T J of the sum-of-squares costs; constraint curvature ignored
  kLimitedMemory,  ///< Ipopt's limited-memory quasi-Newton (L-BFGS) approximation
};

/// One Ipopt iteration as its intermediate callback reports it (iteration 0 is the start).
struct IterationInfo {
  int iteration = 0;
  double objective = 0;
  double primalInfeasibility = 0;  ///< Ipopt's inf_pr: max norm of the constraint violation
  double dualInfeasibility = 0;    ///< Ipopt's inf_du
  double mu = 0;                   ///< barrier parameter
  bool restoration = false;        ///< the iteration belongs to the restoration phase
};

struct SolverOptions {
  HessianMode hessian = HessianMode::kGaussNewton;
  /// With kGaussNewton: add the curvature that constraint terms offer (Term::addCurvature),
  /// weighted by their multipliers.
  bool constraintCurvature = true;
  int maxIterations = 300;
  /// Limit in CPU seconds of the solving thread, checked every iteration: a solve ends the
  /// same way however loaded the machine is (a wall-clock limit cut two parallel P3s of a
  /// search at half the iterations they got alone). <= 0 means none.
  double timeLimit = 10.0;
  double tolerance = 1e-6;            ///< Ipopt tol (scaled NLP error)
  double constraintTolerance = 1e-6;  ///< Ipopt constr_viol_tol (absolute, unscaled)
  double acceptableTolerance = 1e-4;  ///< Ipopt acceptable_tol
  int acceptableIterations = 10;      ///< Ipopt acceptable_iter
  bool gradientScaling = true;        ///< Ipopt nlp_scaling_method gradient-based (else none)
  double muInit = 0.1;                ///< initial barrier parameter
  bool adaptiveMu = false;            ///< Ipopt mu_strategy adaptive (else monotone)
  /// Stop early, reporting convergence, once the constraint violation (Ipopt's inf_pr, max
  /// norm) stayed below stallConstraintTolerance for stallIterations iterations while the
  /// objective fell by less than stallRelativeDecrease (relative) over them. 0 disables.
  /// For programs where Ipopt cycles near a feasible optimum (an inexact Hessian).
  int stallIterations = 0;
  double stallRelativeDecrease = 1e-3;
  double stallConstraintTolerance = 1e-4;
  /// When positive, the stall stop also needs the summed violation (sum |h| + sum max(0, g),
  /// unscaled) at the iterate to be at most this: a max norm below
  /// stallConstraintTolerance over many rows (a held object's relative pose over every slice
  /// of a phase) can still sum to more than a caller's feasibility tolerance.
  double stallViolationSum = 0;
  /// When positive: remember the iterate with the lowest objective among those whose summed
  /// violation (as stallViolationSum) is at most this, and return it when the solve ends at
  /// a point whose summed violation is above it (message "feasible iterate kept"). Ipopt can
  /// pass a feasible point and leave it for a lower objective, then lose feasibility where
  /// a distance's normal turns (the p1 hook push's P1: summed violation 1e-6 at iteration
  /// 21 of 74, 0.93 at the end). The kept point has no multipliers (result.multipliers is
  /// empty). 0 disables.
  double keepFeasibleSum = 0;
  /// With keepFeasibleSum: end the solve, returning the kept iterate, once keptPatience
  /// iterations have passed without a better one (message "feasible iterate kept (iteration
  /// K; none better in P iterations)"). A solve that stays feasible and keeps lowering its
  /// objective renews the kept iterate every iteration and is not cut; one that left the
  /// feasible set for a lower objective rarely comes back to a better feasible point
  /// (docs/pathopt.md, session 15). 0 disables.
  int keptPatience = 0;
  /// Give up, reporting local infeasibility ("violation stalled"), once the smallest
  /// constraint violation (inf_pr) of the last progressIterations iterations is above
  /// progressViolation and not below progressFactor times the smallest one before them. For
  /// searches that run many hopeless programs: a solve that stopped reducing its violation
  /// rarely starts again before its time limit. 0 disables.
  int progressIterations = 0;
  double progressFactor = 0.5;
  double progressViolation = 1e-2;
  /// Give up, reporting local infeasibility ("violation above schedule"), once at an
  /// iteration i of an entry (i, v) the smallest constraint violation (inf_pr) so far is
  /// still above v. Entries in any order; empty disables. For searches: traces of the
  /// puzzles' path solves showed that a solve whose violation has not come below 1 by
  /// iteration 20 (0.3 by 40, 0.1 by 60) did not end feasible (docs/pathopt.md, session 10).
  std::vector<std::pair<int, double>> violationSchedule;
  /// Levenberg-Marquardt damping against two-cycles (kGaussNewton only): when the accepted
  /// steps of consecutive iterations reverse direction (cosine below -0.8) twice in a row,
  /// the Gauss-Newton diagonal is scaled by (1 + rho), rho starting at 1 and growing 4x per
  /// further reversal up to 1e4, shrinking 4x per iteration without one (off below 1e-3).
  /// A Gauss-Newton Hessian that ignores the constraints' curvature can make Ipopt jump
  /// between two points with full steps for dozens of iterations; damping shortens the
  /// steps of exactly those iterations and leaves every other iteration untouched.
  bool cycleDamping = false;
  /// With cycleDamping: also count as a reversal an iterate that comes back within 0.1 of
  /// the longest step since to one of the last 12 (three or more iterations earlier), i.e.
  /// cycles longer than two steps. Measured: the benchmark's P3 at 20 slices per phase
  /// cycled with period 8 next to box-corner contacts (docs/pathopt.md).
  bool longCycleDamping = false;
  bool warmStart = false;  ///< use the multipliers passed to solve() (warm_start_init_point)
  int printLevel = 0;      ///< Ipopt print_level; 0 keeps Ipopt silent
  std::string linearSolver = "mumps";
  /// MUMPS workspace head-room in percent of its estimate (Ipopt's mumps_mem_percent, whose
  /// default 1000 makes every factorisation allocate and touch ten times the memory it
  /// needs; Ipopt raises the value by itself when MUMPS runs short).
  int mumpsMemoryPercent = 5;
  /// MUMPS fill-reducing ordering (Ipopt's mumps_pivot_order: 0 AMD, 2 AMF, 3 SCOTCH,
  /// 4 PORD, 5 METIS, 6 QAMD, 7 automatic, which picks METIS on our path problems). AMD:
  /// the KKT systems of time-discretised paths are banded, and AMD's fronts on them cost
  /// about a fifth less factorisation time than METIS' (docs/pathopt.md, session 9).
  int mumpsPivotOrder = 0;
  /// Further Ipopt options by name and value, applied after all of the above (so they win).
  /// Values are converted to the option's registered type (string, integer or number); an
  /// unknown name or a malformed value makes solve() return kInvalidProblem.
  std::vector<std::pair<std::string, std::string>> ipoptOptions;
  /// Called once per iteration, before the early-stop tests, for traces of how solves
  /// progress (`corvid solve --trace-levels`). Must not throw; may be empty.
  std::function<void(const IterationInfo&)> iterationObserver;

  /// Empty when valid, otherwise what is wrong (one sentence per problem).
  std::string validate() const;
};

/// Why the solver stopped.
enum class SolverStatus {
  kConverged,           ///< optimal (or acceptable) point found
  kInfeasible,          ///< Ipopt detected local infeasibility
  kIterationLimit,
  kTimeLimit,
  kNumericalFailure,    ///< restoration failure, invalid numbers, step computation error
  kInvalidProblem,      ///< bad options or an ill-formed problem; nothing was solved
};

const char* solverStatusName(SolverStatus s);

/// Multipliers that let a later solve start warm.
struct Multipliers {
  Eigen::VectorXd constraints;  ///< equalities then inequalities
  Eigen::VectorXd lowerBounds;
  Eigen::VectorXd upperBounds;
};

struct SolverResult {
  SolverStatus status = SolverStatus::kInvalidProblem;
  std::string message;  ///< Ipopt's return code name or the validation error
  Eigen::VectorXd x;    ///< final point (best known when the solver stopped early)
  double cost = 0.0;    ///< objective at x
  Violation violation;  ///< constraint violation at x (scaled terms)
  int iterations = 0;
  double seconds = 0.0;  ///< wall time of the solve
  int numVariables = 0, numEqualities = 0, numInequalities = 0, numCostRows = 0;
  int jacobianNonzeros = 0, hessianNonzeros = 0;
  Multipliers multipliers;

  /// One line: status, cost, violation, iterations, time.
  std::string briefReport() const;
  /// Several lines: the brief report plus problem sizes and the violation maxima.
  std::string fullReport() const;
};

/// Solves `problem` from `x0` (clipped into the bounds). With options.warmStart and a
/// non-null `warm` of matching sizes, Ipopt starts from those multipliers. Never throws for
/// solver failures; the status says what happened.
SolverResult solve(const Problem& problem, const Eigen::VectorXd& x0,
                   const SolverOptions& options = {}, const Multipliers* warm = nullptr);

}  // namespace corvid::optim
