#include "lgp/symbolic_state.hpp"

namespace corvid::lgp {

namespace {

void applyAxioms(const task::GroundTask& t, SymbolicState& s) {
  if (t.axioms.empty()) return;
  for (std::size_t i = 0; i < t.facts.size(); ++i)
    if (t.facts[i].derived) s[i] = false;
  std::size_t a = 0;
  while (a < t.axioms.size()) {
    std::size_t end = a;
    while (end < t.axioms.size() && t.axioms[end].stratum == t.axioms[a].stratum) ++end;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t k = a; k < end; ++k) {
        const auto& ax = t.axioms[k];
        if (!s[ax.head] && holds(s, ax.body)) {
          s[ax.head] = true;
          changed = true;
        }
      }
    }
    a = end;
  }
}

}  // namespace

SymbolicState initialState(const task::GroundTask& t) {
  SymbolicState s(t.facts.size(), false);
  for (auto f : t.init) s[f] = true;
  applyAxioms(t, s);
  return s;
}

bool holds(const SymbolicState& s, const std::vector<task::Literal>& lits) {
  for (const auto& l : lits)
    if (s[l.fact] == l.negated) return false;
  return true;
}

bool applicable(const task::GroundTask& t, const SymbolicState& s, task::OperatorId op) {
  return holds(s, t.operators[op].precondition);
}

SymbolicState successor(const task::GroundTask& t, const SymbolicState& s, task::OperatorId op) {
  SymbolicState next = s;
  const auto& o = t.operators[op];
  for (const auto& e : o.effects)
    if (e.del && holds(s, e.condition)) next[e.fact] = false;
  for (const auto& e : o.effects)
    if (!e.del && holds(s, e.condition)) next[e.fact] = true;
  applyAxioms(t, next);
  return next;
}

bool isGoal(const task::GroundTask& t, const SymbolicState& s) { return holds(s, t.goal); }

}  // namespace corvid::lgp
