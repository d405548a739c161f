#pragma once
// A plain uniform-cost search over a GroundTask, written independently of planners/, so the
// front-end tests can check the grounded task end to end: optimal costs match the IPC
// optimum and the plans it finds validate on the lifted task.

#include <functional>
#include <map>
#include <queue>
#include <unordered_map>
#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::testing {

using State = std::vector<bool>;

/// Sets derived facts by the stratified fixpoint (axioms are sorted by stratum).
inline void evaluateAxioms(const task::GroundTask& t, State& s) {
  for (const auto& f : t.axioms) s[f.head] = false;
  std::size_t i = 0;
  while (i < t.axioms.size()) {
    std::size_t end = i;
    while (end < t.axioms.size() && t.axioms[end].stratum == t.axioms[i].stratum) ++end;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = i; k < end; ++k) {
        const auto& a = t.axioms[k];
        if (s[a.head]) continue;
        bool ok = true;
        for (const auto& l : a.body) ok = ok && (s[l.fact] != l.negated);
        if (ok) s[a.head] = changed = true;
      }
    }
    i = end;
  }
}

inline bool holds(const std::vector<task::Literal>& lits, const State& s) {
  for (const auto& l : lits)
    if (s[l.fact] == l.negated) return false;
  return true;
}

inline State apply(const task::GroundTask& t, const task::Operator& o, const State& s) {
  State n = s;
  for (const auto& e : o.effects)
    if (e.del && holds(e.condition, s)) n[e.fact] = false;
  for (const auto& e : o.effects)
    if (!e.del && holds(e.condition, s)) n[e.fact] = true;
  evaluateAxioms(t, n);
  return n;
}

struct SearchResult {
  bool solved = false;
  bool exhausted = false;  ///< the whole reachable space was searched
  double cost = 0;
  std::vector<task::OperatorId> plan;
  long long expanded = 0;
};

inline SearchResult uniformCostSearch(const task::GroundTask& t, long long maxExpansions) {
  State init(t.numFacts(), false);
  for (auto f : t.init) init[f] = true;
  evaluateAxioms(t, init);
  std::vector<State> states{init};
  std::vector<double> g{0};
  std::vector<std::pair<int, int>> parent{{-1, -1}};
  std::unordered_map<State, int> ids{{init, 0}};
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({0, 0});
  std::vector<char> closed{0};
  SearchResult r;
  while (!open.empty()) {
    auto [cost, id] = open.top();
    open.pop();
    if (closed[id] || cost > g[id]) continue;
    closed[id] = 1;
    if (holds(t.goal, states[id])) {
      r.solved = true;
      r.cost = cost;
      for (int s = id; parent[s].first >= 0; s = parent[s].first) r.plan.push_back(parent[s].second);
      std::reverse(r.plan.begin(), r.plan.end());
      return r;
    }
    if (++r.expanded > maxExpansions) return r;
    for (int o = 0; o < t.numOperators(); ++o) {
      const auto& op = t.operators[o];
      if (!holds(op.precondition, states[id])) continue;
      State n = apply(t, op, states[id]);
      double c = cost + op.cost;
      auto it = ids.find(n);
      if (it == ids.end()) {
        int nid = static_cast<int>(states.size());
        ids.emplace(n, nid);
        states.push_back(std::move(n));
        g.push_back(c);
        parent.push_back({id, o});
        closed.push_back(0);
        open.push({c, nid});
      } else if (c < g[it->second]) {
        g[it->second] = c;
        parent[it->second] = {id, o};
        open.push({c, it->second});
      }
    }
  }
  r.exhausted = true;
  return r;
}

}  // namespace corvid::testing
