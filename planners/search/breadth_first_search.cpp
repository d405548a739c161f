#include "planners/search/search_engine.hpp"
#include "planners/search/search_space.hpp"
#include "planners/search/state_registry.hpp"

namespace corvid::planners {

SearchOutcome breadthFirstSearch(SearchContext& ctx) {
  const SearchTask& task = ctx.task;
  StateRegistry registry(task.numWords());
  // Registry ids are handed out in generation order, which is FIFO order: the queue is
  // simply the next id to expand.
  std::vector<StateId> parent;
  std::vector<task::OperatorId> via;
  std::vector<Word> buffer(task.numWords()), current(task.numWords());
  std::vector<task::OperatorId> applicable;
  SearchOutcome out;
  auto finish = [&](StateId goal) {
    for (StateId s = goal; parent[s] >= 0; s = parent[s]) out.plan.push_back(via[s]);
    std::reverse(out.plan.begin(), out.plan.end());
    out.cost = 0;
    for (auto o : out.plan) out.cost += task.cost(o);
    out.status = PlanStatus::kSolved;
  };
  task.initialState(buffer.data());
  registry.insert(buffer.data());
  parent.push_back(-1);
  via.push_back(-1);
  ++ctx.stats.evaluated;
  if (task.isGoal(buffer.data())) {
    finish(0);
    return out;
  }
  for (StateId next = 0; next < registry.size(); ++next) {
    if (ctx.termination.reached(ctx.stats.expanded)) {
      out.status = ctx.termination.why();
      return out;
    }
    const Word* s = registry.state(next);
    std::copy(s, s + task.numWords(), current.begin());
    ++ctx.stats.expanded;
    applicable.clear();
    ctx.successors.applicable(current.data(), applicable);
    for (task::OperatorId o : applicable) {
      task.apply(current.data(), o, buffer.data());
      ++ctx.stats.generated;
      auto [id, isNew] = registry.insert(buffer.data());
      if (!isNew) continue;
      parent.push_back(next);
      via.push_back(o);
      ++ctx.stats.evaluated;
      if (task.isGoal(buffer.data())) {
        finish(id);
        return out;
      }
    }
  }
  out.status = PlanStatus::kUnsolvable;
  out.message = "search space exhausted: no plan exists";
  return out;
}

}  // namespace corvid::planners
