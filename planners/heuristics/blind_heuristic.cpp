#include "planners/heuristics/blind_heuristic.hpp"

#include <algorithm>

namespace corvid::planners {

BlindHeuristic::BlindHeuristic(const SearchTask& task) : task_(task) {
  minCost_ = task.numOperators() ? kInfiniteCost : 0;
  for (int i = 0; i < task.numOperators(); ++i) minCost_ = std::min(minCost_, task.cost(i));
  if (minCost_ >= kInfiniteCost) minCost_ = 0;
}

}  // namespace corvid::planners
