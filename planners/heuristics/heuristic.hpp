#pragma once
/// @file
/// State evaluators used by the searches. A heuristic maps a packed state to an estimate
/// of the remaining cost (in the SearchTask's integer cost units), or kDeadEnd when the
/// relaxation proves that no goal state is reachable from it.

#include <memory>
#include <string>
#include <vector>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

/// How a heuristic prices operators: as the task says, all 1, or cost + 1 (LAMA's trick
/// against zero-cost operators).
enum class CostType { kNormal, kOne, kPlusOne };

class Heuristic {
 public:
  static constexpr Cost kDeadEnd = kInfiniteCost;
  virtual ~Heuristic() = default;
  /// Estimate for `s`. When `preferred` is non-null, heuristics that compute preferred
  /// operators append them (ids of operators, possibly not all applicable in `s`).
  virtual Cost evaluate(const Word* s, std::vector<task::OperatorId>* preferred) = 0;
  /// Never overestimates the optimal remaining cost (with CostType::kNormal).
  virtual bool admissible() const = 0;
  virtual bool providesPreferred() const { return false; }
};

Cost adjustedCost(const SearchTask& task, task::OperatorId op, CostType type);

}  // namespace corvid::planners
