// The fd-* presets against a stand-in for Fast Downward's driver on PATH
// (tests/ipc_planners/data/fake-fd): the command line they build, the anytime plan files, and
// Fast Downward's exit codes. Real Fast Downward runs in the conformance suite when present.

#include <gtest/gtest.h>
#include <stdlib.h>

#include "common/args.hpp"
#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/process_runner.hpp"
#include "translators/load.hpp"

using corvid::planners::PlanStatus;

namespace {

const std::string kDir = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/blocks/";
const std::string kCorvid = std::string(CORVID_BINARY_DIR) + "/bin/corvid";

class FakeFastDownward : public ::testing::Test {
 protected:
  void SetUp() override {
    if (corvid::external::findOnPath(kCorvid).empty()) GTEST_SKIP() << "corvid binary not built";
    if (corvid::external::findOnPath("python3").empty()) GTEST_SKIP() << "python3 missing";
    oldPath_ = getenv("PATH") ? getenv("PATH") : "";
    std::string path = std::string(CORVID_SOURCE_DIR) + "/tests/ipc_planners/data/fake-fd:" + oldPath_;
    setenv("PATH", path.c_str(), 1);
    setenv("CORVID_FAKE_FD_CORVID", kCorvid.c_str(), 1);
    unsetenv("CORVID_FAKE_FD_EXIT");
    task_ = corvid::translators::loadTask(kDir + "domain.pddl", kDir + "probBLOCKS-4-1.pddl");
  }
  void TearDown() override {
    if (!oldPath_.empty()) setenv("PATH", oldPath_.c_str(), 1);
    unsetenv("CORVID_FAKE_FD_EXIT");
  }
  corvid::planners::PlanResult solve(const std::string& preset) {
    corvid::external::ExternalPlanner p(corvid::external::parseExternalSpec(preset));
    corvid::planners::PlanningInput in;
    in.task = &task_;
    in.domainFile = kDir + "domain.pddl";
    in.problemFile = kDir + "probBLOCKS-4-1.pddl";
    corvid::planners::Limits limits;
    limits.timeSeconds = 60;
    limits.memoryMiB = 2000;
    return p.solve(in, limits);
  }
  std::string oldPath_;
  corvid::task::GroundTask task_;
};

TEST_F(FakeFastDownward, AliasPresetReadsAnytimePlanFiles) {
  auto r = solve("fd-lama-first");
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  EXPECT_DOUBLE_EQ(r.best()->cost, 10);
}

TEST_F(FakeFastDownward, SearchPresetBuildsAValidCommandLine) {
  auto r = solve("fd-astar-lmcut");
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  EXPECT_DOUBLE_EQ(r.best()->cost, 10);
  EXPECT_TRUE(corvid::external::presetConfig("fd-astar-lmcut")->optimal);
  EXPECT_FALSE(corvid::external::presetConfig("fd-lama-first")->optimal);
}

TEST_F(FakeFastDownward, ExitCodesFollowFastDownwardsTable) {
  const std::vector<std::pair<std::string, PlanStatus>> cases = {
      {"11", PlanStatus::kUnsolvable}, {"22", PlanStatus::kOutOfMemory},
      {"23", PlanStatus::kTimeout}, {"35", PlanStatus::kError}};
  for (const auto& [code, status] : cases) {
    setenv("CORVID_FAKE_FD_EXIT", code.c_str(), 1);
    auto r = solve("fd-lama-first");
    EXPECT_EQ(r.status, status) << "exit " << code << ": " << r.message;
    EXPECT_NE(r.message.find("fake fd: exiting with " + code), std::string::npos) << r.message;
  }
}

TEST(ExternalSpec, UnknownNamesAndMissingProgramsAreUsageErrors) {
  EXPECT_THROW(corvid::external::parseExternalSpec("no-such-planner-xyz"), corvid::UsageError);
  EXPECT_THROW(corvid::external::parseExternalSpec(""), corvid::UsageError);
  auto t = corvid::external::parseExternalSpec("compat:myplanner {domain} {problem} {plan}");
  EXPECT_TRUE(t.compat);
  EXPECT_EQ(t.commandTemplate, "myplanner {domain} {problem} {plan}");
  auto s = corvid::external::parseExternalSpec("sh");  // a planutils-style program on PATH
  EXPECT_EQ(s.commandTemplate, "'sh' {domain} {problem}");
}

}  // namespace
