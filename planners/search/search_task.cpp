#include "planners/search/search_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace corvid::planners {

PackedLiteral packLiteral(const task::Literal& l) {
  PackedLiteral p;
  p.word = l.fact >> 6;
  p.mask = Word(1) << (l.fact & 63);
  p.negated = l.negated;
  return p;
}

namespace {

std::vector<std::pair<std::int32_t, Word>> toMasks(std::vector<task::FactId> facts) {
  std::sort(facts.begin(), facts.end());
  facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
  std::vector<std::pair<std::int32_t, Word>> masks;
  for (task::FactId f : facts) {
    std::int32_t w = f >> 6;
    Word m = Word(1) << (f & 63);
    if (!masks.empty() && masks.back().first == w)
      masks.back().second |= m;
    else
      masks.emplace_back(w, m);
  }
  return masks;
}

}  // namespace

SearchTask::SearchTask(const task::GroundTask& task) : task_(&task) {
  const int n = task.numFacts();
  numWords_ = std::max(1, (n + 63) / 64);
  auto checkFact = [n](task::FactId f) {
    if (f < 0 || f >= n) throw std::invalid_argument("ground task refers to fact " +
                                                     std::to_string(f) + " out of range");
  };

  bool integral = true;
  for (const auto& op : task.operators) {
    if (!(op.cost >= 0) || !std::isfinite(op.cost))
      throw std::invalid_argument("operator " + op.str() + " has a negative or invalid cost");
    if (op.cost != std::floor(op.cost)) integral = false;
  }
  costScale_ = integral ? 1.0 : 1000.0;
  costs_.reserve(task.operators.size());
  for (const auto& op : task.operators) {
    costs_.push_back(static_cast<Cost>(std::llround(op.cost * costScale_)));
    if (costs_.back() != costs_.front()) unitCost_ = false;
  }

  ops_.resize(task.operators.size());
  for (size_t i = 0; i < task.operators.size(); ++i) {
    const auto& op = task.operators[i];
    auto& c = ops_[i];
    for (const auto& l : op.precondition) {
      checkFact(l.fact);
      c.pre.push_back(packLiteral(l));
    }
    std::vector<task::FactId> adds, dels;
    for (const auto& e : op.effects) {
      checkFact(e.fact);
      if (e.condition.empty()) {
        (e.del ? dels : adds).push_back(e.fact);
      } else {
        hasConditional_ = true;
        CompiledOp::Conditional ce;
        for (const auto& l : e.condition) {
          checkFact(l.fact);
          ce.condition.push_back(packLiteral(l));
        }
        ce.fact = e.fact;
        ce.del = e.del;
        c.conditional.push_back(std::move(ce));
      }
    }
    c.addMasks = toMasks(adds);
    c.delMasks = toMasks(dels);
  }
  for (const auto& l : task.goal) {
    checkFact(l.fact);
    goal_.push_back(packLiteral(l));
  }

  initBasic_.assign(numWords_, 0);
  for (task::FactId f : task.init) {
    checkFact(f);
    if (!task.facts[f].derived) setFact(initBasic_.data(), f);
  }
  derivedMask_.assign(numWords_, 0);
  for (int f = 0; f < n; ++f)
    if (task.facts[f].derived) setFact(derivedMask_.data(), f);

  std::vector<int> stratumOf(n, -1);
  for (const auto& ax : task.axioms) {
    checkFact(ax.head);
    stratumOf[ax.head] = ax.stratum;
  }
  std::vector<int> order(task.axioms.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return task.axioms[a].stratum < task.axioms[b].stratum;
  });
  axiomTriggers_.assign(n, {});
  for (int idx : order) {
    const auto& ax = task.axioms[idx];
    CompiledAxiom c;
    c.head = ax.head;
    std::vector<task::Literal> body = ax.body;
    std::sort(body.begin(), body.end(), [](const task::Literal& a, const task::Literal& b) {
      return a.fact != b.fact ? a.fact < b.fact : a.negated < b.negated;
    });
    body.erase(std::unique(body.begin(), body.end()), body.end());
    const int id = static_cast<int>(axioms_.size());
    for (const auto& l : body) {
      checkFact(l.fact);
      if (!l.negated && task.facts[l.fact].derived && stratumOf[l.fact] == ax.stratum) {
        ++c.pending;
        axiomTriggers_[l.fact].push_back(id);
      } else {
        c.fixed.push_back(packLiteral(l));
      }
    }
    if (strata_.empty() || task.axioms[order[strata_.back().first]].stratum != ax.stratum)
      strata_.emplace_back(id, id);
    strata_.back().second = id + 1;
    axioms_.push_back(std::move(c));
  }
  counters_.resize(axioms_.size());
}

void SearchTask::evaluateAxioms(Word* s) const {
  if (axioms_.empty()) return;
  for (int w = 0; w < numWords_; ++w) s[w] &= ~derivedMask_[w];
  for (const auto& [begin, end] : strata_) {
    queue_.clear();
    for (int a = begin; a < end; ++a) {
      const auto& ax = axioms_[a];
      bool ok = true;
      for (const auto& l : ax.fixed)
        if (!holds(s, l)) {
          ok = false;
          break;
        }
      counters_[a] = ok ? ax.pending : -1;
      if (ok && ax.pending == 0 && !testFact(s, ax.head)) {
        setFact(s, ax.head);
        queue_.push_back(ax.head);
      }
    }
    while (!queue_.empty()) {
      task::FactId f = queue_.back();
      queue_.pop_back();
      for (std::int32_t a : axiomTriggers_[f]) {
        if (counters_[a] <= 0) continue;
        if (--counters_[a] == 0 && !testFact(s, axioms_[a].head)) {
          setFact(s, axioms_[a].head);
          queue_.push_back(axioms_[a].head);
        }
      }
    }
  }
}

void SearchTask::initialState(Word* out) const {
  std::copy(initBasic_.begin(), initBasic_.end(), out);
  evaluateAxioms(out);
}

bool SearchTask::applicable(const Word* s, task::OperatorId op) const {
  for (const auto& l : ops_[op].pre)
    if (!holds(s, l)) return false;
  return true;
}

void SearchTask::apply(const Word* s, task::OperatorId op, Word* out) const {
  const auto& c = ops_[op];
  std::copy(s, s + numWords_, out);
  if (!c.conditional.empty()) {
    fired_.clear();
    for (const auto& ce : c.conditional) {
      bool ok = true;
      for (const auto& l : ce.condition)
        if (!holds(s, l)) {
          ok = false;
          break;
        }
      if (ok) fired_.emplace_back(ce.fact, ce.del);
    }
    for (const auto& [f, del] : fired_)
      if (del) clearFact(out, f);
  }
  for (const auto& [w, m] : c.delMasks) out[w] &= ~m;
  for (const auto& [w, m] : c.addMasks) out[w] |= m;
  if (!c.conditional.empty())
    for (const auto& [f, del] : fired_)
      if (!del) setFact(out, f);
  evaluateAxioms(out);
}

bool SearchTask::isGoal(const Word* s) const {
  for (const auto& l : goal_)
    if (!holds(s, l)) return false;
  return true;
}

}  // namespace corvid::planners
