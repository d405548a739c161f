// The adapter against scripted misbehaving planners (scripts/fake-planners): each failure
// gets its status and a clear message, and no process of the planner survives the call.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "planners/ipc/external_planner.hpp"
#include "process_check.hpp"
#include "translators/load.hpp"

namespace fs = std::filesystem;
using corvid::external::ExternalConfig;
using corvid::external::ExternalPlanner;
using corvid::planners::PlanStatus;

namespace {

const std::string kDomain = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/blocks/domain.pddl";
const std::string kProblem =
    std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/blocks/probBLOCKS-4-0.pddl";
const std::string kFake = std::string(CORVID_SOURCE_DIR) + "/scripts/fake-planners/fake-planner.sh";
// probBLOCKS-4-0: all four blocks on the table; goal d on c on b on a.
const std::string kValidPlan =
    "(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n(pick-up d)\n(stack d c)";

class FailureModes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("corvid-fake-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    pids_ = (dir_ / "pids").string();
    task_ = corvid::translators::loadTask(kDomain, kProblem);
  }
  void TearDown() override {
    for (int pid : corvid::testing::recordedPids(pids_))
      EXPECT_FALSE(corvid::testing::processAlive(pid)) << "process " << pid << " left behind";
    fs::remove_all(dir_);
  }
  corvid::planners::PlanResult run(const std::string& mode, const std::string& text = "",
                                   double seconds = 20, double mib = 1e300) {
    ExternalConfig c;
    c.name = "fake-" + mode;
    c.commandTemplate = "sh '" + kFake + "' " + mode + " {plan} '" + pids_ + "' '" + text + "'";
    c.graceSeconds = 0.3;
    ExternalPlanner planner(c);
    corvid::planners::PlanningInput in;
    in.task = &task_;
    in.domainFile = kDomain;
    in.problemFile = kProblem;
    corvid::planners::Limits limits;
    limits.timeSeconds = seconds;
    if (mib < 1e299) limits.memoryMiB = mib;
    auto r = planner.solve(in, limits);
    EXPECT_FALSE(corvid::testing::recordedPids(pids_).empty()) << "the fake planner did not run";
    return r;
  }
  fs::path dir_;
  std::string pids_;
  corvid::task::GroundTask task_;
};

TEST_F(FailureModes, ValidPlanIsSolvedWithItsCost) {
  auto r = run("write", kValidPlan);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(r.plans[0].steps.size(), 6u);
  EXPECT_DOUBLE_EQ(r.plans[0].cost, 6);
  EXPECT_EQ(task_.operators[r.plans[0].steps[1]].str(), "(stack b a)");
}

TEST_F(FailureModes, SleepingPastTheLimitIsATimeoutAndTheGroupIsKilled) {
  auto r = run("sleep", "", 0.5);
  EXPECT_EQ(r.status, PlanStatus::kTimeout) << r.message;
  EXPECT_NE(r.message.find("time limit"), std::string::npos) << r.message;
  EXPECT_EQ(corvid::testing::recordedPids(pids_).size(), 2u);
}

TEST_F(FailureModes, SegfaultIsACrash) {
  auto r = run("segfault");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("crashed"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("signal 11"), std::string::npos) << r.message;
}

TEST_F(FailureModes, AbortIsACrash) {
  auto r = run("abort");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("signal 6"), std::string::npos) << r.message;
}

TEST_F(FailureModes, NoPlanIsAnErrorSayingSo) {
  auto r = run("no-plan");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("wrote no plan"), std::string::npos) << r.message;
}

TEST_F(FailureModes, NonZeroExitKeepsTheStderrTail) {
  auto r = run("fail");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("exit code 7"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("fake planner: giving up"), std::string::npos) << r.message;
}

TEST_F(FailureModes, MalformedPlanNamesFileAndLine) {
  auto r = run("malformed");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("malformed plan"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("plan:1:1"), std::string::npos) << r.message;
}

TEST_F(FailureModes, PlanThatDoesNotValidateIsAnInvalidPlan) {
  auto r = run("write", "(stack a b)");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("invalid plan"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("holding a"), std::string::npos) << r.message;
}

TEST_F(FailureModes, PlanMissingTheGoalIsAnInvalidPlan) {
  auto r = run("write", "(pick-up b)\n(stack b a)");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_NE(r.message.find("invalid plan"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Goal not satisfied: (on d c)"), std::string::npos) << r.message;
}

TEST_F(FailureModes, ExceedingMemoryIsOutOfMemory) {
  auto r = run("memory", "", 20, 150);
  EXPECT_EQ(r.status, PlanStatus::kOutOfMemory) << r.message;
  EXPECT_NE(r.message.find("150 MiB"), std::string::npos) << r.message;
}

TEST_F(FailureModes, BackgroundChildrenAreKilledWhenThePlannerExits) {
  auto r = run("orphan");
  EXPECT_EQ(r.status, PlanStatus::kError);
  EXPECT_EQ(corvid::testing::recordedPids(pids_).size(), 2u);
}

TEST_F(FailureModes, AnytimePlansStoppedAtTheLimitAreKept) {
  auto r = run("anytime", kValidPlan, 1.0);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  // The second file repeats the first plan: not an improvement, so one plan.
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_DOUBLE_EQ(r.plans[0].cost, 6);
}

TEST_F(FailureModes, ExitCodeTenIsUnsolvable) {
  auto r = run("unsolvable");
  EXPECT_EQ(r.status, PlanStatus::kUnsolvable) << r.message;
}

}  // namespace
