// Every search on every hand-built task: valid plans (replayed independently), optimal
// costs from the optimal configurations, unsolvability proved, limits respected,
// determinism.
#include <gtest/gtest.h>

#include "hand_tasks.hpp"
#include "planners/task_planner.hpp"

namespace corvid::planners {
namespace {

PlanResult run(const task::GroundTask& gt, const std::string& spec, Limits limits = {},
               unsigned seed = 0) {
  auto planner = makePlanner(spec, seed);
  PlanningInput in;
  in.task = &gt;
  return planner->solve(in, limits);
}

const char* kOptimal[] = {"astar(blind)", "astar(hmax)", "astar(lmcut)"};
const char* kSatisficing[] = {"wastar(ff,w=3)",           "eager-gbfs(ff)",
                              "eager-gbfs(hadd,preferred=true)", "lazy-gbfs(ff)",
                              "lazy-gbfs(hadd,preferred=false)", "bfs",
                              "anytime(ff)",              "lazy-gbfs(ff(cost=one))"};

TEST(Searches, OptimalConfigurationsFindOptimalPlans) {
  for (auto& ht : testing::handTasks())
    for (const char* spec : kOptimal) {
      PlanResult r = run(ht.task, spec);
      if (ht.optimalCost < 0) {
        EXPECT_EQ(r.status, PlanStatus::kUnsolvable) << ht.name << " " << spec;
        continue;
      }
      ASSERT_EQ(r.status, PlanStatus::kSolved) << ht.name << " " << spec << ": " << r.message;
      EXPECT_DOUBLE_EQ(testing::replay(ht.task, r.best()->steps), ht.optimalCost)
          << ht.name << " " << spec;
      EXPECT_DOUBLE_EQ(r.best()->cost, ht.optimalCost);
    }
}

TEST(Searches, SatisficingConfigurationsFindValidPlans) {
  for (auto& ht : testing::handTasks())
    for (const char* spec : kSatisficing) {
      PlanResult r = run(ht.task, spec);
      if (ht.optimalCost < 0) {
        EXPECT_EQ(r.status, PlanStatus::kUnsolvable) << ht.name << " " << spec;
        continue;
      }
      ASSERT_EQ(r.status, PlanStatus::kSolved) << ht.name << " " << spec << ": " << r.message;
      for (const auto& p : r.plans) {
        double c = testing::replay(ht.task, p.steps);
        EXPECT_DOUBLE_EQ(c, p.cost);
        EXPECT_GE(c, ht.optimalCost) << ht.name << " " << spec;
      }
    }
}

TEST(Searches, AnytimeImprovesToTheOptimumAndReportsEachPlan) {
  // Greedy search takes the cheap-looking o2 branch... whichever it takes, the anytime
  // phases must end at the optimum 4 (the space is exhausted under the bound).
  auto gt = testing::chainTask();
  std::vector<double> seen;
  auto planner = makePlanner("anytime(hadd,improve=hadd)");
  PlanningInput in;
  in.task = &gt;
  in.onPlan = [&](const Plan& p) { seen.push_back(p.cost); };
  PlanResult r = planner->solve(in, {});
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_DOUBLE_EQ(r.best()->cost, 4);
  ASSERT_EQ(seen.size(), r.plans.size());
  for (size_t i = 1; i < r.plans.size(); ++i) {
    EXPECT_LT(r.plans[i].cost, r.plans[i - 1].cost);
    EXPECT_GE(r.plans[i].foundAfterSeconds, r.plans[i - 1].foundAfterSeconds);
  }
  EXPECT_NE(r.message.find("optimal"), std::string::npos) << r.message;
}

TEST(Searches, GoalReachableInTheInitialState) {
  testing::TaskBuilder b;
  b.op("a", {"x"}, {"y"});
  b.init({"x"});
  b.goal({"x"});
  for (const char* spec : {"astar(lmcut)", "lazy-gbfs(ff)", "bfs", "eager-gbfs(ff)"}) {
    PlanResult r = run(b.task(), spec);
    ASSERT_EQ(r.status, PlanStatus::kSolved) << spec;
    EXPECT_TRUE(r.best()->steps.empty());
  }
}

TEST(Searches, GrounderProvenUnreachableGoalIsUnsolvable) {
  auto gt = testing::chainTask();
  gt.goalRelaxedReachable = false;
  EXPECT_EQ(run(gt, "lazy-gbfs(ff)").status, PlanStatus::kUnsolvable);
}

TEST(Limits, ExpansionLimitGivesTimeout) {
  auto gt = testing::bitsTask(14);
  Limits l;
  l.maxExpansions = 100;
  PlanResult r = run(gt, "astar(blind)", l);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.stats.expanded, 100);
  EXPECT_TRUE(r.plans.empty());
  r = run(gt, "bfs", l);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
}

TEST(Limits, TimeLimitGivesTimeout) {
  Limits l;
  l.timeSeconds = 0;
  PlanResult r = run(testing::bitsTask(14), "astar(blind)", l);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
}

TEST(Limits, MemoryLimitGivesOutOfMemory) {
  Limits l;
  l.memoryMiB = 1;  // below any process's resident size: hit at the first memory poll
  PlanResult r = run(testing::bitsTask(14), "astar(blind)", l);
  EXPECT_EQ(r.status, PlanStatus::kOutOfMemory);
  EXPECT_TRUE(r.plans.empty());
}

TEST(Limits, CancellationStopsTheSearch) {
  std::atomic<bool> cancel{true};
  Limits l;
  l.cancel = &cancel;
  EXPECT_EQ(run(testing::bitsTask(14), "astar(blind)", l).status, PlanStatus::kTimeout);
}

TEST(Determinism, SameSeedSamePlan) {
  auto gt = testing::bitsTask(8);
  for (const char* spec : {"lazy-gbfs(ff,randomize=true)", "lazy-gbfs(ff)", "astar(lmcut)"}) {
    auto a = run(gt, spec, {}, 7), b = run(gt, spec, {}, 7);
    ASSERT_EQ(a.status, PlanStatus::kSolved);
    EXPECT_EQ(a.best()->steps, b.best()->steps) << spec;
    EXPECT_EQ(a.stats.expanded, b.stats.expanded) << spec;
  }
}

TEST(Statistics, CountsAndSettingsAreRecorded) {
  PlanResult r = run(testing::bitsTask(6), "astar(lmcut)");
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_GT(r.stats.expanded, 0);
  EXPECT_GE(r.stats.generated, r.stats.expanded);
  EXPECT_GT(r.stats.evaluated, 0);
  EXPECT_GT(r.stats.peakMemoryMiB, 0);
  bool sawPlanner = false, sawH = false;
  for (auto& [k, v] : r.settings) {
    if (k == "planner") sawPlanner = v == "astar(h=lmcut)";
    if (k == "search.h") sawH = v == "lmcut";
  }
  EXPECT_TRUE(sawPlanner);
  EXPECT_TRUE(sawH);
}

}  // namespace
}  // namespace corvid::planners
