#pragma once
/// @file
/// LGP with skeletons proposed by a task planner (`corvid solve --planner external:NAME`, or a
/// built-in classical planner): instead of growing a decision tree (mbts.hpp), the search
/// pulls one skeleton at a time from a SkeletonStream over the task's symbolic part and
/// evaluates it with the geometric bounds.
///
/// The search runs in rounds: `StreamOptions::lookahead` planner calls (1 by default), then
/// the evaluation of their skeletons together. Per proposed skeleton a_1..a_n:
/// - P1 on every prefix a_1..a_k, k = 1..n, in batches of `batchP1` jobs in prefix order
///   (evaluated in parallel, threads or processes as in mbts); P1 results are cached per
///   prefix, so a prefix shared by several skeletons is solved once. After a batch with an
///   infeasible prefix no longer prefixes are solved;
/// - the shortest P1-infeasible prefix is forbidden (SkeletonStream::forbidPrefix), so the
///   planner's next proposal avoids every skeleton that starts with it;
/// - otherwise P2, then P3 on the whole skeleton; P3-feasible is a solution. As in mbts, a
///   skeleton's P3 runs right after its P2 in the same worker, initialised from that P2;
///   within a round the skeletons take the free slots by P1 cost + symbolic cost (the
///   planner's order breaks ties) and their outcomes are recorded as they arrive. The whole
///   skeleton is then forbidden as a prefix (all of the round's prefixes are handed to the
///   stream at the end of the round, in that order): like mbts, the search never extends a
///   skeleton that reaches the goal;
/// - a skeleton longer than `maxDepth` is not evaluated; its first maxDepth + 1 steps are
///   forbidden, which keeps every later proposal within the depth limit.
/// Anytime: runs until `solutions` solutions, the time limit, or the planner finds no more
/// skeletons (or fails). Each planner call gets the search's remaining time.
///
/// Determinism: job seeds derive from the search seed and the prefix's operators, P1 jobs
/// are merged in prefix order and the forbidden prefixes reach the stream in a fixed order,
/// so for a deterministic planner the bounds and their outcomes do not depend on the thread
/// count unless the time limit cuts the search (with lookahead > 1, the order of the P2/P3
/// records and solutions of one round follows the clock).
///
/// SearchResult conventions: a record's `node` numbers the distinct prefix (1, 2, ... in the
/// order first evaluated); stats.nodes counts distinct prefixes, stats.expanded the skeletons
/// proposed; generalisedPruned stays 0.

#include <functional>
#include <string>
#include <vector>

#include "lgp/bound_evaluator.hpp"
#include "lgp/lgp_task.hpp"
#include "lgp/mbts.hpp"
#include "planners/task_planner.hpp"

namespace corvid::external {
class SkeletonStream;
}

namespace corvid::lgp {

/// One call of the task planner, as recorded in summary.json's "planner_calls".
struct PlannerCall {
  int index = 0;              ///< 1-based, in call order
  std::string planner;        ///< the planner's name, e.g. "external:strips", "astar(h=lmcut)"
  std::string status;         ///< planners::planStatusName of the call's outcome
  double seconds = 0;         ///< wall seconds of the call
  double time = 0;            ///< wall seconds since the start of the search, at its return
  int forbiddenPlans = 0;     ///< skeletons forbidden in this call's task (proposed before)
  int forbiddenPrefixes = 0;  ///< prefixes forbidden in this call's task
  std::string skeleton;       ///< the proposed skeleton, "(a x) (b y)"; empty when none
  double symbolicCost = 0;    ///< its symbolic cost
  /// What the bounds made of the skeleton: "solution K", "P1 infeasible at step K",
  /// "P2 infeasible", "P3 infeasible", "longer than --max-depth", "time limit" (cut before
  /// it was decided), "search ended first" (enough solutions in its round before its P3);
  /// empty when the call proposed nothing.
  std::string verdict;
  std::string forbidden;  ///< the prefix forbidden after the evaluation, if any
  std::string message;    ///< the planner's message (errors, stderr tail)
};

struct StreamSearchResult {
  SearchResult search;
  std::vector<PlannerCall> plannerCalls;
  /// True when the stream ended because the planner failed (crash, no or invalid plan, out
  /// of memory) rather than running out of skeletons or time; see the last call's message.
  bool plannerFailed = false;
  /// The status of the last planner call (why the stream ended, when it did).
  planners::PlanStatus lastStatus = planners::PlanStatus::kSolved;
};

/// Called after each solution is found (index into result.search.solutions).
using StreamSolutionCallback = std::function<void(const StreamSearchResult&, int)>;

struct StreamOptions {
  /// Planner calls per round. With more than one, a round's skeletons are proposed without
  /// the feedback of each other's P1 results (later rounds have it), but their P2 and P3
  /// solves run in parallel batches ordered by bound cost.
  int lookahead = 1;
};

/// Runs the search. Preconditions: `stream` streams plans of `task.symbolic` (constructed on
/// it) and nothing else uses it meanwhile. Uses from `options`: timeLimit, solutions, seed,
/// threads, processes, maxDepth, batchP1, levelTimeLimit, progress, progressInterval.
StreamSearchResult solveSkeletonStream(const LgpTask& task, const BoundEvaluator& evaluator,
                                       external::SkeletonStream& stream,
                                       const SearchOptions& options,
                                       const StreamSolutionCallback& onSolution = {},
                                       const StreamOptions& streamOptions = {});

}  // namespace corvid::lgp
