#include "lgp/goal_distance.hpp"

#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace corvid::lgp {

GoalDistance::GoalDistance(const task::GroundTask& task, const std::vector<double>& stepCost,
                           int maxDepth, std::size_t maxStates) {
  std::vector<SymbolicState> states;
  std::vector<int> depth;
  std::vector<char> goal;
  // Reverse edges: for each state, (predecessor, operator).
  std::vector<std::vector<std::pair<int, task::OperatorId>>> into;
  auto add = [&](SymbolicState s, int d) -> int {
    auto it = index_.find(s);
    if (it != index_.end()) return it->second;
    const int id = static_cast<int>(states.size());
    goal.push_back(isGoal(task, s) ? 1 : 0);
    index_.emplace(s, id);
    states.push_back(std::move(s));
    depth.push_back(d);
    into.emplace_back();
    return id;
  };
  add(initialState(task), 0);
  complete_ = true;
  // Breadth first, so a state's first depth is its shallowest.
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (goal[i] || depth[i] >= maxDepth) continue;
    for (task::OperatorId op = 0; op < task.numOperators(); ++op) {
      if (!applicable(task, states[i], op)) continue;
      const int j = add(successor(task, states[i], op), depth[i] + 1);
      into[j].push_back({static_cast<int>(i), op});
      if (states.size() > maxStates) {
        complete_ = false;
        break;
      }
    }
    if (!complete_) break;
  }
  if (!complete_) {
    index_.clear();
    return;
  }
  const std::size_t n = states.size();
  steps_.assign(n, kUnreachable);
  cost_.assign(n, std::numeric_limits<double>::infinity());
  std::deque<int> bfs;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> dijkstra;
  for (std::size_t i = 0; i < n; ++i)
    if (goal[i]) {
      steps_[i] = 0;
      cost_[i] = 0;
      bfs.push_back(static_cast<int>(i));
      dijkstra.push({0.0, static_cast<int>(i)});
    }
  while (!bfs.empty()) {
    const int j = bfs.front();
    bfs.pop_front();
    for (const auto& [i, op] : into[j])
      if (steps_[i] == kUnreachable) {
        steps_[i] = steps_[j] + 1;
        bfs.push_back(i);
      }
  }
  while (!dijkstra.empty()) {
    const auto [c, j] = dijkstra.top();
    dijkstra.pop();
    if (c > cost_[j]) continue;
    for (const auto& [i, op] : into[j]) {
      const double ci = c + stepCost[op];
      if (ci < cost_[i]) {
        cost_[i] = ci;
        dijkstra.push({ci, i});
      }
    }
  }
}

int GoalDistance::steps(const SymbolicState& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? 0 : steps_[it->second];
}

double GoalDistance::cost(const SymbolicState& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? 0.0 : cost_[it->second];
}

}  // namespace corvid::lgp
