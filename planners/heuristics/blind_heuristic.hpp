#pragma once
/// @file
/// The blind heuristic: 0 in goal states, the cheapest operator cost elsewhere. Admissible;
/// turns A* into uniform-cost search.

#include "planners/heuristics/heuristic.hpp"

namespace corvid::planners {

class BlindHeuristic : public Heuristic {
 public:
  explicit BlindHeuristic(const SearchTask& task);
  Cost evaluate(const Word* s, std::vector<task::OperatorId>*) override {
    return task_.isGoal(s) ? 0 : minCost_;
  }
  bool admissible() const override { return true; }

 private:
  const SearchTask& task_;
  Cost minCost_ = 0;
};

}  // namespace corvid::planners
