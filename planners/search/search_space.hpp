#pragma once
/// @file
/// Per-state bookkeeping of a search, indexed by StateId, and plan extraction.

#include <algorithm>
#include <vector>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

struct SearchNode {
  enum Status : std::uint8_t { kNew, kOpen, kClosed, kDeadEnd };
  Cost g = 0;
  Cost h = 0;
  StateId parent = -1;
  task::OperatorId op = -1;
  Status status = kNew;
};

class SearchSpace {
 public:
  SearchNode& operator[](StateId id) {
    if (size_t(id) >= nodes_.size()) nodes_.resize(std::max<size_t>(size_t(id) + 1, nodes_.size() * 2));
    return nodes_[id];
  }
  std::vector<task::OperatorId> trace(StateId goal) const {
    std::vector<task::OperatorId> plan;
    for (StateId s = goal; nodes_[s].parent >= 0; s = nodes_[s].parent) plan.push_back(nodes_[s].op);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }
  size_t bytes() const { return nodes_.capacity() * sizeof(SearchNode); }

 private:
  std::vector<SearchNode> nodes_;
};

}  // namespace corvid::planners
