#include "planners/heuristics/lmcut_heuristic.hpp"

#include <algorithm>
#include <functional>

namespace corvid::planners {

LmCutHeuristic::LmCutHeuristic(const SearchTask& task) : task_(task) {
  RelaxedTask r = buildRelaxedTask(task, CostType::kNormal, /*splitConditional=*/false);
  const int n = r.numFacts;
  initFact_ = n;
  goalFact_ = n + 1;
  for (auto& ro : r.ops) {
    Op op;
    op.pre.assign(ro.pre.begin(), ro.pre.end());
    if (op.pre.empty()) op.pre.push_back(initFact_);
    op.add.assign(ro.add.begin(), ro.add.end());
    op.baseCost = ro.cost;
    ops_.push_back(std::move(op));
  }
  Op goal;
  goal.pre.assign(r.goal.begin(), r.goal.end());
  if (goal.pre.empty()) goal.pre.push_back(initFact_);
  goal.add.push_back(goalFact_);
  ops_.push_back(std::move(goal));
  preOf_.assign(n + 2, {});
  achievers_.assign(n + 2, {});
  for (size_t i = 0; i < ops_.size(); ++i) {
    for (std::int32_t p : ops_[i].pre) preOf_[p].push_back(static_cast<std::int32_t>(i));
    for (std::int32_t e : ops_[i].add) achievers_[e].push_back(static_cast<std::int32_t>(i));
  }
  cost_.assign(n + 2, kInfiniteCost);
  status_.assign(n + 2, kUnmarked);
  if (task.hasConditionalEffects())
    hmax_ = std::make_unique<RelaxationHeuristic>(task, RelaxationHeuristic::Kind::kMax,
                                                  CostType::kNormal);
}

void LmCutHeuristic::push(Cost c, std::int32_t f) {
  heap_.emplace_back(c, f);
  std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
}

void LmCutHeuristic::relax(std::int32_t f, Cost v) {
  if (v < cost_[f]) {
    cost_[f] = v;
    push(v, f);
  }
}

void LmCutHeuristic::computeHmax(const Word* s) {
  std::fill(cost_.begin(), cost_.end(), kInfiniteCost);
  for (auto& op : ops_) {
    op.cost = op.baseCost;
    op.unsatisfied = static_cast<std::int32_t>(op.pre.size());
    op.supporter = -1;
  }
  heap_.clear();
  stateFacts_.clear();
  stateFacts_.push_back(initFact_);
  for (int w = 0; w < task_.numWords(); ++w) {
    Word bits = s[w];
    while (bits) {
      stateFacts_.push_back(w * 64 + __builtin_ctzll(bits));
      bits &= bits - 1;
    }
  }
  for (std::int32_t f : stateFacts_) relax(f, 0);
  while (!heap_.empty()) {
    auto [c, f] = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
    if (c > cost_[f]) continue;
    for (std::int32_t o : preOf_[f]) {
      Op& op = ops_[o];
      if (--op.unsatisfied == 0) {
        op.supporter = f;
        for (std::int32_t e : op.add) relax(e, c + op.cost);
      }
    }
  }
}

void LmCutHeuristic::updateHmax(const std::vector<std::int32_t>& cut) {
  heap_.clear();
  for (std::int32_t o : cut) {
    const Op& op = ops_[o];
    Cost v = cost_[op.supporter] + op.cost;
    for (std::int32_t e : op.add) relax(e, v);
  }
  while (!heap_.empty()) {
    auto [c, f] = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    heap_.pop_back();
    if (c > cost_[f]) continue;
    for (std::int32_t o : preOf_[f]) {
      Op& op = ops_[o];
      if (op.supporter != f) continue;
      std::int32_t best = op.pre.front();
      for (std::int32_t p : op.pre)
        if (cost_[p] > cost_[best]) best = p;
      op.supporter = best;
      Cost v = cost_[best] + op.cost;
      for (std::int32_t e : op.add) relax(e, v);
    }
  }
}

Cost LmCutHeuristic::evaluate(const Word* s, std::vector<task::OperatorId>*) {
  computeHmax(s);
  if (cost_[goalFact_] >= kInfiniteCost) return kDeadEnd;
  Cost h = 0;
  while (cost_[goalFact_] > 0) {
    std::fill(status_.begin(), status_.end(), kUnmarked);
    stack_.clear();
    status_[goalFact_] = kGoalZone;
    stack_.push_back(goalFact_);
    while (!stack_.empty()) {
      std::int32_t f = stack_.back();
      stack_.pop_back();
      for (std::int32_t o : achievers_[f]) {
        const Op& op = ops_[o];
        if (op.cost != 0 || op.supporter < 0 || status_[op.supporter] == kGoalZone) continue;
        status_[op.supporter] = kGoalZone;
        stack_.push_back(op.supporter);
      }
    }
    cut_.clear();
    stack_.clear();
    for (std::int32_t f : stateFacts_) {
      status_[f] = kBeforeGoal;
      stack_.push_back(f);
    }
    while (!stack_.empty()) {
      std::int32_t f = stack_.back();
      stack_.pop_back();
      for (std::int32_t o : preOf_[f]) {
        const Op& op = ops_[o];
        if (op.supporter != f) continue;
        bool intoGoalZone = false;
        for (std::int32_t e : op.add)
          if (status_[e] == kGoalZone) {
            intoGoalZone = true;
            break;
          }
        if (intoGoalZone) {
          cut_.push_back(o);
          continue;
        }
        for (std::int32_t e : op.add)
          if (status_[e] == kUnmarked) {
            status_[e] = kBeforeGoal;
            stack_.push_back(e);
          }
      }
    }
    Cost m = kInfiniteCost;
    for (std::int32_t o : cut_) m = std::min(m, ops_[o].cost);
    if (cut_.empty() || m <= 0 || m >= kInfiniteCost) break;  // cannot happen for valid h_max
    h += m;
    for (std::int32_t o : cut_) ops_[o].cost -= m;
    updateHmax(cut_);
  }
  if (hmax_) h = std::max(h, hmax_->evaluate(s, nullptr));
  return h;
}

}  // namespace corvid::planners
