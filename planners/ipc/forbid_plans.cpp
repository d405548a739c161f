#include "planners/ipc/forbid_plans.hpp"

#include <map>

namespace corvid::external {
namespace {

struct Trie {
  struct Node {
    std::map<task::OperatorId, int> children;
    bool planEnd = false;  // a forbidden plan ends here
    bool dead = false;     // a forbidden prefix ends here
  };
  std::vector<Node> nodes{Node{}};
  void insert(const std::vector<task::OperatorId>& seq, bool prefix) {
    int v = 0;
    for (auto op : seq) {
      if (nodes[v].dead) return;
      auto it = nodes[v].children.find(op);
      if (it == nodes[v].children.end()) {
        nodes.push_back(Node{});
        it = nodes[v].children.emplace(op, static_cast<int>(nodes.size()) - 1).first;
      }
      v = it->second;
    }
    if (prefix)
      nodes[v].dead = true;
    else
      nodes[v].planEnd = true;
  }
};

}  // namespace

ForbidResult forbidPlans(const task::GroundTask& original,
                         const std::vector<std::vector<task::OperatorId>>& plans,
                         const std::vector<std::vector<task::OperatorId>>& prefixes) {
  Trie trie;
  for (const auto& p : prefixes) trie.insert(p, true);
  for (const auto& p : plans) trie.insert(p, false);

  ForbidResult r;
  task::GroundTask& t = r.task;
  t.domainName = original.domainName;
  t.problemName = original.problemName;
  t.facts = original.facts;
  t.axioms = original.axioms;
  t.init = original.init;
  t.goal = original.goal;
  t.hasActionCosts = original.hasActionCosts;
  t.goalRelaxedReachable = original.goalRelaxedReachable;
  auto newFact = [&](const std::string& name, int arg) {
    task::Fact f;
    f.predicate = name;
    f.args = {std::to_string(arg)};
    t.facts.push_back(f);
    return static_cast<task::FactId>(t.facts.size() - 1);
  };
  const int n = static_cast<int>(trie.nodes.size());
  std::vector<task::FactId> at(n);
  for (int v = 0; v < n; ++v) at[v] = newFact("corvid-at-node", v);
  const task::FactId diverged = newFact("corvid-diverged", 0);
  const task::FactId ok = newFact("corvid-ok", 0);
  const bool rootDead = trie.nodes[0].dead;
  t.init.push_back(at[0]);
  if (!trie.nodes[0].planEnd) t.init.push_back(ok);
  t.goal.push_back({ok, false});

  // Nodes with an edge labelled by each operator.
  std::map<task::OperatorId, std::vector<int>> nodesWithEdge;
  for (int v = 0; v < n; ++v)
    for (const auto& [op, child] : trie.nodes[v].children) nodesWithEdge[op].push_back(v);

  auto add = [&](task::Operator o, task::OperatorId from) {
    o.name = "o" + std::to_string(t.operators.size());
    o.args.clear();
    t.operators.push_back(std::move(o));
    r.origin.push_back(from);
  };
  for (task::OperatorId id = 0; id < original.numOperators(); ++id) {
    const task::Operator& o = original.operators[id];
    task::Operator free = o;
    free.precondition.push_back({diverged, false});
    add(free, id);
    if (rootDead) continue;  // everything is forbidden: nothing follows the trie
    task::Operator div = o;
    div.precondition.push_back({diverged, true});
    for (int v : nodesWithEdge[id]) div.precondition.push_back({at[v], true});
    div.effects.push_back({{}, diverged, false});
    div.effects.push_back({{}, ok, false});
    add(div, id);
    for (int v : nodesWithEdge[id]) {
      int c = trie.nodes[v].children.at(id);
      if (trie.nodes[c].dead) continue;
      task::Operator follow = o;
      follow.precondition.push_back({diverged, true});
      follow.precondition.push_back({at[v], false});
      follow.effects.push_back({{}, at[v], true});
      follow.effects.push_back({{}, at[c], false});
      if (trie.nodes[c].planEnd)
        follow.effects.push_back({{}, ok, true});
      else if (trie.nodes[v].planEnd)
        follow.effects.push_back({{}, ok, false});
      add(follow, id);
    }
  }
  if (rootDead) t.goal.push_back({diverged, false});  // unreachable: nothing adds it
  return r;
}

}  // namespace corvid::external
