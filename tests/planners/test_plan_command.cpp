// `corvid plan` end to end: plan files in the IPC format, anytime numbering, statistics,
// and the shared exit codes for solved, unsolvable, timeout and usage errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"
#include "translators/validate/validator.hpp"

namespace {

const std::string kCorvid = std::string(CORVID_BINARY_DIR) + "/bin/corvid";
const std::string kSample = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample";

struct CommandRun {
  int code;
  std::string out;
};

CommandRun corvid(const std::string& args) {
  std::string outFile = ::testing::TempDir() + "corvid_plan_out_" + std::to_string(::getpid());
  int status = std::system((kCorvid + " " + args + " > " + outFile + " 2>&1").c_str());
  CommandRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, corvid::readFile(outFile)};
  std::remove(outFile.c_str());
  return r;
}

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "corvid_plan_" + std::to_string(::getpid()) + "_" + name;
}

TEST(PlanCommand, WritesAValidIpcPlanAndStatistics) {
  std::string plan = tempPath("gripper");
  std::string d = kSample + "/gripper/domain.pddl", p = kSample + "/gripper/prob01.pddl";
  CommandRun r = corvid("plan " + d + " " + p + " --planner 'astar(lmcut)' --plan-file " + plan);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("status: solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plan cost: 11"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expanded: "), std::string::npos);
  EXPECT_NE(r.out.find("peak memory: "), std::string::npos);
  std::string text = corvid::readFile(plan);
  const std::string last = "; cost = 11 (unit cost)\n";
  ASSERT_GE(text.size(), last.size());
  EXPECT_EQ(text.substr(text.size() - last.size()), last);
  EXPECT_EQ(text.find('('), 0u);
  auto v = corvid::validate::validatePlanFiles(d, p, plan);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, 11);
  std::remove(plan.c_str());
}

TEST(PlanCommand, GeneralCostTasksSaySo) {
  std::string plan = tempPath("elevators");
  std::string d = kSample + "/elevators-sat08-strips/domain.pddl",
              p = kSample + "/elevators-sat08-strips/p01.pddl";
  CommandRun r = corvid("plan " + d + " " + p + " --plan-file " + plan + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string text = corvid::readFile(plan);
  EXPECT_NE(text.find("(general cost)\n"), std::string::npos) << text;
  EXPECT_TRUE(corvid::validate::validatePlanFiles(d, p, plan).valid);
  std::remove(plan.c_str());
}

TEST(PlanCommand, AnytimeNumbersEveryImprovingPlan) {
  std::string plan = tempPath("anytime");
  std::string d = kSample + "/gripper/domain.pddl", p = kSample + "/gripper/prob02.pddl";
  CommandRun r = corvid("plan " + d + " " + p + " --anytime --time-limit 60 --plan-file " + plan);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream first(plan + ".1");
  EXPECT_TRUE(first.good());
  std::string best = corvid::readFile(plan);
  EXPECT_NE(best.find("; cost = 17 (unit cost)"), std::string::npos) << best;
  for (int i = 1; i < 20; ++i) {
    std::string f = plan + "." + std::to_string(i);
    if (!std::ifstream(f).good()) break;
    EXPECT_TRUE(corvid::validate::validatePlanFiles(d, p, f).valid) << f;
    std::remove(f.c_str());
  }
  std::remove(plan.c_str());
}

TEST(PlanCommand, ExitCodesFollowTheSharedTable) {
  std::string dir = tempPath("token");
  std::string d = dir + "-domain.pddl", p = dir + "-problem.pddl";
  corvid::writeFileAtomic(d,
                          "(define (domain token) (:predicates (token) (g1) (g2))\n"
                          " (:action use1 :parameters () :precondition (token)\n"
                          "   :effect (and (not (token)) (g1)))\n"
                          " (:action use2 :parameters () :precondition (token)\n"
                          "   :effect (and (not (token)) (g2))))\n");
  corvid::writeFileAtomic(p,
                          "(define (problem t) (:domain token) (:init (token))\n"
                          " (:goal (and (g1) (g2))))\n");
  using corvid::ExitCode;
  using corvid::toInt;
  EXPECT_EQ(corvid("plan " + d + " " + p + " --plan-file " + dir + "-plan").code,
            toInt(ExitCode::kUnsolvable));
  EXPECT_EQ(corvid("plan " + d + " " + p + " --search astar --heuristic lmcut --plan-file " +
                   dir + "-plan")
                .code,
            toInt(ExitCode::kUnsolvable));
  std::string g = kSample + "/gripper/";
  EXPECT_EQ(corvid("plan " + g + "domain.pddl " + g + "prob05.pddl --planner 'astar(blind)' "
                   "--max-expansions 10 --plan-file " + dir + "-plan")
                .code,
            toInt(ExitCode::kTimeout));
  EXPECT_EQ(corvid("plan " + d + " " + p + " --planner 'astar(nope)'").code,
            toInt(ExitCode::kUsage));
  EXPECT_EQ(corvid("plan " + d + " " + p + " --planner bfs --search astar").code,
            toInt(ExitCode::kUsage));
  CommandRun help = corvid("plan --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("lazy-gbfs(h=ff, preferred=true"), std::string::npos);
  EXPECT_NE(help.out.find("lmcut"), std::string::npos);
  std::remove(d.c_str());
  std::remove(p.c_str());
}

}  // namespace
