#pragma once
/// @file
/// h_max, h_add and h_FF: one generalised Dijkstra exploration of the delete relaxation
/// (RelaxedTask), combining precondition costs by max (h_max) or sum (h_add, h_FF). h_FF
/// then extracts a relaxed plan along the cheapest (h_add) supporters, counts each task
/// operator once, and reports the plan's operators whose preconditions hold in the state
/// as preferred operators.

#include <vector>

#include "planners/heuristics/relaxed_task.hpp"

namespace corvid::planners {

class RelaxationHeuristic : public Heuristic {
 public:
  enum class Kind { kMax, kAdd, kFF };
  RelaxationHeuristic(const SearchTask& task, Kind kind, CostType costType);

  Cost evaluate(const Word* s, std::vector<task::OperatorId>* preferred) override;
  bool admissible() const override {
    return kind_ == Kind::kMax && costType_ == CostType::kNormal;
  }
  bool providesPreferred() const override { return kind_ == Kind::kFF; }
  /// After evaluate(): the relaxed cost of fact `f` (kInfiniteCost when unreached, may be an
  /// overestimate of the final value for facts beyond the goal when the search stopped early).
  Cost factCost(task::FactId f) const { return cost_[f]; }

 private:
  void fire(std::int32_t op, Cost value);
  void push(Cost c, task::FactId f);

  const SearchTask& task_;
  Kind kind_;
  CostType costType_;
  RelaxedTask relaxed_;
  std::vector<char> isGoal_;
  std::vector<Cost> cost_;
  std::vector<std::int32_t> supporter_;
  std::vector<std::int32_t> unsatisfied_;
  std::vector<Cost> value_;
  std::vector<std::pair<Cost, task::FactId>> heap_;
  std::vector<unsigned> factMark_, opMark_;
  unsigned generation_ = 0;
  std::vector<task::FactId> stack_;
};

}  // namespace corvid::planners
