#include "planners/heuristics/relaxation_heuristic.hpp"

#include <algorithm>
#include <functional>

namespace corvid::planners {

RelaxationHeuristic::RelaxationHeuristic(const SearchTask& task, Kind kind, CostType costType)
    : task_(task),
      kind_(kind),
      costType_(costType),
      relaxed_(buildRelaxedTask(task, costType, /*splitConditional=*/true)) {
  const int n = relaxed_.numFacts;
  isGoal_.assign(n, 0);
  for (task::FactId g : relaxed_.goal) isGoal_[g] = 1;
  cost_.assign(n, kInfiniteCost);
  supporter_.assign(n, -1);
  unsatisfied_.assign(relaxed_.ops.size(), 0);
  value_.assign(relaxed_.ops.size(), 0);
  factMark_.assign(n, 0);
  opMark_.assign(std::max<size_t>(relaxed_.ops.size(), task.numOperators()), 0);
}

void RelaxationHeuristic::push(Cost c, task::FactId f) {
  heap_.emplace_back(c, f);
  std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
}

void RelaxationHeuristic::fire(std::int32_t op, Cost value) {
  for (task::FactId e : relaxed_.ops[op].add)
    if (value < cost_[e]) {
      cost_[e] = value;
      supporter_[e] = op;
      push(value, e);
    }
}

Cost RelaxationHeuristic::evaluate(const Word* s, std::vector<task::OperatorId>* preferred) {
  std::fill(cost_.begin(), cost_.end(), kInfiniteCost);
  const auto& ops = relaxed_.ops;
  for (size_t i = 0; i < ops.size(); ++i) {
    unsatisfied_[i] = static_cast<std::int32_t>(ops[i].pre.size());
    value_[i] = 0;
  }
  heap_.clear();
  int goalsLeft = static_cast<int>(relaxed_.goal.size());
  for (int w = 0; w < task_.numWords(); ++w) {
    Word bits = s[w];
    while (bits) {
      int f = w * 64 + __builtin_ctzll(bits);
      bits &= bits - 1;
      cost_[f] = 0;
      supporter_[f] = -1;
      push(0, f);
    }
  }
  for (std::int32_t op : relaxed_.noPre) fire(op, ops[op].cost);
  const bool additive = kind_ != Kind::kMax;
  while (!heap_.empty() && goalsLeft > 0) {
    auto [c, f] = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
    if (c > cost_[f]) continue;
    if (isGoal_[f] && --goalsLeft == 0) break;
    for (std::int32_t op : relaxed_.preOf[f]) {
      value_[op] = additive ? value_[op] + c : std::max(value_[op], c);
      if (--unsatisfied_[op] == 0) fire(op, value_[op] + ops[op].cost);
    }
  }
  if (goalsLeft > 0) return kDeadEnd;

  Cost h = 0;
  if (kind_ == Kind::kMax) {
    for (task::FactId g : relaxed_.goal) h = std::max(h, cost_[g]);
    return h;
  }
  if (kind_ == Kind::kAdd) {
    for (task::FactId g : relaxed_.goal) h = std::min(kInfiniteCost, h + cost_[g]);
    return h;
  }
  ++generation_;
  stack_.clear();
  for (task::FactId g : relaxed_.goal) {
    if (factMark_[g] == generation_) continue;
    factMark_[g] = generation_;
    stack_.push_back(g);
  }
  while (!stack_.empty()) {
    task::FactId f = stack_.back();
    stack_.pop_back();
    std::int32_t op = supporter_[f];
    if (op < 0 || cost_[f] == 0) continue;
    const auto& r = ops[op];
    if (r.origin >= 0 && opMark_[r.origin] != generation_) {
      opMark_[r.origin] = generation_;
      h += r.cost;
      if (preferred) {
        bool applicableHere = true;
        for (task::FactId p : r.pre)
          if (cost_[p] != 0) {
            applicableHere = false;
            break;
          }
        if (applicableHere) preferred->push_back(r.origin);
      }
    }
    for (task::FactId p : r.pre)
      if (factMark_[p] != generation_) {
        factMark_[p] = generation_;
        stack_.push_back(p);
      }
  }
  return h;
}

}  // namespace corvid::planners
