#pragma once
/// @file
/// Multi-bound tree search (seed, Sec. V): best-first search over the decision tree whose
/// nodes are skeletons. A node's P1 bound decides whether its subtree lives; goal nodes
/// (terminal) are evaluated at P2 and then P3; queues are ordered by the last bound's cost
/// plus the symbolic cost; a P1 failure of an action is generalised to the same action
/// elsewhere in the subtree of the nearest ancestor that touched one of its frames (or the
/// root). Anytime: collects solutions (P3-feasible terminal nodes) until N or the time limit.
///
/// Scheduling and determinism: P1 jobs (the ones that steer the search) are formed in
/// fixed-size batches from the queues, evaluated in parallel and merged in batch order. A
/// terminal node that passes P1 joins a FIFO queue (within a batch, cheapest P1 first); a
/// free slot goes to the next of them before the next P1 job: its P2 runs, and when feasible
/// its P3 follows in the same worker, initialised from that P2 (also in a child process),
/// while the other slots go on with P1 batches. P2/P3 outcomes never change which P1 jobs
/// come next (terminal nodes have no children), so they are merged as soon as they arrive.
/// Job seeds derive from the search seed and node ids. For a given seed, the P1 sequence,
/// the order in which terminal nodes start P2, and every outcome are therefore the same
/// whatever the thread count and timing, as long as the time limit or the solution count
/// does not cut the search; the order of the records and solutions of different terminal
/// nodes is the order in which their solves end.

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
