#include "pathopt/bound.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>

#include "pathopt/ompl_init.hpp"
#include "pathopt/path_problem.hpp"

namespace corvid::pathopt {

const char* boundStatusName(BoundStatus s) {
  switch (s) {
    case BoundStatus::kConverged: return "converged";
    case BoundStatus::kInfeasible: return "infeasible";
    case BoundStatus::kIterationLimit: return "iteration-limit";
    case BoundStatus::kTimeLimit: return "time-limit";
    case BoundStatus::kNumericalFailure: return "numerical-failure";
    case BoundStatus::kInvalid: return "invalid";
  }
  return "?";
}

std::string BoundResult::briefReport() const {
  std::ostringstream out;
  out << "P" << static_cast<int>(level) << " " << (feasible ? "feasible" : "infeasible") << " ("
      << boundStatusName(status) << "): cost " << cost << ", violation eq " << equalityViolation
      << " ineq " << inequalityViolation << ", " << iterations << " iterations, " << seconds
      << " s";
  if (!message.empty()) out << " [" << message << "]";
  return out.str();
}

namespace {

/// What a P2 result keeps so that a P3 solve can start from it.
struct CoarseSolution {
  Eigen::VectorXd x;
};

BoundStatus fromSolver(optim::SolverStatus s) {
  switch (s) {
    case optim::SolverStatus::kConverged: return BoundStatus::kConverged;
    case optim::SolverStatus::kInfeasible: return BoundStatus::kInfeasible;
    case optim::SolverStatus::kIterationLimit: return BoundStatus::kIterationLimit;
    case optim::SolverStatus::kTimeLimit: return BoundStatus::kTimeLimit;
    case optim::SolverStatus::kNumericalFailure: return BoundStatus::kNumericalFailure;
    case optim::SolverStatus::kInvalidProblem: return BoundStatus::kInvalid;
  }
  return BoundStatus::kInvalid;
}

/// Fills the slices, term totals, worst terms and the kept point of r at x.
void describe(const PathProblem& pp, const Eigen::VectorXd& x, BoundResult& r) {
  r.switchSlices = pp.switchSlices();
  r.dt = pp.dt();
  r.slices = pp.sliceStates(x);

  optim::Evaluation e;
  pp.problem().evaluate(x, e);
  std::map<std::string, TermTotals> totals;
  const auto& terms = pp.problem().terms();
  for (size_t i = 0; i < terms.size(); ++i) {
    const int dim = terms[i].term->dimension();
    const int row = pp.problem().termRow(static_cast<int>(i));
    TermTotals& tt = totals[pp.termGroup(static_cast<int>(i))];
    double violated = 0;
    for (int k = 0; k < dim; ++k) {
      if (terms[i].kind == optim::TermKind::kEquality)
        violated += std::abs(e.equality.value[row + k]);
      else if (terms[i].kind == optim::TermKind::kInequality)
        violated += std::max(0.0, e.inequality.value[row + k]);
      switch (terms[i].kind) {
        case optim::TermKind::kCost: tt.cost += e.cost.value[row + k] * e.cost.value[row + k]; break;
        case optim::TermKind::kEquality: tt.equality += std::abs(e.equality.value[row + k]); break;
        case optim::TermKind::kInequality:
          tt.inequality += std::max(0.0, e.inequality.value[row + k]);
          break;
      }
    }
    if (violated > 1e-6) r.worstTerms.emplace_back(terms[i].term->name(), violated);
  }
  r.terms.assign(totals.begin(), totals.end());
  std::sort(r.worstTerms.begin(), r.worstTerms.end(),
            [](const auto& a, const auto& b) { return a.second > b.second; });
  if (r.worstTerms.size() > 5) r.worstTerms.resize(5);
  auto keep = std::make_shared<CoarseSolution>();
  keep->x = x;
  r.internal = keep;
}

BoundResult solveBuilt(const PathProblem& pp, const Eigen::VectorXd& x0, const PathOptions& o,
                       double timeLimit) {
  BoundResult r;
  r.level = pp.level();
  optim::SolverOptions so = o.solver;
  so.timeLimit = timeLimit;
  // A stalled solve counts as converged only where the bound would be feasible.
  if (so.stallIterations > 0 && so.stallViolationSum <= 0)
    so.stallViolationSum = 0.5 * o.feasibilityTolerance;
  if (o.keepFeasibleIterate && so.keepFeasibleSum <= 0)
    so.keepFeasibleSum = 0.5 * o.feasibilityTolerance;
  if (pp.level() == BoundLevel::kPose) so.maxIterations = std::min(so.maxIterations, o.poseMaxIterations);
  if (pp.level() == BoundLevel::kPath) {
    if (o.pathProgressIterations >= 0) so.progressIterations = o.pathProgressIterations;
    so.violationSchedule = o.pathViolationSchedule;
  }
  if (pp.level() == BoundLevel::kPath && o.pathBoundPush > 0) {
    // A warm start: Ipopt's default moves every start 1 % off its bounds (joint limits,
    // the slacks of active inequalities), which breaks the P2 point's equalities.
    const std::string v = std::to_string(o.pathBoundPush);
    so.ipoptOptions.insert(so.ipoptOptions.begin(), {{"bound_push", v}, {"bound_frac", v}});
  }
  const optim::SolverResult sr = optim::solve(pp.problem(), x0, so);
  r.status = fromSolver(sr.status);
  r.message = sr.message;
  r.iterations = sr.iterations;
  r.cost = sr.cost;
  r.equalityViolation = sr.violation.equalitySum;
  r.inequalityViolation = sr.violation.inequalitySum + pp.constantViolation();
  r.feasible = r.status != BoundStatus::kInvalid &&
               r.equalityViolation + r.inequalityViolation < o.feasibilityTolerance;
  describe(pp, sr.x, r);
  return r;
}

/// The bound's program evaluated at x, without solving (a point another program reached).
BoundResult resultAt(const PathProblem& pp, const Eigen::VectorXd& x, const PathOptions& o) {
  BoundResult r;
  r.level = pp.level();
  r.status = BoundStatus::kConverged;
  optim::Evaluation e;
  pp.problem().evaluate(x, e);
  r.cost = e.objective;
  r.equalityViolation = e.equality.value.cwiseAbs().sum();
  r.inequalityViolation = e.inequality.value.cwiseMax(0.0).sum() + pp.constantViolation();
  r.feasible = r.equalityViolation + r.inequalityViolation < o.feasibilityTolerance;
  describe(pp, x, r);
  return r;
}

/// One line of BoundResult::attempts: which start, how it ended.
std::string attemptLine(const std::string& start, const BoundResult& a) {
  char head[160];
  std::snprintf(head, sizeof head, "%s: %s, violation %.3g, %d iterations", start.c_str(),
                a.feasible ? "feasible" : "infeasible",
                a.equalityViolation + a.inequalityViolation, a.iterations);
  std::string line = head;
  if (!a.feasible && !a.worstTerms.empty()) {
    line += "; worst:";
    for (std::size_t i = 0; i < a.worstTerms.size() && i < 3; ++i) {
      char v[32];
      std::snprintf(v, sizeof v, " %.3g", a.worstTerms[i].second);
      line += " " + a.worstTerms[i].first + v;
    }
  }
  return line;
}

BoundResult solveLevelStarts(const geometry::Scene& scene, const Skeleton& skeleton,
                             BoundLevel level, const PathOptions& options,
                             const PathProblem* coarse, const Eigen::VectorXd* coarseX,
                             double timeLimit, std::vector<std::string>& attempts);

/// Builds and solves one level; on an infeasible end, retries with the other Hessian.
/// BoundResult::attempts lists every start made, in order.
BoundResult solveLevel(const geometry::Scene& scene, const Skeleton& skeleton, BoundLevel level,
                       const PathOptions& options, const PathProblem* coarse,
                       const Eigen::VectorXd* coarseX, double timeLimit) {
  std::vector<std::string> attempts;
  BoundResult r =
      solveLevelStarts(scene, skeleton, level, options, coarse, coarseX, timeLimit, attempts);
  r.attempts.insert(r.attempts.begin(), attempts.begin(), attempts.end());
  return r;
}

BoundResult solveLevelStarts(const geometry::Scene& scene, const Skeleton& skeleton,
                             BoundLevel level, const PathOptions& options,
                             const PathProblem* coarse, const Eigen::VectorXd* coarseX,
                             double timeLimit, std::vector<std::string>& attempts) {
  const double cpu0 = optim::threadCpuSeconds();
  PathProblem pp(scene, skeleton, level, options, coarse, coarseX);
  Eigen::VectorXd x0 = pp.initialGuess();
  std::string init;
  if (level == BoundLevel::kPath && options.omplInit && coarse && coarseX &&
      coarse->level() == BoundLevel::kSequence) {
    OmplInitReport rep;
    x0 = omplInitialGuess(scene, skeleton, options, *coarseX, x0, &rep);
    init = " (" + rep.summary() + ")";
  }
  // The path level and the P2 inside a P3 always make every start.
  const PathOptions::Starts starts =
      level == BoundLevel::kPath || coarse ? PathOptions::Starts::kAll : options.starts;
  BoundResult r;
  if (starts == PathOptions::Starts::kRest) {
    // The plain solve failed in an earlier call: any start that ends is better than it.
    r.level = level;
    r.status = BoundStatus::kInfeasible;
    r.equalityViolation = std::numeric_limits<double>::infinity();
    r.message = "every start after the first failed";
  } else {
    r = solveBuilt(pp, x0, options, timeLimit);
    r.message += init;
    attempts.push_back(attemptLine("plain start", r));
  }
  // Budgets are CPU seconds of this thread, like the solver's limit: how a bound ends does
  // not depend on the machine's load.
  auto used = [&] { return optim::threadCpuSeconds() - cpu0; };
  // The other starts stop after PathOptions::restStartsIterations iterations.
  auto capped = [&](int iterations) {
    return starts == PathOptions::Starts::kRest && options.restStartsIterations > 0 &&
           iterations >= options.restStartsIterations;
  };
  if (!r.feasible && level == BoundLevel::kSequence && options.contactSides > 0) {
    // Contact sides: a guided first solve puts the striker (pusher) on one side of its
    // object, then the bound's own program is solved from there.
    int total = r.iterations;
    // With pushEndOnSides, per side a long pusher first meets its object end-on, then side-on.
    const int variants = options.pushEndOnSides ? 2 : 1;
    // kFirst tries the first side only (in the puzzles most P2s that lead to a solution
    // are found there), kRest the others.
    const int aBegin = starts == PathOptions::Starts::kRest ? variants : 0;
    const int aEnd = starts == PathOptions::Starts::kFirst ? variants : variants * options.contactSides;
    for (int a = aBegin; a < aEnd; ++a) {
      const int k = a / variants;
      const bool endOn = variants == 2 && a % 2 == 0;
      if (timeLimit > 0 && used() > 0.6 * timeLimit) break;
      if (capped(total)) break;
      // An end-on side solves its pushes with the narrower endOnPushCone (a subset of the
      // bound's feasible set): a pusher coming over its object from behind otherwise slides
      // on top of it, where the normal is vertical and the push pushes nothing.
      PathOptions so = options;
      if (endOn) so.pushNormalCone = std::min(options.pushNormalCone, options.endOnPushCone);
      const bool narrower = so.pushNormalCone < options.pushNormalCone;
      ContactSeed seed = pp.contactSeed(k, options.contactSides, endOn);
      if (endOn && seed.guides.empty()) continue;
      if (seed.guides.empty()) break;
      // The end-on seed's geometry follows the cone (endOnContact).
      if (narrower) seed = PathProblem(scene, skeleton, level, so, coarse, coarseX).contactSeed(k, options.contactSides, endOn);
      PathProblem guided(scene, skeleton, level, so, coarse, coarseX);
      guided.addGuides(seed, 1e4);
      Eigen::VectorXd xs = x0;
      for (auto [v, value] : seed.values) xs[v] = value;
      PathOptions go = so;
      go.solver.maxIterations = std::min(
          go.solver.maxIterations, endOn ? options.endOnGuidedIterations : options.guidedIterations);
      const double left = timeLimit > 0 ? timeLimit - used() : 0;
      BoundResult rg = solveBuilt(guided, xs, go, left);
      total += rg.iterations;
      const Eigen::VectorXd xg = static_cast<const CoarseSolution*>(rg.internal.get())->x;
      std::unique_ptr<PathProblem> own;
      if (narrower) own = std::make_unique<PathProblem>(scene, skeleton, level, so, coarse, coarseX);
      const PathProblem& freeProblem = narrower ? *own : pp;
      BoundResult ra = solveBuilt(freeProblem, xg, so, timeLimit > 0 ? timeLimit - used() : 0);
      total += ra.iterations;
      const std::string side = "contact side " + std::to_string(k) + (endOn ? " end-on" : "");
      attempts.push_back(attemptLine(side + ", guided", rg));
      attempts.push_back(attemptLine(side + ", from the guided point", ra));
      // The guided program has the constraints of the free one: a point feasible there is
      // feasible here. The free solve from it can still leave it (its first steps, with
      // fresh multipliers, go far): then the guided point is the answer, costed without
      // guides. A point of the narrower program is costed in the bound's own.
      if (!ra.feasible && rg.feasible) {
        ra = resultAt(freeProblem, xg, so);
        ra.message = "feasible at the guided point";
      }
      if (narrower) {
        const std::string message = ra.message;
        const int iterations = ra.iterations;
        const BoundStatus status = ra.status;
        ra = resultAt(pp, static_cast<const CoarseSolution*>(ra.internal.get())->x, options);
        ra.message = message + " (push cone " + std::to_string(so.pushNormalCone) + ")";
        ra.iterations = iterations;
        if (!ra.feasible) ra.status = status;
      }
      if (ra.feasible || ra.equalityViolation + ra.inequalityViolation <
                             r.equalityViolation + r.inequalityViolation) {
        r = std::move(ra);
        r.message += " (contact side " + std::to_string(k) + (endOn ? ", end-on)" : ")");
      }
      r.iterations = total;
      if (r.feasible) return r;
    }
  }
  if (starts == PathOptions::Starts::kFirst) return r;
  if (!r.feasible && level != BoundLevel::kPath && options.restarts > 0) {
    const std::vector<int> robot = pp.robotVariables();
    std::mt19937 rng(options.seed * 7919u + static_cast<unsigned>(level));
    std::normal_distribution<double> noise(0.0, options.restartNoise);
    int total = r.iterations;
    for (int a = 1; a <= options.restarts; ++a) {
      if (timeLimit > 0 && used() > 0.6 * timeLimit) break;
      if (capped(total)) break;
      Eigen::VectorXd xs = x0;
      for (int v : robot) xs[v] += noise(rng);
      BoundResult ra = solveBuilt(pp, xs, options, timeLimit > 0 ? timeLimit - used() : 0);
      total += ra.iterations;
      attempts.push_back(attemptLine("restart " + std::to_string(a), ra));
      const bool better = ra.feasible || ra.equalityViolation + ra.inequalityViolation <
                                             r.equalityViolation + r.inequalityViolation;
      if (better) {
        r = std::move(ra);
        r.message += " (restart " + std::to_string(a) + ")";
      }
      r.iterations = total;
      if (r.feasible) return r;
    }
  }
  const double left = timeLimit > 0 ? timeLimit - used() : 0;
  const bool fallback = level == BoundLevel::kPath ? options.pathCurvatureFallback
                                                   : options.curvatureFallback;
  if (r.feasible || !fallback || (timeLimit > 0 && left < 0.05 * timeLimit) || capped(r.iterations))
    return r;
  PathOptions other = options;
  other.numericCurvature = !options.numericCurvature;
  PathProblem retry(scene, skeleton, level, other, coarse, coarseX);
  BoundResult r2 = solveBuilt(retry, x0, other, timeLimit > 0 ? left : 0);
  r2.message += init;
  attempts.push_back(attemptLine(std::string("retry with numericCurvature ") +
                                     (other.numericCurvature ? "on" : "off"),
                                 r2));
  r2.iterations += r.iterations;
  const double v1 = r.equalityViolation + r.inequalityViolation;
  const double v2 = r2.equalityViolation + r2.inequalityViolation;
  if (r2.feasible || v2 < v1) {
    r2.message += " (after a retry with numericCurvature " + std::string(other.numericCurvature ? "on" : "off") + ")";
    return r2;
  }
  r.iterations = r2.iterations;
  return r;
}

}  // namespace

BoundResult solveBound(const geometry::Scene& scene, const Skeleton& skeleton, BoundLevel level,
                       const PathOptions& options, const BoundResult* initialisation) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu0 = optim::threadCpuSeconds();
  auto elapsed = [&] { return optim::threadCpuSeconds() - cpu0; };
  BoundResult r;
  r.level = level;
  if (skeleton.steps.empty()) {
    r.status = BoundStatus::kConverged;
    r.feasible = true;
    r.message = "empty skeleton";
    return r;
  }
  try {
    if (level != BoundLevel::kPath) {
      r = solveLevel(scene, skeleton, level, options, nullptr, nullptr, options.timeLimit);
      if (level == BoundLevel::kSequence && r.feasible && options.sweptCollisions &&
          options.collisionAvoidance) {
        // P2 checks collisions at its keyframes only: at the solution, the bodies that
        // slide or fly between them are swept against the others (PathOptions::
        // sweptCollisions). Where a pair is violated, the solve goes on from there with
        // those rows; otherwise the result stands as it is.
        const Eigen::VectorXd xs = static_cast<const CoarseSolution*>(r.internal.get())->x;
        PathProblem again(scene, skeleton, level, options, nullptr, nullptr, &xs);
        if (!resultAt(again, xs, options).feasible) {
          const double left =
              options.timeLimit > 0 ? std::max(1e-3, options.timeLimit - elapsed()) : 0.0;
          BoundResult ra = solveBuilt(again, xs, options, left);
          ra.attempts = r.attempts;
          ra.attempts.push_back(attemptLine("collisions along the slides and flights at the solution", ra));
          ra.iterations += r.iterations;
          ra.message += " (collisions along the slides and flights)";
          r = std::move(ra);
        }
      }
    } else {
      auto path = [&](const PathOptions& o, const BoundResult* init) {
        PathProblem coarse(scene, skeleton, BoundLevel::kSequence, o);
        Eigen::VectorXd xc;
        int coarseIterations = 0;
        if (init && init->level == BoundLevel::kSequence && init->internal)
          xc = static_cast<const CoarseSolution*>(init->internal.get())->x;
        if (xc.size() != coarse.problem().numVariables()) {
          const BoundResult rc = solveLevel(scene, skeleton, BoundLevel::kSequence, o, nullptr,
                                            nullptr, o.timeLimit > 0 ? o.timeLimit - elapsed() : 0);
          xc = static_cast<const CoarseSolution*>(rc.internal.get())->x;
          coarseIterations = rc.iterations;
        }
        auto left = [&] { return o.timeLimit > 0 ? std::max(1e-3, o.timeLimit - elapsed()) : 0.0; };
        // Collision pairs were chosen near the initial guess; a path that went elsewhere (a
        // struck ball sliding another way, a forearm swung into the table) can meet pairs
        // the program does not have. Add those near the solution and, where one is violated,
        // solve again from there (and, failing that, from the guess).
        auto recheck = [&](BoundResult& rp, const PathOptions& op, const PathProblem& from,
                           const Eigen::VectorXd& fromX) {
          for (int round = 0; round < op.collisionRechecks && rp.feasible && op.collisionAvoidance;
               ++round) {
            const Eigen::VectorXd xs = static_cast<const CoarseSolution*>(rp.internal.get())->x;
            PathProblem again(scene, skeleton, BoundLevel::kPath, op, &from, &fromX, &xs);
            if (resultAt(again, xs, op).feasible) break;
            BoundResult ra = solveBuilt(again, xs, op, left());
            ra.attempts = rp.attempts;
            ra.attempts.push_back(attemptLine("collision pairs re-chosen at the solution", ra));
            ra.iterations += rp.iterations;
            if (!ra.feasible) {
              // The repair stalls where the solution went deep into a pair it did not have
              // (a thrown ball through the table); from the guess, the solve has the pair
              // from its first iteration.
              BoundResult rg = solveBuilt(again, again.initialGuess(), op, left());
              ra.attempts.push_back(
                  attemptLine("collision pairs re-chosen at the solution, from the guess", rg));
              ra.iterations += rg.iterations;
              if (rg.feasible) {
                rg.attempts = std::move(ra.attempts);
                rg.iterations = ra.iterations;
                ra = std::move(rg);
              }
            }
            ra.message += " (collision pairs re-chosen at the solution)";
            rp = std::move(ra);
          }
        };
        // One solve of the full path from `from` (P2, or a coarser P3) and its point fromX,
        // with the collision recheck.
        auto once = [&](const PathOptions& op, const PathProblem& from, const Eigen::VectorXd& fromX) {
          BoundResult rp = solveLevel(scene, skeleton, BoundLevel::kPath, op, &from, &fromX, left());
          recheck(rp, op, from, fromX);
          return rp;
        };
        auto inTime = [&](const PathOptions& op) { return op.timeLimit <= 0 || elapsed() < op.timeLimit; };
        // The full path with its retries. After a failed plain start, in this order:
        // - a near miss (total violation below finerPathViolation) is solved once more at
        //   finerPathSlices per phase from the same P2 (RSS'18 p6's throw through the long
        //   hook into the ball: 0.09 at 20 slices per phase, feasible at 30; docs/pathopt.md,
        //   "Session 18");
        // - a failure at the exchange (its worst row the impulse, the restitution bound or
        //   the touch) gets the held striker's other wind-up: the two win on different
        //   skeletons at about even odds, and failures elsewhere (a flight's gravity, a later
        //   grasp) were never repaired by it; a near miss gets it at the finer step too.
        // The finer plain solve comes before the other wind-up: it is the cheaper way out
        // (RSS'18 p3's first plan: 25 iterations at 30 slices against 99 of a failed wind-up;
        // docs/pathopt.md, "Session 19"). The result keeps the plain start's numbers unless a
        // retry succeeds.
        auto full = [&](const PathOptions& op, const PathProblem& from, const Eigen::VectorXd& fromX,
                        bool finer) {
          BoundResult rp = once(op, from, fromX);
          if (rp.feasible) return rp;
          auto windUp = [&](const BoundResult& x) {
            const std::string worst = x.worstTerms.empty() ? "" : x.worstTerms.front().first;
            const bool atTheExchange = worst.rfind("impulse:", 0) == 0 ||
                                       worst.rfind("restitution:", 0) == 0 ||
                                       worst.rfind("touch:", 0) == 0;
            return atTheExchange && op.hitWindUp && op.hitWindUpRetry && coarse.hasHeldStrikes();
          };
          const bool nearMiss = finer && op.finerPathSlices > op.slicesPerPhase &&
                                rp.equalityViolation + rp.inequalityViolation < op.finerPathViolation;
          PathOptions fine = op;
          fine.slicesPerPhase = op.finerPathSlices;
          PathOptions other = op;
          other.hitWindUpAtOrigin = !op.hitWindUpAtOrigin;
          PathOptions fineOther = other;
          fineOther.slicesPerPhase = fine.slicesPerPhase;
          const std::string wound = std::string("the striker's ") +
                                    (other.hitWindUpAtOrigin ? "origin" : "contact point") + " wound up";
          const std::string slices = std::to_string(fine.slicesPerPhase) + " slices per phase";
          std::vector<std::string> attempts = rp.attempts;
          int iterations = rp.iterations;
          // One retry: true (and rp the retry's result) where it succeeds.
          auto retry = [&](const PathOptions& ro, const std::string& attempt, const std::string& note,
                           BoundResult* out) {
            if (!inTime(op)) return false;
            BoundResult r2 = once(ro, from, fromX);
            attempts.push_back(attemptLine(attempt, r2));
            iterations += r2.iterations;
            if (!r2.feasible) {
              if (out) *out = std::move(r2);
              return false;
            }
            r2.message += " (" + note + ")";
            r2.attempts = std::move(attempts);
            r2.iterations = iterations;
            rp = std::move(r2);
            return true;
          };
          // The finer step's own wind-up retry follows from how the finer solve failed.
          BoundResult rf;
          if (nearMiss && retry(fine, slices, "at " + slices, &rf)) return rp;
          const bool fineFailed = nearMiss && rf.level == BoundLevel::kPath;
          if (windUp(rp) && retry(other, wound + " instead", wound, nullptr)) return rp;
          if (fineFailed && windUp(rf) &&
              retry(fineOther, wound + " instead, " + slices, wound + ", at " + slices, nullptr))
            return rp;
          rp.attempts = std::move(attempts);
          rp.iterations = iterations;
          return rp;
        };
        int extra = coarseIterations;
        std::string note;
        if (o.coarsePathSlices > 0 && o.coarsePathSlices < o.slicesPerPhase) {
          PathOptions oc = o;
          oc.slicesPerPhase = o.coarsePathSlices;
          oc.solver.maxIterations = std::min(o.solver.maxIterations, o.coarsePathIterations);
          oc.curvatureFallback = false;
          oc.omplInit = false;
          PathProblem coarsePath(scene, skeleton, BoundLevel::kPath, oc, &coarse, &xc);
          BoundResult rc = solveBuilt(coarsePath, coarsePath.initialGuess(), oc, left());
          recheck(rc, oc, coarse, xc);
          extra += rc.iterations;
          if (rc.feasible) {
            const Eigen::VectorXd xp = static_cast<const CoarseSolution*>(rc.internal.get())->x;
            BoundResult rp = full(o, coarsePath, xp, false);
            rp.iterations += extra;
            if (rp.feasible) {
              rp.message += " (from a path of " + std::to_string(oc.slicesPerPhase) + " slices per phase)";
              return rp;
            }
            extra = rp.iterations;
            note = " (from P2: the full path from the " + std::to_string(oc.slicesPerPhase) +
                   "-slice path was infeasible)";
          } else {
            note = " (from P2: the " + std::to_string(oc.slicesPerPhase) + "-slice path was " +
                   boundStatusName(rc.status) + ")";
          }
        }
        BoundResult rp = full(o, coarse, xc, true);
        rp.iterations += extra;
        rp.message += note;
        return rp;
      };
      r = path(options, initialisation);
      // Both Hessians failed from this P2 point: a P2 solved with the other Hessian lands
      // elsewhere and may lead P3 to a feasible path.
      if (!r.feasible && options.curvatureFallback && options.pathCurvatureFallback &&
          (options.timeLimit <= 0 || elapsed() < 0.5 * options.timeLimit)) {
        PathOptions other = options;
        other.numericCurvature = !options.numericCurvature;
        other.curvatureFallback = false;
        BoundResult r2 = path(other, nullptr);
        r2.iterations += r.iterations;
        r2.message += " (P2 and P3 again with numericCurvature " +
                      std::string(other.numericCurvature ? "on" : "off") + ")";
        if (r2.feasible || r2.equalityViolation + r2.inequalityViolation <
                               r.equalityViolation + r.inequalityViolation)
          r = r2;
        else
          r.iterations = r2.iterations;
      }
    }
  } catch (const std::invalid_argument& ex) {
    r = BoundResult();
    r.level = level;
    r.status = BoundStatus::kInvalid;
    r.message = ex.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace corvid::pathopt
