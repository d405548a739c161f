#pragma once
/// @file
/// Per-state bookkeeping of a search, indexed by StateId, and plan extraction.

#include <algorithm>
#include <memory>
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

/// Nodes in fixed-size chunks, created on first access: growth never copies.
class SearchSpace {
 public:
  SearchNode& operator[](StateId id) {
    const size_t chunk = size_t(id) >> kChunkBits;
    while (chunk >= chunks_.size()) chunks_.emplace_back(new SearchNode[kChunkSize]);
    return chunks_[chunk][size_t(id) & (kChunkSize - 1)];
  }
  const SearchNode& at(StateId id) const {
    return chunks_[size_t(id) >> kChunkBits][size_t(id) & (kChunkSize - 1)];
  }
  std::vector<task::OperatorId> trace(StateId goal) const {
    std::vector<task::OperatorId> plan;
    for (StateId s = goal; at(s).parent >= 0; s = at(s).parent) plan.push_back(at(s).op);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }
  size_t bytes() const { return chunks_.size() * kChunkSize * sizeof(SearchNode); }

 private:
  static constexpr int kChunkBits = 14;
  static constexpr size_t kChunkSize = size_t(1) << kChunkBits;
  std::vector<std::unique_ptr<SearchNode[]>> chunks_;
};

}  // namespace corvid::planners
