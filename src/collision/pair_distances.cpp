#include "collision/pair_distances.hpp"

#include <algorithm>

#include "collision/broad_phase.hpp"

namespace corvid::collision {

std::vector<PairDistance> pairsWithin(const geometry::SceneState& s, double threshold) {
  BroadPhase bp(s.scene());
  bp.update(s);
  std::vector<PairDistance> out;
  for (const auto& [a, b] : bp.candidatePairs(std::max(threshold, 0.0))) {
    DistanceResult r = frameDistance(s, a, b);
    if (r.distance <= threshold) out.push_back({a, b, r});
  }
  std::sort(out.begin(), out.end(), [](const PairDistance& x, const PairDistance& y) {
    return x.result.distance < y.result.distance;
  });
  return out;
}

}  // namespace corvid::collision
