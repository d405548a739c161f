#pragma once
/// @file
/// What the tree search needs from the path optimisation: the feasibility and cost of a
/// skeleton at one bound level. The search owns one BoundWorker per thread (one scene state
/// per thread); a worker's result must depend only on the job, never on earlier jobs, so
/// that the search is deterministic for a given seed.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lgp/trajectory.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::lgp {

/// The iterations of one solver run inside a bound solve (a bound makes several: restarts,
/// contact sides, the P2 inside a P3, retries), for studying how solves progress.
struct SolveTrace {
  std::vector<double> violation;  ///< constraint violation (max norm) per iteration
  std::vector<double> objective;  ///< objective per iteration
};

struct BoundOutcome {
  bool feasible = false;
  double cost = 0;
  double eqViolation = 0;
  double ineqViolation = 0;
  int iterations = 0;
  double seconds = 0;      ///< wall time of the solve
  std::string status;      ///< e.g. "converged", "infeasible", "time-limit", "error: ..."
  /// The path as a user file; set for feasible P3 outcomes (and for every outcome when the
  /// evaluator was asked for bound paths).
  std::shared_ptr<const Trajectory> trajectory;
  /// Evaluator-specific data handed to the next level of the same node (e.g. the P2
  /// keyframes that initialise P3).
  std::shared_ptr<const void> warmStart;
  /// Set on an infeasible outcome of a BoundEffort::kFirst job when the evaluator has more
  /// starts to try (a kRest job of the same bound may still find it feasible).
  bool moreStarts = false;
  /// Every solver run of the bound in order, when the evaluator was asked to trace its level.
  std::vector<SolveTrace> traces;
  /// The starts the evaluator made for this bound, one line each, in order (for the path
  /// optimisation: pathopt::BoundResult::attempts).
  std::vector<std::string> attempts;
};

/// How much of its multi-start effort an evaluator spends on a job. The search evaluates a
/// P2 in two passes: every terminal node's first starts (for the path optimisation: the
/// plain solve and the first contact side), then, for the nodes where they failed, the other
/// starts (the other contact sides, restarts), which cost several times more.
enum class BoundEffort {
  kAll,    ///< every start
  kFirst,  ///< the first starts only
  kRest,   ///< the starts after the first ones, known to have failed
};

struct BoundJob {
  const pathopt::Skeleton* skeleton = nullptr;
  pathopt::BoundLevel level = pathopt::BoundLevel::kPose;
  std::uint64_t seed = 0;
  const BoundOutcome* previous = nullptr;  ///< this node's outcome one level lower, if any
  double timeLimit = 0;                    ///< seconds; 0 = none
  BoundEffort effort = BoundEffort::kAll;
};

class BoundWorker {
 public:
  virtual ~BoundWorker() = default;
  virtual BoundOutcome evaluate(const BoundJob& job) = 0;
};

class BoundEvaluator {
 public:
  virtual ~BoundEvaluator() = default;
  /// A worker with its own state; called once per search thread.
  virtual std::unique_ptr<BoundWorker> makeWorker() const = 0;
};

}  // namespace corvid::lgp
