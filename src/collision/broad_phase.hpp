#pragma once
/// @file
/// Broad phase: the pairs of frames whose inflated world bounding boxes overlap (sort and
/// sweep on x), restricted to the pairs Scene::collisionPairActive admits.

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "geometry/scene_state.hpp"

namespace corvid::collision {

/// Axis-aligned box.
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

/// World bounding box of a shape at pose X (exact for the sphere-swept core support).
Aabb worldAabb(const geometry::Shape& s, const geometry::Pose& X);

/// Per-thread broad phase over the frames with geometry of one scene. It holds the world
/// boxes of the last update (the state's collision objects).
class BroadPhase {
 public:
  explicit BroadPhase(const geometry::Scene& scene);

  /// Recomputes all world boxes from the state (which must be of the same scene).
  void update(const geometry::SceneState& s);
  /// Pairs (a < b) of active collision pairs whose boxes, each inflated by margin/2 on every
  /// side, overlap: every pair with signed distance <= margin is among them. Sorted.
  std::vector<std::pair<int, int>> candidatePairs(double margin) const;
  const Aabb& box(int frame) const;

 private:
  const geometry::Scene* scene_;
  std::vector<int> frames_;  ///< frames with geometry that collide
  std::vector<Aabb> boxes_;  ///< per scene frame (unused entries stay zero)
};

}  // namespace corvid::collision
