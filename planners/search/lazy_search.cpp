#include <algorithm>
#include <random>

#include "planners/search/open_list.hpp"
#include "planners/search/search_engine.hpp"
#include "planners/search/search_space.hpp"
#include "planners/search/state_registry.hpp"

namespace corvid::planners {

namespace {

struct Edge {
  StateId parent;
  task::OperatorId op;
};

}  // namespace

SearchOutcome lazySearch(SearchContext& ctx, Heuristic& h, const LazyOptions& opt) {
  const SearchTask& task = ctx.task;
  StateRegistry registry(task.numWords());
  SearchSpace space;
  OpenList<Edge> open[2];
  Alternation alternation;
  std::mt19937 rng(opt.seed);
  std::vector<Word> buffer(task.numWords()), current(task.numWords());
  std::vector<task::OperatorId> applicable, preferredOps;
  std::vector<char> isPreferred(task.numOperators(), 0);
  const bool usePreferred = opt.preferred && h.providesPreferred();
  SearchOutcome out;
  Cost bestH = kInfiniteCost;

  task.initialState(buffer.data());
  StateId id = registry.insert(buffer.data()).first;
  space[id].g = 0;
  bool first = true;
  for (;;) {
    if (!first) {
      if (ctx.termination.reached(ctx.stats.expanded)) {
        out.status = ctx.termination.why();
        return out;
      }
      int q = alternation.choose(open[0].empty(), !usePreferred || open[1].empty());
      if (q < 0) break;
      Edge e = open[q].pop();
      const Cost g2 = space[e.parent].g + task.cost(e.op);
      if (g2 >= ctx.bound) continue;
      task.apply(registry.state(e.parent), e.op, buffer.data());
      auto [sid, isNew] = registry.insert(buffer.data());
      if (!isNew) continue;
      id = sid;
      SearchNode& n = space[id];
      n.g = g2;
      n.parent = e.parent;
      n.op = e.op;
    }
    first = false;
    std::copy(buffer.begin(), buffer.end(), current.begin());
    SearchNode& node = space[id];
    ++ctx.stats.evaluated;
    preferredOps.clear();
    node.h = h.evaluate(current.data(), usePreferred ? &preferredOps : nullptr);
    if (node.h >= Heuristic::kDeadEnd) {
      node.status = SearchNode::kDeadEnd;
      continue;
    }
    node.status = SearchNode::kClosed;
    if (task.isGoal(current.data())) {
      out.status = PlanStatus::kSolved;
      out.plan = space.trace(id);
      out.cost = node.g;
      return out;
    }
    if (node.h < bestH) {
      if (bestH < kInfiniteCost && usePreferred) alternation.boostPreferred(opt.boost);
      bestH = node.h;
    }
    ++ctx.stats.expanded;
    applicable.clear();
    ctx.successors.applicable(current.data(), applicable);
    if (opt.randomizeSuccessors) std::shuffle(applicable.begin(), applicable.end(), rng);
    for (task::OperatorId o : preferredOps) isPreferred[o] = 1;
    if (opt.preferredFirst && usePreferred)
      std::stable_partition(applicable.begin(), applicable.end(),
                            [&](task::OperatorId o) { return isPreferred[o] != 0; });
    const Cost hv = node.h;
    for (task::OperatorId o : applicable) {
      ++ctx.stats.generated;
      open[0].push(hv, 0, Edge{id, o});
      if (usePreferred && isPreferred[o]) open[1].push(hv, 0, Edge{id, o});
    }
    for (task::OperatorId o : preferredOps) isPreferred[o] = 0;
  }
  out.status = ctx.bound < kInfiniteCost ? PlanStatus::kIncomplete : PlanStatus::kUnsolvable;
  out.message = ctx.bound < kInfiniteCost ? "no plan cheaper than the bound"
                                          : "search space exhausted: no plan exists";
  return out;
}

}  // namespace corvid::planners
