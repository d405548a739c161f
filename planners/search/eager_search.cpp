#include <cmath>

#include "planners/search/open_list.hpp"
#include "planners/search/search_engine.hpp"
#include "planners/search/search_space.hpp"
#include "planners/search/state_registry.hpp"

namespace corvid::planners {

namespace {

struct Pending {
  StateId id;
  Cost g;
};

}  // namespace

SearchOutcome eagerSearch(SearchContext& ctx, Heuristic& h, const EagerOptions& opt) {
  const SearchTask& task = ctx.task;
  StateRegistry registry(task.numWords());
  SearchSpace space;
  OpenList<Pending> open[2];
  Alternation alternation;
  std::vector<Word> buffer(task.numWords()), current(task.numWords());
  std::vector<task::OperatorId> applicable, preferredOps;
  std::vector<char> isPreferred(task.numOperators(), 0);
  const bool usePreferred = opt.preferred && h.providesPreferred();
  SearchOutcome out;

  auto key = [&](Cost g, Cost hv) -> Cost {
    if (opt.greedy) return hv;
    if (opt.weight == 1) return g + hv;
    return g + static_cast<Cost>(std::llround(opt.weight * double(hv)));
  };
  auto insertOpen = [&](StateId id, const SearchNode& n, bool preferred) {
    Cost k = key(n.g, n.h);
    open[0].push(k, n.h, Pending{id, n.g});
    if (preferred) open[1].push(k, n.h, Pending{id, n.g});
  };

  task.initialState(buffer.data());
  StateId init = registry.insert(buffer.data()).first;
  {
    SearchNode& n = space[init];
    ++ctx.stats.evaluated;
    n.h = h.evaluate(buffer.data(), nullptr);
    n.g = 0;
    if (n.h >= Heuristic::kDeadEnd) {
      out.status = PlanStatus::kUnsolvable;
      out.message = "the initial state is a dead end (goal relaxed-unreachable)";
      return out;
    }
    n.status = SearchNode::kOpen;
    insertOpen(init, n, false);
  }
  Cost bestH = space[init].h;

  for (;;) {
    if (ctx.termination.reached(ctx.stats.expanded)) {
      out.status = ctx.termination.why();
      return out;
    }
    int q = alternation.choose(open[0].empty(), !usePreferred || open[1].empty());
    if (q < 0) break;
    Pending p = open[q].pop();
    SearchNode* node = &space[p.id];
    if (node->status != SearchNode::kOpen || p.g != node->g) continue;
    node->status = SearchNode::kClosed;
    const Word* s = registry.state(p.id);
    std::copy(s, s + task.numWords(), current.begin());
    if (task.isGoal(current.data())) {
      out.status = PlanStatus::kSolved;
      out.plan = space.trace(p.id);
      out.cost = node->g;
      return out;
    }
    ++ctx.stats.expanded;
    if (usePreferred && node->h < bestH) {
      bestH = node->h;
      alternation.boostPreferred(opt.boost);
    }
    const Cost g = node->g;
    applicable.clear();
    ctx.successors.applicable(current.data(), applicable);
    if (usePreferred) {
      preferredOps.clear();
      h.evaluate(current.data(), &preferredOps);
      for (task::OperatorId o : preferredOps) isPreferred[o] = 1;
    }
    for (task::OperatorId o : applicable) {
      const Cost g2 = g + task.cost(o);
      if (g2 >= ctx.bound) continue;
      task.apply(current.data(), o, buffer.data());
      ++ctx.stats.generated;
      auto [id, isNew] = registry.insert(buffer.data());
      SearchNode& succ = space[id];
      if (isNew) {
        // One expansion may evaluate thousands of successors: keep the limits honest.
        if (ctx.termination.reached(ctx.stats.expanded)) {
          out.status = ctx.termination.why();
          return out;
        }
        ++ctx.stats.evaluated;
        succ.h = h.evaluate(buffer.data(), nullptr);
        if (succ.h >= Heuristic::kDeadEnd) {
          succ.status = SearchNode::kDeadEnd;
          continue;
        }
        succ.g = g2;
        succ.parent = p.id;
        succ.op = o;
        succ.status = SearchNode::kOpen;  // open but not queued when pruned by the bound
        if (opt.pruneWithH && g2 + succ.h >= ctx.bound) continue;
        succ.status = SearchNode::kOpen;
        insertOpen(id, succ, usePreferred && isPreferred[o]);
      } else if (succ.status != SearchNode::kDeadEnd && g2 < succ.g) {
        if (succ.status == SearchNode::kClosed) {
          if (!opt.reopenClosed) continue;
          ++ctx.stats.reopened;
        }
        succ.g = g2;
        succ.parent = p.id;
        succ.op = o;
        if (opt.pruneWithH && g2 + succ.h >= ctx.bound) continue;
        succ.status = SearchNode::kOpen;
        insertOpen(id, succ, usePreferred && isPreferred[o]);
      }
    }
    if (usePreferred)
      for (task::OperatorId o : preferredOps) isPreferred[o] = 0;
  }
  out.status = ctx.bound < kInfiniteCost ? PlanStatus::kIncomplete : PlanStatus::kUnsolvable;
  out.message = ctx.bound < kInfiniteCost ? "no plan cheaper than the bound"
                                          : "search space exhausted: no plan exists";
  return out;
}

}  // namespace corvid::planners
