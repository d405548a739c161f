#include "planners/heuristics/relaxed_task.hpp"

#include <algorithm>

namespace corvid::planners {

Cost adjustedCost(const SearchTask& task, task::OperatorId op, CostType type) {
  switch (type) {
    case CostType::kNormal: return task.cost(op);
    case CostType::kOne: return 1;
    case CostType::kPlusOne: return task.cost(op) + 1;
  }
  return task.cost(op);
}

namespace {

std::vector<task::FactId> positives(const std::vector<task::Literal>& lits) {
  std::vector<task::FactId> out;
  for (const auto& l : lits)
    if (!l.negated) out.push_back(l.fact);
  return out;
}

void normalise(std::vector<task::FactId>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

RelaxedTask buildRelaxedTask(const SearchTask& st, CostType costType, bool splitConditional) {
  const auto& t = st.task();
  RelaxedTask r;
  r.numFacts = t.numFacts();
  for (int i = 0; i < t.numOperators(); ++i) {
    const auto& op = t.operators[i];
    RelaxedOperator base;
    base.pre = positives(op.precondition);
    normalise(base.pre);
    base.cost = adjustedCost(st, i, costType);
    base.origin = i;
    std::vector<RelaxedOperator> extra;
    for (const auto& e : op.effects) {
      if (e.del) continue;
      if (e.condition.empty() || !splitConditional) {
        base.add.push_back(e.fact);
        continue;
      }
      RelaxedOperator c = base;
      c.add = {e.fact};
      for (task::FactId f : positives(e.condition)) c.pre.push_back(f);
      normalise(c.pre);
      extra.push_back(std::move(c));
    }
    normalise(base.add);
    // An add already implied by the precondition changes nothing in the relaxation.
    auto dropImplied = [](RelaxedOperator& o) {
      std::vector<task::FactId> kept;
      for (task::FactId f : o.add)
        if (!std::binary_search(o.pre.begin(), o.pre.end(), f)) kept.push_back(f);
      o.add.swap(kept);
    };
    dropImplied(base);
    if (!base.add.empty()) r.ops.push_back(std::move(base));
    for (auto& c : extra) {
      dropImplied(c);
      if (!c.add.empty()) r.ops.push_back(std::move(c));
    }
  }
  for (const auto& ax : t.axioms) {
    RelaxedOperator a;
    a.pre = positives(ax.body);
    normalise(a.pre);
    a.add = {ax.head};
    a.cost = 0;
    a.origin = -1;
    if (!std::binary_search(a.pre.begin(), a.pre.end(), ax.head)) r.ops.push_back(std::move(a));
  }
  r.goal = positives(t.goal);
  normalise(r.goal);
  r.preOf.assign(r.numFacts, {});
  for (size_t i = 0; i < r.ops.size(); ++i) {
    if (r.ops[i].pre.empty()) r.noPre.push_back(static_cast<std::int32_t>(i));
    for (task::FactId f : r.ops[i].pre) r.preOf[f].push_back(static_cast<std::int32_t>(i));
  }
  return r;
}

}  // namespace corvid::planners
