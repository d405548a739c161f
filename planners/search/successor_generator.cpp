#include "planners/search/successor_generator.hpp"

#include <algorithm>
#include <map>

namespace corvid::planners {

SuccessorGenerator::SuccessorGenerator(const task::GroundTask& task) {
  pre_.resize(task.operators.size());
  std::vector<task::OperatorId> all;
  for (size_t i = 0; i < task.operators.size(); ++i) {
    auto pre = task.operators[i].precondition;
    std::sort(pre.begin(), pre.end(), [](const task::Literal& a, const task::Literal& b) {
      return a.fact != b.fact ? a.fact < b.fact : a.negated < b.negated;
    });
    pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
    bool contradictory = false;
    for (size_t k = 1; k < pre.size(); ++k)
      if (pre[k].fact == pre[k - 1].fact) contradictory = true;
    if (contradictory) continue;
    pre_[i] = std::move(pre);
    all.push_back(static_cast<task::OperatorId>(i));
  }
  root_ = build(all, 0);
}

int SuccessorGenerator::build(std::vector<task::OperatorId>& ops, size_t depth) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.firstOp = static_cast<std::int32_t>(ops_.size());
  // fact -> (ops needing it true, ops needing it false) for the literal at `depth`.
  std::map<task::FactId, std::pair<std::vector<task::OperatorId>, std::vector<task::OperatorId>>>
      groups;
  for (task::OperatorId op : ops) {
    if (pre_[op].size() <= depth) {
      ops_.push_back(op);
      continue;
    }
    const auto& l = pre_[op][depth];
    (l.negated ? groups[l.fact].second : groups[l.fact].first).push_back(op);
  }
  node.numOps = static_cast<std::int32_t>(ops_.size()) - node.firstOp;
  std::vector<Branch> mine;
  for (auto& [fact, split] : groups) {
    Branch b;
    b.word = fact >> 6;
    b.mask = Word(1) << (fact & 63);
    if (!split.first.empty()) b.ifTrue = build(split.first, depth + 1);
    if (!split.second.empty()) b.ifFalse = build(split.second, depth + 1);
    mine.push_back(b);
  }
  node.firstBranch = static_cast<std::int32_t>(branches_.size());
  node.numBranches = static_cast<std::int32_t>(mine.size());
  branches_.insert(branches_.end(), mine.begin(), mine.end());
  nodes_[id] = node;
  return id;
}

void SuccessorGenerator::visit(int n, const Word* s, std::vector<task::OperatorId>& out) const {
  const Node& node = nodes_[n];
  out.insert(out.end(), ops_.begin() + node.firstOp, ops_.begin() + node.firstOp + node.numOps);
  const Branch* b = branches_.data() + node.firstBranch;
  const Branch* end = b + node.numBranches;
  for (; b != end; ++b) {
    int child = (s[b->word] & b->mask) ? b->ifTrue : b->ifFalse;
    if (child >= 0) visit(child, s, out);
  }
}

void SuccessorGenerator::applicable(const Word* s, std::vector<task::OperatorId>& out) const {
  if (root_ >= 0) visit(root_, s, out);
}

}  // namespace corvid::planners
