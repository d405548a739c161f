#pragma once
/// @file
/// All active collision pairs of a configuration whose signed distance is at most a
/// threshold (broad phase, then exact distances): contacts and penetrations.

#include <vector>

#include "collision/signed_distance.hpp"

namespace corvid::collision {

struct PairDistance {
  int a = -1, b = -1;  ///< frame indices, a < b
  DistanceResult result;
};

/// Pairs with signed distance <= threshold (metres), sorted by distance (deepest first).
std::vector<PairDistance> pairsWithin(const geometry::SceneState& s, double threshold);

}  // namespace corvid::collision
