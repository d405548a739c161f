// `corvid solve --planner ...` as users run it, on small physical tasks in the two-arm
// grasp-and-place scene: skeletons from the npm strips planner and from corvid as an external
// process, infeasible prefixes forbidden, planner_calls in summary.json, and the exit codes
// and messages of planners that crash, write no plan or prove the task unsolvable.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_helpers.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kSource = CORVID_SOURCE_DIR;
const std::string kData = kSource + "/tests/ipc_planners/data/";
const std::string kFake = kSource + "/scripts/fake-planners/fake-planner.sh";
using corvid::testing::slurp;

class SolveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(corvid::testing::corvidBinary())) GTEST_SKIP() << "corvid binary not built";
    tmp_ = std::make_unique<corvid::testing::TestDir>("corvid-solve-cli");
    dir_ = tmp_->path();
  }

  corvid::external::ProcessOutcome corvid(const std::vector<std::string>& args) {
    return corvid::testing::runCorvid(args, dir_, 120);
  }

  /// `corvid solve` on a task of the grasp-and-place scene with the given planner.
  corvid::external::ProcessOutcome solve(const std::string& problem, const std::string& planner,
                                         std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"solve",
                                     kSource + "/domains/physical.pddl",
                                     kData + problem + "/problem.pddl",
                                     "--scene",
                                     kSource + "/tests/pathopt/scenes/two_arm_grasp_place.yaml",
                                     "--planner",
                                     planner,
                                     "--solutions",
                                     "1",
                                     "--time-limit",
                                     "60",
                                     "--out",
                                     out().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return corvid(args);
  }

  fs::path out() const { return dir_ / "out"; }
  json summary() const { return json::parse(slurp(out() / "summary.json")); }
  std::string err() const { return slurp(dir_ / "stderr.txt"); }
  std::string fake(const std::string& mode) const {
    return "external:sh '" + kFake + "' " + mode + " {plan} '" + (dir_ / "pids").string() + "'";
  }

  std::unique_ptr<corvid::testing::TestDir> tmp_;
  fs::path dir_;
};

