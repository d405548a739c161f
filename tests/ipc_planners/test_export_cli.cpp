// `corvid export` as users run it: files written, --strips names, exit codes.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli_helpers.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSample = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/";
using corvid::testing::slurp;

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(corvid::testing::corvidBinary())) GTEST_SKIP() << "corvid binary not built";
    tmp_ = std::make_unique<corvid::testing::TestDir>("corvid-export-cli");
    dir_ = tmp_->path();
  }
  corvid::external::ProcessOutcome corvid(const std::vector<std::string>& args,
                                          const fs::path& dir) {
    return corvid::testing::runCorvid(args, dir);
  }
  std::unique_ptr<corvid::testing::TestDir> tmp_;
  fs::path dir_;
};

TEST_F(ExportCli, WritesDomainAndProblem) {
  auto o = corvid({"export", kSample + "gripper/domain.pddl", kSample + "gripper/prob01.pddl",
                   "--out", (dir_ / "out").string()},
                  dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 0) << slurp(dir_ / "stderr.txt");
  std::string d = slurp(dir_ / "out/domain.pddl");
  EXPECT_NE(d.find("(define (domain gripper-strips)"), std::string::npos) << d;
  EXPECT_NE(d.find("(:requirements :strips)"), std::string::npos) << d;
  EXPECT_NE(slurp(dir_ / "out/problem.pddl").find("(:goal (and (at ball4 roomb) (at ball3 roomb)"),
            std::string::npos);
}

TEST_F(ExportCli, StripsProfileWarnsAboutCostsAndRenames) {
  auto o = corvid(
      {"export", kSample + "elevators-sat08-strips/domain.pddl",
       kSample + "elevators-sat08-strips/p01.pddl", "--strips", "--out", (dir_ / "out").string()},
      dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 0) << slurp(dir_ / "stderr.txt");
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("action costs dropped"), std::string::npos);
  std::string d = slurp(dir_ / "out/domain.pddl");
  EXPECT_EQ(d.find("total-cost"), std::string::npos);
  EXPECT_NE(d.find("(:action moveup"), std::string::npos) << d;  // was move-up
}

TEST_F(ExportCli, MissingOutIsAUsageErrorAndBadInputAnInputError) {
  auto o =
      corvid({"export", kSample + "gripper/domain.pddl", kSample + "gripper/prob01.pddl"}, dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2);
  std::ofstream(dir_ / "bad.pddl")
      << "(define (domain x) (:predicates (p)) (:action a :parameters () :effect (q)))";
  o = corvid({"export", (dir_ / "bad.pddl").string(), kSample + "gripper/prob01.pddl", "--out",
              (dir_ / "out").string()},
             dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 3);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("bad.pddl:1:"), std::string::npos)
      << slurp(dir_ / "stderr.txt");
}

TEST_F(ExportCli, PlanCommandAcceptsExternalPlanners) {
  const fs::path plan = dir_ / "plan.txt";
  auto o = corvid(
      {"plan", kSample + "blocks/domain.pddl", kSample + "blocks/probBLOCKS-4-1.pddl", "--planner",
       "external:" + corvid::external::shellQuote(corvid::testing::corvidBinary()) +
           " plan {domain} {problem} --plan-file {plan} --planner 'astar(lmcut)'",
       "--plan-file", plan.string()},
      dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 0) << slurp(dir_ / "stderr.txt");
  EXPECT_NE(slurp(plan).find("; cost = 10 (unit cost)"), std::string::npos) << slurp(plan);
  o = corvid({"plan", kSample + "blocks/domain.pddl", kSample + "blocks/probBLOCKS-4-1.pddl",
              "--planner", "external:no-such-planner-anywhere"},
             dir_);
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 2) << "an unknown external planner is a usage error";
}

}  // namespace
