#include "planners/search/search_engine.hpp"

namespace corvid::planners {

SearchOutcome anytimeSearch(SearchContext& ctx, Heuristic& first, Heuristic& improve,
                            bool preferred,
                            const std::function<void(const SearchOutcome&)>& onPlan) {
  LazyOptions lazy;
  lazy.preferred = preferred;
  SearchOutcome best = lazySearch(ctx, first, lazy);
  if (best.status != PlanStatus::kSolved) return best;
  onPlan(best);
  const double weights[] = {5, 3, 2, 1};
  size_t phase = 0;
  for (;;) {
    EagerOptions eager;
    eager.weight = weights[phase];
    eager.preferred = preferred;
    eager.boost = 1000;
    eager.reopenClosed = true;
    eager.pruneWithH = improve.admissible();
    ctx.bound = best.cost;
    SearchOutcome next = eagerSearch(ctx, improve, eager);
    if (next.status == PlanStatus::kSolved) {
      best = next;
      onPlan(best);
      if (phase + 1 < sizeof(weights) / sizeof(weights[0])) ++phase;
      continue;
    }
    ctx.bound = kInfiniteCost;
    if (next.status == PlanStatus::kIncomplete)
      best.message = "search space exhausted under the cost bound: the last plan is optimal";
    else
      best.message = std::string("stopped improving: ") + planStatusName(next.status);
    return best;
  }
}

}  // namespace corvid::planners
