#pragma once
/// @file
/// Exact symbolic goal distance within the search's depth limit. The symbolic part of an LGP
/// task is small (a few objects, two grippers, a few supports), so its reachable state space
/// up to `maxDepth` steps can be enumerated once; a backward pass from the goal states then
/// gives, for every state, the fewest steps and the cheapest step cost to a goal state.
///
/// The tree search uses both: a node at depth d whose state needs more than maxDepth - d
/// steps cannot reach the goal within the limit and is never created, and the queues order
/// nodes by cost so far plus cost to go (an A*-like f value) instead of cost so far alone.
/// Like the goal nodes of the tree, goal states are not expanded.

#include <cstddef>
#include <unordered_map>
#include <vector>

#include "lgp/symbolic_state.hpp"

namespace corvid::lgp {

class GoalDistance {
 public:
  static constexpr int kUnreachable = 1 << 29;

  /// Enumerates the states reachable from the initial state in at most `maxDepth` steps.
  /// When there are more than `maxStates`, gives up: complete() is false and every state
  /// then gets distance 0 (no pruning, no guidance).
  GoalDistance(const task::GroundTask& task, const std::vector<double>& stepCost, int maxDepth,
               std::size_t maxStates = 200000);

  bool complete() const { return complete_; }
  std::size_t numStates() const { return steps_.size(); }

  /// Fewest steps from `s` to a goal state (kUnreachable when none within the limit). Exact
  /// for every state reached at depth d within maxDepth - d steps, which is all the tree
  /// needs; 0 when the enumeration was incomplete or `s` was never reached.
  int steps(const SymbolicState& s) const;
  /// Cheapest sum of step costs from `s` to a goal state (same conventions; +inf when none).
  double cost(const SymbolicState& s) const;

 private:
  bool complete_ = false;
  std::unordered_map<SymbolicState, int> index_;
  std::vector<int> steps_;
  std::vector<double> cost_;
};

}  // namespace corvid::lgp