TEST_F(SolveCli, TheStripsPlannerProposesTheGraspPlaceSkeletonThatSolves) {
  if (!fs::exists(kSource + "/scripts/strips-planner/node_modules/strips") ||
      corvid::external::findOnPath("node").empty())
    GTEST_SKIP() << "node or the npm strips package is missing";
  auto o = solve("box-on-tray", "external:strips", {"--steps-per-phase", "10"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  json j = summary();
  EXPECT_EQ(j["status"], "solutions");
  EXPECT_EQ(j["settings"]["planner"], "external:strips");
  ASSERT_EQ(j["planner_calls"].size(), 1u);
  const json& call = j["planner_calls"][0];
  EXPECT_EQ(call["planner"], "external:strips");
  EXPECT_EQ(call["status"], "solved");
  EXPECT_EQ(call["skeleton"], "(grasp gripperR box) (place gripperR box tray)");
  EXPECT_EQ(call["verdict"], "solution 1");
  EXPECT_GT(call["seconds"].get<double>(), 0);
  ASSERT_EQ(j["solutions"].size(), 1u);
  EXPECT_EQ(j["solutions"][0]["plan"], "(grasp gripperR box) (place gripperR box tray)");
  EXPECT_EQ(slurp(out() / "solution-1/plan.txt")
                .rfind("(grasp gripperR box)\n(place gripperR box tray)\n; cost = ", 0),
            0u);
  auto v = corvid({"verify", (out() / "solution-1/trajectory.json").string()});
  EXPECT_EQ(v.exitCode, 0) << slurp(dir_ / "stdout.txt");
}

TEST_F(SolveCli, CorvidAsAProcessHasEveryGraspOfTheFarBoxForbiddenThenRunsOut) {
  const std::string planner =
      "external:'" + corvid::testing::corvidBinary() +
      "' plan {domain} {problem} --plan-file {plan} --planner 'astar(blind)'";
  auto o = solve("far-box", planner, {"--max-depth", "1"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 11) << err();  // no plan, search incomplete
  json j = summary();
  EXPECT_EQ(j["status"], "exhausted");
  const json& calls = j["planner_calls"];
  ASSERT_GE(calls.size(), 3u);
  std::set<std::string> grasps;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(calls[k]["verdict"], "P1 infeasible at step 1") << calls[k].dump();
    EXPECT_EQ(calls[k]["forbiddenPrefixes"], k);
    EXPECT_EQ(calls[k]["forbidden"], calls[k]["skeleton"]);
    grasps.insert(calls[k]["skeleton"].get<std::string>());
  }
  EXPECT_EQ(grasps, (std::set<std::string>{"(grasp gripperL farBox)", "(grasp gripperR farBox)"}));
  for (std::size_t k = 2; k + 1 < calls.size(); ++k)
    EXPECT_EQ(calls[k]["verdict"], "longer than --max-depth") << calls[k].dump();
  EXPECT_EQ(calls.back()["status"], "unsolvable");
  EXPECT_EQ(calls.back()["forbiddenPrefixes"].get<std::size_t>(), calls.size() - 1);
  EXPECT_EQ(j["stats"]["bounds"][0], 2);
  EXPECT_TRUE(j["solutions"].empty());
}

TEST_F(SolveCli, ACrashingPlannerIsAnExternalFailureWithItsReason) {
  auto o = solve("box-on-tray", fake("segfault"));
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 20);
  EXPECT_NE(err().find("the task planner " + fake("segfault") +
                       " failed on call 1 (error): the planner crashed: signal 11"),
            std::string::npos)
      << err();
  json j = summary();
  ASSERT_EQ(j["planner_calls"].size(), 1u);
  EXPECT_EQ(j["planner_calls"][0]["status"], "error");
  EXPECT_TRUE(j["evaluations"].empty());
}

TEST_F(SolveCli, APlannerWithoutAPlanIsAnExternalFailureWithItsReason) {
  auto o = solve("box-on-tray", fake("no-plan"));
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 20);
  EXPECT_NE(err().find("failed on call 1 (error): the planner exited normally but wrote no plan"),
            std::string::npos)
      << err();
}

TEST_F(SolveCli, APlannerThatProvesTheTaskUnsolvableGivesExitCode10) {
  auto o = solve("box-on-tray", fake("unsolvable"));
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 10) << err();
  EXPECT_NE(err().find("proved the symbolic task unsolvable"), std::string::npos) << err();
}

