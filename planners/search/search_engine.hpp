#pragma once
/// @file
/// The searches over a SearchTask: eager best-first (A*, weighted A*, greedy, optionally
/// with a preferred-operator queue), lazy greedy best-first with preferred operators and
/// boosting, and breadth-first. Each takes the shared SearchContext (task, successor
/// generator, termination condition, statistics, optional cost bound) and returns a
/// SearchOutcome. Tie-breaking is FIFO among equal keys, hence deterministic.

#include <functional>
#include <string>
#include <vector>

#include "planners/heuristics/heuristic.hpp"
#include "planners/search/successor_generator.hpp"
#include "planners/task_planner.hpp"

namespace corvid::planners {

struct SearchContext {
  const SearchTask& task;
  const SuccessorGenerator& successors;
  Termination& termination;
  SearchStatistics& stats;
  /// Only plans of integer cost strictly below this are sought (anytime restarts).
  Cost bound = kInfiniteCost;
};

struct SearchOutcome {
  /// kSolved, kUnsolvable (space exhausted without bound), kIncomplete (exhausted under a
  /// bound, or incomplete pruning), kTimeout, kOutOfMemory.
  PlanStatus status = PlanStatus::kError;
  std::vector<task::OperatorId> plan;
  Cost cost = 0;  ///< integer cost (SearchTask units)
  std::string message;
};

struct EagerOptions {
  /// Keys: f = g + weight*h when `greedy` is false, h alone when true.
  double weight = 1;
  bool greedy = false;
  bool reopenClosed = true;
  bool preferred = false;  ///< second queue of states reached by preferred operators
  int boost = 0;           ///< priority bonus of the preferred queue on progress
  /// Prune successors with g + h >= bound (true for admissible h) rather than g >= bound.
  bool pruneWithH = false;
};

struct LazyOptions {
  bool preferred = true;
  int boost = 1000;
  bool randomizeSuccessors = false;
  bool preferredFirst = false;
  unsigned seed = 0;
};

SearchOutcome eagerSearch(SearchContext& ctx, Heuristic& h, const EagerOptions& options);
SearchOutcome lazySearch(SearchContext& ctx, Heuristic& h, const LazyOptions& options);
/// Goal test at generation; optimal in plan length (and in cost on unit-cost tasks).
SearchOutcome breadthFirstSearch(SearchContext& ctx);

}  // namespace corvid::planners

namespace corvid::planners {

/// Anytime improvement: lazySearch on `first` (with `preferred`), then eagerSearch on
/// `improve` with weights 5, 3, 2, 1 (then 1 again) under the bound "cheaper than the best
/// plan so far". `onPlan` is
/// called with each improving plan. Stops at the limit or when a search exhausts the space
/// under the bound, which proves the last plan optimal (g-pruning is complete for cheaper
/// plans whatever the heuristic, since heuristics only prune relaxed dead ends).
SearchOutcome anytimeSearch(SearchContext& ctx, Heuristic& first, Heuristic& improve,
                            bool preferred,
                            const std::function<void(const SearchOutcome&)>& onPlan);

}  // namespace corvid::planners
