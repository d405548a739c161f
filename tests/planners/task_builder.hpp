#pragma once
// Builds GroundTasks by fact name for the planner tests, and replays plans with the PDDL
// semantics written out independently of planners/ (conditions in the old state, add wins).

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::planners::testing {

class TaskBuilder {
 public:
  task::FactId fact(const std::string& name, bool derived = false) {
    auto it = ids_.find(name);
    if (it != ids_.end()) return it->second;
    task::Fact f;
    f.predicate = name;
    f.derived = derived;
    t_.facts.push_back(f);
    return ids_[name] = t_.numFacts() - 1;
  }
  task::Literal lit(const std::string& name) {
    if (!name.empty() && name[0] == '!') return {fact(name.substr(1)), true};
    return {fact(name), false};
  }
  std::vector<task::Literal> lits(const std::vector<std::string>& names) {
    std::vector<task::Literal> out;
    for (const auto& n : names) out.push_back(lit(n));
    return out;
  }
  /// `effects`: "x" adds x, "-x" deletes x.
  task::OperatorId op(const std::string& name, const std::vector<std::string>& pre,
                      const std::vector<std::string>& effects, double cost = 1) {
    task::Operator o;
    o.name = name;
    o.precondition = lits(pre);
    o.cost = cost;
    for (const auto& e : effects) o.effects.push_back(effect({}, e));
    t_.operators.push_back(o);
    if (cost != 1) t_.hasActionCosts = true;
    return t_.numOperators() - 1;
  }
  task::Effect effect(const std::vector<std::string>& condition, const std::string& e) {
    task::Effect eff;
    eff.condition = lits(condition);
    eff.del = !e.empty() && e[0] == '-';
    eff.fact = fact(eff.del ? e.substr(1) : e);
    return eff;
  }
  void conditional(task::OperatorId op, const std::vector<std::string>& condition,
                   const std::string& e) {
    t_.operators[op].effects.push_back(effect(condition, e));
  }
  void axiom(const std::string& head, const std::vector<std::string>& body, int stratum) {
    task::Axiom a;
    a.head = fact(head, true);
    t_.facts[a.head].derived = true;
    a.body = lits(body);
    a.stratum = stratum;
    t_.axioms.push_back(a);
  }
  void init(const std::vector<std::string>& names) {
    for (const auto& n : names) t_.init.push_back(fact(n));
  }
  void goal(const std::vector<std::string>& names) { t_.goal = lits(names); }
  task::GroundTask& task() { return t_; }
  task::FactId id(const std::string& name) const { return ids_.at(name); }

 private:
  task::GroundTask t_;
  std::map<std::string, task::FactId> ids_;
};

inline bool holdsIn(const std::set<task::FactId>& s, const task::Literal& l) {
  return (s.count(l.fact) != 0) != l.negated;
}

inline std::set<task::FactId> closeAxioms(const task::GroundTask& t, std::set<task::FactId> s) {
  for (auto it = s.begin(); it != s.end();)
    it = t.facts[*it].derived ? s.erase(it) : std::next(it);
  int maxStratum = 0;
  for (const auto& a : t.axioms) maxStratum = std::max(maxStratum, a.stratum);
  for (int k = 0; k <= maxStratum; ++k)
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& a : t.axioms) {
        if (a.stratum != k || s.count(a.head)) continue;
        bool ok = true;
        for (const auto& l : a.body) ok = ok && holdsIn(s, l);
        if (ok) changed = s.insert(a.head).second || changed;
      }
    }
  return s;
}

/// Replays `plan`; returns its cost, or throws std::runtime_error naming the failing step.
inline double replay(const task::GroundTask& t, const std::vector<task::OperatorId>& plan) {
  std::set<task::FactId> s(t.init.begin(), t.init.end());
  s = closeAxioms(t, s);
  double cost = 0;
  for (size_t i = 0; i < plan.size(); ++i) {
    const auto& o = t.operators.at(plan[i]);
    for (const auto& l : o.precondition)
      if (!holdsIn(s, l))
        throw std::runtime_error("step " + std::to_string(i + 1) + " " + o.str() +
                                 ": precondition fails");
    std::set<task::FactId> adds, dels;
    for (const auto& e : o.effects) {
      bool ok = true;
      for (const auto& l : e.condition) ok = ok && holdsIn(s, l);
      if (ok) (e.del ? dels : adds).insert(e.fact);
    }
    for (auto f : dels) s.erase(f);
    for (auto f : adds) s.insert(f);
    s = closeAxioms(t, s);
    cost += o.cost;
  }
  for (const auto& l : t.goal)
    if (!holdsIn(s, l)) throw std::runtime_error("goal not reached");
  return cost;
}

}  // namespace corvid::planners::testing
