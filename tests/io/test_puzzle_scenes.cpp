// The six rss18 puzzle scenes load, contain what rss18.md lists, and are free of penetration
// at the initial configuration (resting contacts only).

#include <gtest/gtest.h>

#include "collision/pair_distances.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"

namespace corvid::io {
namespace {

struct Puzzle {
  int number;
  std::vector<std::string> objects;
  int restingContacts;
};

class PuzzleScenes : public ::testing::TestWithParam<Puzzle> {};

TEST_P(PuzzleScenes, LoadsWithoutPenetration) {
  const Puzzle& p = GetParam();
  const std::string path = std::string(CORVID_SOURCE_DIR) + "/problems/rss18/p" +
                           std::to_string(p.number) + "/scene.yaml";
  geometry::Scene sc = loadScene(path);
  EXPECT_EQ(sc.numQ(), 14);
  EXPECT_GE(sc.find("gripperR"), 0);
  EXPECT_GE(sc.find("gripperL"), 0);
  for (const auto& o : p.objects) {
    const int f = sc.find(o);
    ASSERT_GE(f, 0) << o;
    if (sc.frame(f).hasRole(geometry::kRoleObject)) {
      EXPECT_GT(sc.frame(f).mass, 0) << o;
    }
  }
  geometry::SceneState st(sc);
  auto pairs = collision::pairsWithin(st, 1e-4);
  int resting = 0;
  for (const auto& c : pairs) {
    EXPECT_GT(c.result.distance, -1e-9) << sc.frame(c.a).name << " / " << sc.frame(c.b).name;
    // Resting contact: the lower body supports the upper one along z.
    EXPECT_GT(std::abs(c.result.normal.z()), 1 - 1e-9);
    ++resting;
  }
  EXPECT_EQ(resting, p.restingContacts);
}

INSTANTIATE_TEST_SUITE_P(
    Rss18, PuzzleScenes,
    ::testing::Values(Puzzle{1, {"table", "redBall", "stick", "stickTip"}, 3},
                      Puzzle{2, {"table", "redBall", "stick", "paper"}, 3},
                      Puzzle{3, {"table", "redBall", "stick1", "wall1", "wall1ledge"}, 4},
                      Puzzle{4, {"table", "blueBall", "stick", "bucket"}, 2},
                      Puzzle{5, {"table", "blueBall", "box", "bucket"}, 2},
                      Puzzle{
                          6, {"table", "redBall", "stick", "stickTip", "stick2", "stickTip2"}, 5}),
    [](const ::testing::TestParamInfo<Puzzle>& i) { return "p" + std::to_string(i.param.number); });

}  // namespace
}  // namespace corvid::io
