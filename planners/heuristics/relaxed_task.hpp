#pragma once
/// @file
/// The delete relaxation of a SearchTask as the h_max/h_add/h_FF explorations use it.
/// Negative preconditions, negative conditions and deletes are dropped. An operator becomes
/// one relaxed operator for its unconditional adds and one per conditional add (its
/// precondition joined with the effect condition); an axiom becomes a zero-cost relaxed
/// operator. Every relaxed operator remembers the task operator it came from (-1 for
/// axioms), so relaxed plans map back to preferred operators.

#include <vector>

#include "planners/heuristics/heuristic.hpp"

namespace corvid::planners {

struct RelaxedOperator {
  std::vector<task::FactId> pre;  ///< positive, deduplicated
  std::vector<task::FactId> add;
  Cost cost = 0;
  task::OperatorId origin = -1;  ///< -1 for axioms
};

struct RelaxedTask {
  std::vector<RelaxedOperator> ops;
  std::vector<task::FactId> goal;                    ///< positive goal facts
  std::vector<std::vector<std::int32_t>> preOf;      ///< fact -> relaxed ops needing it
  std::vector<std::int32_t> noPre;                   ///< relaxed ops without precondition
  int numFacts = 0;
};

/// `splitConditional` true: one relaxed op per conditional effect (as above); false: every
/// effect condition is dropped, so each operator is a single relaxed op with all its adds
/// (weaker, but one application of an operator is counted once: what LM-cut needs).
RelaxedTask buildRelaxedTask(const SearchTask& task, CostType costType, bool splitConditional);

}  // namespace corvid::planners
