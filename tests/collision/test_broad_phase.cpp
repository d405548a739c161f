// Broad phase: every pair within the margin is a candidate; filtered pairs never are.

#include <gtest/gtest.h>

#include <random>

#include "collision/broad_phase.hpp"
#include "collision/signed_distance.hpp"
#include "shapes_for_tests.hpp"

namespace corvid::collision {
namespace {

using geometry::Frame;
using geometry::Pose;

TEST(BroadPhase, CandidatesContainEveryPairWithinTheMargin) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::normal_distribution<double> n(0, 1);
  auto shapes = testing::allShapes();
  geometry::Scene sc;
  for (int k = 0; k < 60; ++k) {
    Frame f;
    f.name = "o" + std::to_string(k);
    f.origin = Pose(Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng)),
                    Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized());
    f.shape = shapes[static_cast<size_t>(k) % shapes.size()].second;
    // Every 7th frame is rigidly attached to the previous one: never a pair.
    if (k % 7 == 6) f.parent = k - 1;
    sc.addFrame(f);
  }
  geometry::SceneState st(sc);
  BroadPhase bp(sc);
  bp.update(st);
  for (double margin : {0.0, 0.05, 0.2}) {
    auto pairs = bp.candidatePairs(margin);
    int within = 0;
    for (int a = 0; a < sc.numFrames(); ++a)
      for (int b = a + 1; b < sc.numFrames(); ++b) {
        const bool listed = std::binary_search(pairs.begin(), pairs.end(), std::make_pair(a, b));
        if (!sc.collisionPairActive(a, b)) {
          EXPECT_FALSE(listed);
          continue;
        }
        if (frameDistance(st, a, b).distance <= margin) {
          ++within;
          EXPECT_TRUE(listed) << a << " " << b;
        }
      }
    EXPECT_GT(within, 5);
    EXPECT_LT(pairs.size(), 60u * 59u / 2u);  // it does prune
  }
}

TEST(BroadPhase, AabbOfRotatedSsBoxIsTight) {
  const auto box = geometry::Shape::ssBox(Eigen::Vector3d(0.4, 0.2, 0.1), 0.02);
  Pose X(Eigen::Vector3d(1, 2, 3),
         Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
  Aabb b = worldAabb(box, X);
  EXPECT_NEAR(b.lo.x(), 0.9, 1e-12);
  EXPECT_NEAR(b.hi.y(), 2.2, 1e-12);
  EXPECT_NEAR(b.hi.z(), 3.05, 1e-12);
}

}  // namespace
}  // namespace corvid::collision
