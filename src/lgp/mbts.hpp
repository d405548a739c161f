#pragma once
/// @file
/// Multi-bound tree search (seed, Sec. V): best-first search over the decision tree whose
/// nodes are skeletons. A node's P1 bound decides whether its subtree lives; goal nodes
/// (terminal) are evaluated at P2 and then P3; queues are ordered by the last bound's cost
/// plus the symbolic cost; a P1 failure of an action is generalised to the same action
/// elsewhere in the subtree of the nearest ancestor that touched one of its frames (or the
/// root). Anytime: collects solutions (P3-feasible terminal nodes) until N or the time limit.
///
/// Determinism: bound jobs are formed in fixed-size batches from the queues, evaluated in
/// parallel, and merged in batch order; job seeds derive from the search seed and node ids.
/// Results are therefore the same for a given seed whatever the thread count, as long as the
/// time limit does not cut the search.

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
  /// through a pipe (warmStart does not, so a P3 job re-solves its own P2).
  bool processes = false;
  int maxDepth = 6;            ///< longest skeleton considered
  int batchP1 = 8;             ///< P1 jobs per round (independent of threads: determinism)
  int batchP2 = 2;
  int batchP3 = 2;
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
};

struct Solution {
  int node = 0;
  double time = 0;           ///< wall seconds since the start of the search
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
