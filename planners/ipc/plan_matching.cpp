#include "planners/ipc/plan_matching.hpp"

#include <unordered_map>

namespace corvid::external {

bool holds(const std::vector<task::Literal>& lits, const std::vector<bool>& state) {
  for (const auto& l : lits)
    if (state[l.fact] == l.negated) return false;
  return true;
}

void evaluateAxioms(const task::GroundTask& task, std::vector<bool>& state) {
  if (task.axioms.empty()) return;
  for (std::size_t f = 0; f < task.facts.size(); ++f)
    if (task.facts[f].derived) state[f] = false;
  std::size_t begin = 0;
  while (begin < task.axioms.size()) {
    std::size_t end = begin;
    while (end < task.axioms.size() && task.axioms[end].stratum == task.axioms[begin].stratum)
      ++end;
    bool changed = true;
    while (changed) {
      changed = false;
      for (std::size_t a = begin; a < end; ++a) {
        const auto& ax = task.axioms[a];
        if (!state[ax.head] && holds(ax.body, state)) {
          state[ax.head] = true;
          changed = true;
        }
      }
    }
    begin = end;
  }
}

void applyOperator(const task::GroundTask& task, task::OperatorId op, std::vector<bool>& state) {
  const auto& o = task.operators[op];
  std::vector<std::pair<task::FactId, bool>> changes;
  for (const auto& e : o.effects)
    if (holds(e.condition, state)) changes.emplace_back(e.fact, !e.del);
  for (const auto& c : changes)
    if (!c.second) state[c.first] = false;
  for (const auto& c : changes)
    if (c.second) state[c.first] = true;
  evaluateAxioms(task, state);
}

std::vector<bool> replayState(const task::GroundTask& task,
                              const std::vector<task::OperatorId>& ops) {
  std::vector<bool> state(task.facts.size(), false);
  for (auto f : task.init) state[f] = true;
  evaluateAxioms(task, state);
  for (auto op : ops) applyOperator(task, op, state);
  return state;
}

MatchedPlan matchPlan(const task::GroundTask& task, const std::vector<PlanStepText>& plan) {
  std::unordered_map<std::string, std::vector<task::OperatorId>> byName;
  for (task::OperatorId i = 0; i < task.numOperators(); ++i)
    byName[task.operators[i].str()].push_back(i);
  MatchedPlan result;
  std::vector<bool> state = replayState(task, {});
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const auto& step = plan[k];
    auto it = byName.find(step.str());
    task::OperatorId chosen = -1;
    if (it != byName.end())
      for (auto op : it->second)
        if (holds(task.operators[op].precondition, state)) {
          chosen = op;
          break;
        }
    if (chosen < 0) {
      std::string why;
      if (it == byName.end()) {
        why = "no such action (or never applicable in this task)";
      } else {
        const auto& pre = task.operators[it->second.front()].precondition;
        for (const auto& l : pre)
          if (state[l.fact] == l.negated) {
            why = "unsatisfied precondition " + std::string(l.negated ? "(not " : "") +
                  task.facts[l.fact].str() + (l.negated ? ")" : "");
            break;
          }
      }
      result.error = "step " + std::to_string(k + 1) + " " + step.str() + ": " + why;
      return result;
    }
    applyOperator(task, chosen, state);
    result.steps.push_back(chosen);
    result.cost += task.operators[chosen].cost;
  }
  for (const auto& g : task.goal)
    if (state[g.fact] == g.negated) {
      result.error = "goal not satisfied: " + std::string(g.negated ? "(not " : "") +
                     task.facts[g.fact].str() + (g.negated ? ")" : "");
      return result;
    }
  result.valid = true;
  return result;
}

}  // namespace corvid::external