TEST_F(SolveCli, BadPlannerSpecsAreUsageErrors) {
  auto o = solve("box-on-tray", "astar(nosuchheuristic)");
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  o = solve("box-on-tray", "astar(blind)", {"--skeleton", "(grasp gripperR box)"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("do not combine it with --planner"), std::string::npos) << err();
  o = solve("box-on-tray", "mbts", {"--lookahead", "4"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("--lookahead applies to skeletons from a task planner"), std::string::npos)
      << err();
}

// The Hessian and P3 flags reach the bound solves and the summary: with exact curvature,
// long-cycle damping (both default since session 9) and the smooth P3 options the
// grasp-place path converges in about 24 iterations (the defaults alone take 60:
// BM_P3_GraspPlace/20, docs/pathopt.md).
TEST_F(SolveCli, TheCurvatureAndSmoothPathFlagsReachTheBoundsAndTheSummary) {
  auto o = solve("box-on-tray", "mbts",
                 {"--skeleton", "(grasp gripperR box) (place gripperR box tray)", "--curvature",
                  "exact", "--smooth-path"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  json s = summary();
  EXPECT_EQ(s["settings"]["curvature"], "exact");
  EXPECT_EQ(s["settings"]["no-long-cycle-damping"], "false");
  EXPECT_EQ(s["settings"]["smooth-path"], "true");
  ASSERT_EQ(s["solutions"].size(), 1u);
  int paths = 0;
  for (const auto& e : s["evaluations"])
    if (e["level"] == 3 && e["feasible"] == true) {
      ++paths;
      EXPECT_LT(e["iterations"].get<int>(), 60) << e.dump();
    }
  EXPECT_EQ(paths, 1);
  // The settings before session 9 (differences everywhere, two-cycle damping only) still
  // solve it.
  o = solve("box-on-tray", "mbts",
            {"--curvature", "differences", "--no-long-cycle-damping", "--progress-iterations", "0"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  s = summary();
  EXPECT_EQ(s["settings"]["curvature"], "differences");
  EXPECT_EQ(s["settings"]["no-long-cycle-damping"], "true");
  EXPECT_EQ(s["settings"]["progress-iterations"], "0");
  EXPECT_EQ(s["solutions"].size(), 1u);
  o = solve("box-on-tray", "mbts", {"--curvature", "newton"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("differences"), std::string::npos) << err();
  o = solve("box-on-tray", "mbts", {"--progress-iterations", "-1"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("--progress-iterations"), std::string::npos) << err();
  o = solve("box-on-tray", "mbts", {"--kept-patience", "-2"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("--kept-patience"), std::string::npos) << err();
}

// --linear-switch-rule and --no-keep-feasible reach the bounds and the summary: the linear
// rule lets the hand turn as it grasps and places the box, a cheaper path. (--hit-wind-up is
// recorded with them; this skeleton has no hit for it to change.)
TEST_F(SolveCli, TheSwitchRuleAndKeepFeasibleFlagsReachTheBoundsAndTheSummary) {
  auto p3Cost = [](const json& s) {
    for (const auto& e : s["evaluations"])
      if (e["level"] == 3 && e["feasible"] == true) return e["cost"].get<double>();
    return -1.0;
  };
  const std::vector<std::string> skeleton = {"--skeleton",
                                             "(grasp gripperR box) (place gripperR box tray)"};
  auto o = solve("box-on-tray", "mbts", skeleton);
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  json s = summary();
  EXPECT_EQ(s["settings"]["linear-switch-rule"], "false");
  EXPECT_EQ(s["settings"]["no-keep-feasible"], "false");
  EXPECT_EQ(s["settings"]["hit-wind-up"], "both");
  EXPECT_EQ(s["settings"]["kept-patience"], "15");
  const double whole = p3Cost(s);
  std::vector<std::string> args = skeleton;
  args.insert(args.end(), {"--linear-switch-rule", "--no-keep-feasible", "--hit-wind-up", "off",
                          "--kept-patience", "0"});
  o = solve("box-on-tray", "mbts", args);
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  s = summary();
  EXPECT_EQ(s["settings"]["linear-switch-rule"], "true");
  EXPECT_EQ(s["settings"]["no-keep-feasible"], "true");
  EXPECT_EQ(s["settings"]["hit-wind-up"], "off");
  EXPECT_EQ(s["settings"]["kept-patience"], "0");
  const double linear = p3Cost(s);
  ASSERT_GT(whole, 0);
  ASSERT_GT(linear, 0);
  EXPECT_LT(linear, whole - 1.0) << "the turn at the switches is free with the linear rule";
}

// --trace-levels 3 puts every P3 solver iteration into summary.json, and only P3's.
TEST_F(SolveCli, TraceLevelsRecordTheIterationsOfTheChosenLevels) {
  auto o = solve("box-on-tray", "mbts",
                 {"--skeleton", "(grasp gripperR box) (place gripperR box tray)", "--trace-levels", "3"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  json s = summary();
  EXPECT_EQ(s["settings"]["trace-levels"], "3");
  int paths = 0;
  for (const auto& e : s["evaluations"]) {
    if (e["level"] != 3) {
      EXPECT_FALSE(e.contains("traces")) << e.dump();
      continue;
    }
    ++paths;
    ASSERT_TRUE(e.contains("traces")) << e.dump();
    int iterations = 0;
    for (const auto& t : e["traces"]) {
      ASSERT_EQ(t["violation"].size(), t["objective"].size());
      iterations += static_cast<int>(t["violation"].size()) - 1;
    }
    EXPECT_EQ(iterations, e["iterations"].get<int>()) << e.dump();
    EXPECT_LT(e["traces"].back()["violation"].back().get<double>(), 1e-4);  // feasible
  }
  EXPECT_EQ(paths, 1);
  for (const char* bad : {"4", "", "1,,3", "p3"}) {
    o = solve("box-on-tray", "mbts", {"--trace-levels", bad});
    ASSERT_TRUE(o.exited);
    EXPECT_EQ(o.exitCode, 2) << bad << ": " << err();
    EXPECT_NE(err().find("--trace-levels"), std::string::npos) << err();
  }
}

// P3's own early stops: a schedule that asks for no violation at iteration 0 ends the
// grasp-place path at its start, and P1/P2 do not see it.
TEST_F(SolveCli, P3StopFlagsReachThePathSolvesOnly) {
  const std::string skeleton = "(grasp gripperR box) (place gripperR box tray)";
  auto o = solve("box-on-tray", "mbts",
                 {"--skeleton", skeleton, "--p3-violation-schedule", "0:0", "--p3-progress-iterations", "40"});
  ASSERT_TRUE(o.exited);
  json s = summary();
  EXPECT_EQ(s["settings"]["p3-violation-schedule"], "0:0");
  EXPECT_EQ(s["settings"]["p3-progress-iterations"], "40");
  EXPECT_EQ(s["solutions"].size(), 0u);
  int paths = 0;
  for (const auto& e : s["evaluations"]) {
    const std::string status = e["status"];
    if (e["level"] != 3) {
      EXPECT_EQ(e["feasible"], true) << e.dump();
      continue;
    }
    ++paths;
    EXPECT_EQ(e["feasible"], false) << e.dump();
    EXPECT_EQ(e["iterations"], 0) << e.dump();
    EXPECT_NE(status.find("violation above schedule"), std::string::npos) << status;
  }
  EXPECT_EQ(paths, 1);
  o = solve("box-on-tray", "mbts", {"--skeleton", skeleton, "--p3-violation-schedule", "none"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  EXPECT_EQ(summary()["solutions"].size(), 1u);
  EXPECT_EQ(summary()["settings"]["p3-violation-schedule"], "none");
  // The defaults, as the summary records them.
  o = solve("box-on-tray", "mbts", {"--skeleton", skeleton});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  EXPECT_EQ(summary()["settings"]["p3-violation-schedule"], "20:1,40:0.3,60:0.1");
  EXPECT_EQ(summary()["settings"]["p3-progress-iterations"], "50");
  for (const char* bad : {"", "20", "20:", ":1", "20:1,", "20:-1", "-3:1", "2x:1", "20:1x"}) {
    o = solve("box-on-tray", "mbts", {"--p3-violation-schedule", bad});
    ASSERT_TRUE(o.exited);
    EXPECT_EQ(o.exitCode, 2) << "'" << bad << "': " << err();
    EXPECT_NE(err().find("--p3-violation-schedule"), std::string::npos) << err();
  }
  o = solve("box-on-tray", "mbts", {"--p3-progress-iterations", "-2"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
}

// --bound-paths: every level's path is written, feasible or not, P1 and P2 as keyframes with
// their times; the summary lists every start a bound made.
TEST_F(SolveCli, BoundPathsWriteEveryLevelSolvedAndTheStartsAreListed) {
  auto o = solve("box-on-tray", "mbts",
                 {"--skeleton", "(grasp gripperR box) (place gripperR box tray)", "--bound-paths"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  const json p1 = json::parse(slurp(out() / "P1.json"));
  const json p2 = json::parse(slurp(out() / "P2.json"));
  const json p3 = json::parse(slurp(out() / "P3.json"));
  EXPECT_EQ(p1["format"], "corvid-trajectory/1");
  // P2: two keyframes per action, just before and just after each switch.
  ASSERT_EQ(p2["slices"], 4);
  ASSERT_EQ(p2["times"].size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_GT(p2["times"][k], p2["times"][k - 1]);
  EXPECT_EQ(p1["times"].size(), p1["slices"].get<std::size_t>());
  EXPECT_FALSE(p3.contains("times"));  // evenly spaced: slice k at k dt
  // The feasible path is the solution's.
  const json sol = json::parse(slurp(out() / "solution-1" / "trajectory.json"));
  EXPECT_EQ(p3["frames"], sol["frames"]);
  for (const auto& e : summary()["evaluations"]) {
    ASSERT_TRUE(e.contains("attempts")) << e.dump();
    EXPECT_EQ(e["attempts"][0].get<std::string>().rfind("plain start: feasible", 0), 0u) << e.dump();
  }

  // An unreachable box: P1 fails after its plain start and every restart, and only P1.json
  // is written.
  fs::remove_all(out());
  o = solve("far-box", "mbts", {"--skeleton", "(grasp gripperR farBox)", "--bound-paths"});
  ASSERT_TRUE(o.exited);
  EXPECT_TRUE(fs::exists(out() / "P1.json"));
  EXPECT_FALSE(fs::exists(out() / "P2.json"));
  const json s = summary();
  ASSERT_EQ(s["evaluations"].size(), 1u);
  const json& attempts = s["evaluations"][0]["attempts"];
  ASSERT_GE(attempts.size(), 3u) << attempts.dump();
  EXPECT_EQ(attempts[0].get<std::string>().rfind("plain start: infeasible", 0), 0u);
  EXPECT_EQ(attempts[1].get<std::string>().rfind("restart 1: infeasible", 0), 0u);
  EXPECT_NE(err().find("restart 2: infeasible"), std::string::npos) << err();
  EXPECT_NE(json::parse(slurp(out() / "P1.json"))["violation"]["eq"].get<double>(), 0.0);

  o = solve("box-on-tray", "mbts", {"--bound-paths"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("--bound-paths"), std::string::npos) << err();
}

TEST_F(SolveCli, TheSearchOrderFlagsReachTheSummaryAndTheGoalDistanceIsCounted) {
  auto o = solve("box-on-tray", "mbts", {"--one-pass-p2", "--no-expand-all", "--p1-share", "0.5"});
  ASSERT_TRUE(o.exited);
  ASSERT_EQ(o.exitCode, 0) << err();
  json s = summary();
  EXPECT_EQ(s["settings"]["one-pass-p2"], "true");
  EXPECT_EQ(s["settings"]["no-expand-all"], "true");
  EXPECT_EQ(s["settings"]["no-goal-distance"], "false");
  EXPECT_EQ(s["settings"]["p1-share"], "0.5");
  EXPECT_GT(s["stats"]["symbolicStates"].get<int>(), 1);
  for (const auto& e : s["evaluations"])
    EXPECT_EQ(e["status"].get<std::string>().find("first pass"), std::string::npos) << e.dump();
  o = solve("box-on-tray", "mbts", {"--no-goal-distance"});
  ASSERT_EQ(o.exitCode, 0) << err();
  s = summary();
  EXPECT_EQ(s["stats"]["symbolicStates"], 0);
  EXPECT_EQ(s["stats"]["distancePruned"], 0);
  o = solve("box-on-tray", "mbts", {"--p1-share", "1.5"});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << err();
  EXPECT_NE(err().find("p1-share"), std::string::npos) << err();
}

}  // namespace
