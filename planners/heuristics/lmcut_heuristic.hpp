#pragma once
/// @file
/// LM-cut (Helmert & Domshlak 2009): repeatedly computes h_max, finds a cut of operators
/// separating the state from the goal's zero-cost "goal zone", adds the cheapest cut cost
/// and lowers the cut's costs by it, until the goal's h_max is 0. Admissible.
///
/// Conditional effects: LM-cut counts one operator application once, so effect conditions
/// are dropped (an operator adds all its conditional adds unconditionally — a further
/// relaxation, hence still admissible). Because that can be much weaker than h_max with the
/// conditions kept, tasks with conditional effects get max(LM-cut, h_max), both admissible.

#include <memory>
#include <vector>

#include "planners/heuristics/relaxation_heuristic.hpp"

namespace corvid::planners {

class LmCutHeuristic : public Heuristic {
 public:
  explicit LmCutHeuristic(const SearchTask& task);
  Cost evaluate(const Word* s, std::vector<task::OperatorId>* preferred) override;
  bool admissible() const override { return true; }

 private:
  struct Op {
    std::vector<std::int32_t> pre, add;
    Cost baseCost = 0, cost = 0;
    std::int32_t unsatisfied = 0;
    std::int32_t supporter = -1;
  };
  enum : char { kUnmarked = 0, kBeforeGoal = 1, kGoalZone = 2 };

  void push(Cost c, std::int32_t f);
  void computeHmax(const Word* s);
  void updateHmax(const std::vector<std::int32_t>& cut);
  void relax(std::int32_t f, Cost v);

  const SearchTask& task_;
  std::vector<Op> ops_;
  std::vector<std::vector<std::int32_t>> preOf_, achievers_;
  std::int32_t initFact_, goalFact_;
  std::vector<Cost> cost_;
  std::vector<char> status_;
  std::vector<std::pair<Cost, std::int32_t>> heap_;
  std::vector<std::int32_t> stack_, cut_, stateFacts_;
  std::unique_ptr<RelaxationHeuristic> hmax_;  // only for tasks with conditional effects
};

}  // namespace corvid::planners
