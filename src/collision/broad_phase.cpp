#include "collision/broad_phase.hpp"

#include <algorithm>

#include "collision/support.hpp"

namespace corvid::collision {

Aabb worldAabb(const geometry::Shape& s, const geometry::Pose& X) {
  PlacedCore c(s, X);
  Aabb box;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(k) = 1;
    box.hi(k) = c.support(e)(k) + s.radius;
    box.lo(k) = c.support(-e)(k) - s.radius;
  }
  return box;
}

BroadPhase::BroadPhase(const geometry::Scene& scene) : scene_(&scene) {
  for (int f = 0; f < scene.numFrames(); ++f)
    if (scene.frame(f).shape.hasGeometry() && scene.frame(f).collides) frames_.push_back(f);
  boxes_.resize(static_cast<size_t>(scene.numFrames()));
}

void BroadPhase::update(const geometry::SceneState& s) {
  for (int f : frames_)
    boxes_[static_cast<size_t>(f)] = worldAabb(scene_->frame(f).shape, s.pose(f));
}

const Aabb& BroadPhase::box(int frame) const { return boxes_.at(static_cast<size_t>(frame)); }

std::vector<std::pair<int, int>> BroadPhase::candidatePairs(double margin) const {
  std::vector<int> order = frames_;
  std::sort(order.begin(), order.end(), [&](int x, int y) {
    return boxes_[static_cast<size_t>(x)].lo.x() < boxes_[static_cast<size_t>(y)].lo.x();
  });
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < order.size(); ++i) {
    const Aabb& bi = boxes_[static_cast<size_t>(order[i])];
    for (size_t j = i + 1; j < order.size(); ++j) {
      const Aabb& bj = boxes_[static_cast<size_t>(order[j])];
      if (bj.lo.x() > bi.hi.x() + margin) break;
      if (bj.lo.y() > bi.hi.y() + margin || bi.lo.y() > bj.hi.y() + margin) continue;
      if (bj.lo.z() > bi.hi.z() + margin || bi.lo.z() > bj.hi.z() + margin) continue;
      if (!scene_->collisionPairActive(order[i], order[j])) continue;
      pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace corvid::collision
