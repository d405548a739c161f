#pragma once
/// @file
/// Multi-bound tree search (seed, Sec. V): best-first search over the decision tree whose
/// nodes are skeletons. A node's P1 bound decides whether its subtree lives; goal nodes
/// (terminal) are evaluated at P2 and then P3; queues are ordered by the last bound's cost
/// plus the symbolic cost; a P1 failure of an action is generalised to the same action
/// elsewhere in the subtree of the nearest ancestor that touched one of its frames (or the
/// root). Anytime: collects solutions (P3-feasible terminal nodes) until N or the time limit.
///
/// Queues: with the goal distance (GoalDistance), by cost so far plus the exact symbolic
/// cost to go, and nodes that cannot reach the goal within maxDepth are never created.
///
/// Scheduling and determinism: P1 jobs (the ones that steer the search) are formed in
/// fixed-size batches from the queues, evaluated in parallel and merged in batch order. A
/// terminal node that passes P1 joins a queue served alternately cheapest (path P1 cost +
/// symbolic cost) and oldest first; a free slot goes to the next of them before the next
/// P1 job: its P2 runs (first starts only, with twoPassP2; a node whose first starts fail
/// joins a second such queue for its other starts, served when the first is empty), and when feasible its P3 follows in the
/// same worker, initialised from that P2 (also in a child process), while the other slots go
/// on with P1 batches (and the P1 slot, one beyond `threads`, keeps them going while chains
/// fill the others). P2/P3 outcomes never change which P1 jobs come next (terminal nodes
/// have no children), so they are merged as soon as they arrive. Job seeds derive from the
/// search seed and the skeleton (skeletonSeed). For a given seed, the P1 sequence and every
/// outcome are therefore the same whatever the thread count and timing, as long as the time
/// limit or the solution count does not cut the search; the order of the records and
/// solutions of different terminal nodes is the order in which their solves end.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "lgp/bound_evaluator.hpp"
#include "lgp/lgp_task.hpp"

namespace corvid::lgp {

struct SearchOptions {
  double timeLimit = 60;       ///< wall seconds for the whole search
  int solutions = 12;          ///< stop after this many solutions
  std::uint64_t seed = 1;
  int threads = 0;             ///< 0 = all cores
  /// Run each bound job in a forked child process instead of a thread. Needed when the
  /// evaluator's solver is not thread-safe (Ipopt's MUMPS is not); the outcome travels back
  /// through a pipe. warmStart does not, but mbts runs a node's P3 in the child of its P2.
  bool processes = false;
  int maxDepth = 6;            ///< longest skeleton considered
  int batchP1 = 8;             ///< P1 jobs per round (independent of threads: determinism)
  long long maxNodes = 2000000;
  bool generalise = true;      ///< the infeasibility generalisation of the original
  /// Order the queues by cost so far plus the exact symbolic cost to the goal (GoalDistance)
  /// and never create a node that cannot reach the goal within maxDepth. Off: cost so far
  /// only, and only non-goal nodes at the depth limit are dropped (the original's rule).
  bool goalDistance = true;
  /// Expand every node as soon as its P1 passes, so that the P1 queue orders all fresh
  /// nodes (off: nodes are expanded best first only until a P1 batch is full).
  bool expandAll = true;
  /// P2 in two passes: every terminal node's first starts, then, in a queue of their own,
  /// the other starts (contact sides, restarts) of the nodes whose first starts failed (off:
  /// all starts at once, in the order the nodes passed P1).
  bool twoPassP2 = true;
  /// One slot more than `threads` (the P1 slot), used only by P1 jobs while P2/P3 chains
  /// fill the others and while P1 solves have taken less than this share of the bound solve
  /// seconds so far: the tree keeps growing while long P2 and P3 solves run, without
  /// starving them. 0: no P1 slot (chains can then stop the tree).
  double p1Share = 0.25;
  /// Wall seconds per bound solve at P1, P2, P3 (0 = only the search's remaining time).
  double levelTimeLimit[3] = {0, 0, 0};
  std::ostream* progress = nullptr;  ///< live progress lines; null = quiet
  double progressInterval = 0.5;     ///< seconds between progress lines
};

/// One bound evaluation, as recorded in summary.json.
struct BoundRecord {
  int node = 0;
  std::string skeleton;  ///< "(grasp gripperR stick) (push stickTip redBall table)"
  int level = 1;
  bool feasible = false;
  double cost = 0;
  double eqViolation = 0;
  double ineqViolation = 0;
  int iterations = 0;
  double seconds = 0;  ///< solve time
  double time = 0;     ///< wall seconds since the start of the search, at merge
  std::string status;
  double started = -1;   ///< wall seconds since the start when the job started (-1: unknown)
  double finished = -1;  ///< ... when its outcome arrived (before the merge; -1: unknown)
  std::vector<SolveTrace> traces;  ///< the outcome's solver traces (empty unless traced)
  std::vector<std::string> attempts;  ///< the outcome's starts (BoundOutcome::attempts)
};

struct Solution {
  int node = 0;
  double time = 0;           ///< wall seconds since the start of the search
  double cpuTime = -1;       ///< CPU seconds (search and bound processes) by then; -1: unknown
  double cost = 0;           ///< P3 cost
  double symbolicCost = 0;   ///< sum of step costs
  double boundCost[3] = {0, 0, 0};
  std::vector<task::OperatorId> operators;
  pathopt::Skeleton skeleton;
  std::shared_ptr<const Trajectory> trajectory;
};

enum class SearchStatus {
  kSolutions,   ///< the requested number of solutions was found
  kTimeLimit,   ///< time ran out (solutions may be non-empty)
  kExhausted,   ///< the tree (up to maxDepth) holds nothing more to evaluate
  kNodeLimit,
};
const char* searchStatusName(SearchStatus s);

struct SearchStats {
  long long nodes = 0;
  long long expanded = 0;
  long long bounds[3] = {0, 0, 0};
  long long infeasible[3] = {0, 0, 0};
  double boundSeconds[3] = {0, 0, 0};
  long long generalisedPruned = 0;  ///< nodes cut by infeasibility literals
  long long distancePruned = 0;     ///< nodes not created: goal beyond the depth limit
  long long symbolicStates = 0;     ///< states enumerated for the goal distance (0: off)
  double elapsed = 0;
  double cpuSeconds = -1;  ///< user + system CPU of the search and its bound jobs; -1: unknown
};

struct SearchResult {
  SearchStatus status = SearchStatus::kExhausted;
  std::vector<BoundRecord> records;
  std::vector<Solution> solutions;  ///< in the order found
  SearchStats stats;
  /// Indices into `solutions`, best P3 cost first.
  std::vector<int> ranking() const;
};

/// Called after each solution is found (index into SearchResult::solutions).
using SolutionCallback = std::function<void(const SearchResult&, int)>;

SearchResult solveMbts(const LgpTask& task, const BoundEvaluator& evaluator,
                       const SearchOptions& options, const SolutionCallback& onSolution = {});

/// "(a x y) (b z)" — the skeleton as text.
std::string skeletonText(const pathopt::Skeleton& s);

}  // namespace corvid::lgp
