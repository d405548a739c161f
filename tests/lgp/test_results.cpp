// Result files: the IPC plan text, summary.json contents, solution folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "common/diagnostics.hpp"
#include "lgp/results.hpp"

namespace corvid::lgp {
namespace {

pathopt::Skeleton skeleton() {
  pathopt::Skeleton s;
  s.steps.push_back({"grasp", {"gripperR", "stick"}, {}});
  s.steps.push_back({"hitSlide", {"stickTip", "redBall", "table"}, {}});
  return s;
}

SearchResult result() {
  SearchResult r;
  r.status = SearchStatus::kSolutions;
  BoundRecord rec;
  rec.node = 3;
  rec.skeleton = skeletonText(skeleton());
  rec.level = 3;
  rec.feasible = true;
  rec.cost = 2.5;
  rec.seconds = 0.7;
  rec.time = 1.25;
  rec.status = "converged";
  r.records.push_back(rec);
  Solution a;
  a.node = 3;
  a.time = 1.25;
  a.cost = 2.5;
  a.skeleton = skeleton();
  auto traj = std::make_shared<Trajectory>();
  traj->slices = 1;
  traj->frames.push_back({"redBall", "sphere", {0.06}, 0.03, 0.1, {1, 0, 0}, "object",
                          {{0.1, 0.2, 0.3, 1, 0, 0, 0}}, {"stable:table"}});
  a.trajectory = traj;
  Solution b = a;
  b.time = 2.0;
  b.cost = 1.5;
  r.solutions = {a, b};
  r.stats.bounds[2] = 1;
  return r;
}

TEST(Results, PlanTextIsIpcFormat) {
  EXPECT_EQ(planText(skeleton(), 2.5),
            "(grasp gripperR stick)\n(hitSlide stickTip redBall table)\n; cost = 2.5 (general cost)\n");
}

TEST(Results, SummaryHoldsEvaluationsSolutionsAndRanking) {
  SummaryInfo info;
  info.settings = {{"seed", "4"}, {"threads", "2"}};
  info.goal = {"(held redBall)"};
  auto j = nlohmann::json::parse(summaryJson(result(), info, true));
  EXPECT_EQ(j["format"], "corvid-lgp-summary/1");
  EXPECT_EQ(j["status"], "solutions");
  EXPECT_EQ(j["settings"]["seed"], "4");
  ASSERT_EQ(j["evaluations"].size(), 1u);
  EXPECT_EQ(j["evaluations"][0]["level"], 3);
  EXPECT_EQ(j["evaluations"][0]["skeleton"], "(grasp gripperR stick) (hitSlide stickTip redBall table)");
  ASSERT_EQ(j["solutions"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["solutions"][0]["time"].get<double>(), 1.25);
  EXPECT_EQ(j["solutions"][1]["skeleton"][1]["action"], "hitSlide");
  EXPECT_EQ(j["ranking"], nlohmann::json({2, 1}));
  EXPECT_FALSE(j["evaluations"][0].contains("traces"));
}

TEST(Results, TracedEvaluationsCarryTheirTraces) {
  SearchResult r = result();
  r.records[0].traces = {{{1.0, 0.5, 0.0}, {3.0, 2.0, 2.5}}, {{0.25}, {7.0}}};
  auto j = nlohmann::json::parse(summaryJson(r, SummaryInfo{}, true));
  const auto& t = j["evaluations"][0]["traces"];
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0]["violation"], nlohmann::json({1.0, 0.5, 0.0}));
  EXPECT_EQ(t[0]["objective"], nlohmann::json({3.0, 2.0, 2.5}));
  EXPECT_EQ(t[1]["violation"], nlohmann::json({0.25}));
}

TEST(Results, SolutionFolderHasPlanAndTrajectory) {
  auto dir = std::filesystem::temp_directory_path() / "corvid-test-results";
  std::filesystem::remove_all(dir);
  SearchResult r = result();
  writeSolution(dir.string(), r, 1);
  writeSummary(dir.string(), r, SummaryInfo{}, false);
  EXPECT_EQ(readFile((dir / "solution-2" / "plan.txt").string()), planText(skeleton(), 1.5));
  Trajectory t = parseTrajectory(readFile((dir / "solution-2" / "trajectory.json").string()), "t");
  EXPECT_EQ(t.frames[0].modes[0], "stable:table");
  auto j = nlohmann::json::parse(readFile((dir / "summary.json").string()));
  EXPECT_EQ(j["status"], "running");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 3u) << "no temporary files left behind";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace corvid::lgp
