#include <gtest/gtest.h>

#include "common/diagnostics.hpp"
#include "planners/ipc/plan_file.hpp"
#include "planners/ipc/process_runner.hpp"

using corvid::external::parsePlanText;

TEST(PlanFile, ReadsIpcAndTimedFormsLeniently) {
  auto p = parsePlanText(
      "; a comment\n(PICK-UP A)\n\n0.000: (Stack a  B) [1.000]\n1: (noop)\n"
      "(a x) (b y) ; two on a line\n; cost = 5 (unit cost)\n",
      "plan");
  ASSERT_EQ(p.steps.size(), 5u);
  EXPECT_EQ(p.steps[0].str(), "(pick-up a)");
  EXPECT_EQ(p.steps[1].str(), "(stack a b)");
  EXPECT_EQ(p.steps[1].line, 4);
  EXPECT_EQ(p.steps[2].str(), "(noop)");
  EXPECT_EQ(p.steps[4].str(), "(b y)");
  ASSERT_TRUE(p.declaredCost.has_value());
  EXPECT_DOUBLE_EQ(*p.declaredCost, 5);
}

TEST(PlanFile, MalformedLinesNameTheLocation) {
  try {
    parsePlanText("(a b)\n  (c d\n", "sas_plan");
    FAIL();
  } catch (const corvid::InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 3);
    EXPECT_NE(std::string(e.what()).find("unclosed"), std::string::npos);
  }
  EXPECT_THROW(parsePlanText("pick-up a\n", "p"), corvid::InputError);
  EXPECT_THROW(parsePlanText("()\n", "p"), corvid::InputError);
  EXPECT_THROW(parsePlanText("3 (a)\n", "p"), corvid::InputError);
}

TEST(PlanFile, FormatsTheIpcForm) {
  std::vector<corvid::external::PlanStepText> steps(1);
  steps[0].name = "move";
  steps[0].args = {"a", "b"};
  EXPECT_EQ(corvid::external::formatPlanText(steps, 1, true), "(move a b)\n; cost = 1 (unit cost)\n");
}

TEST(ProcessRunner, ReportsExitCodesSignalsAndMissingPrograms) {
  corvid::external::ProcessSpec s;
  s.argv = {"/bin/sh", "-c", "exit 3"};
  auto o = corvid::external::runProcess(s);
  EXPECT_TRUE(o.started);
  EXPECT_TRUE(o.exited);
  EXPECT_EQ(o.exitCode, 3);
  s.argv = {"/bin/sh", "-c", "kill -TERM $$"};
  o = corvid::external::runProcess(s);
  EXPECT_FALSE(o.exited);
  EXPECT_EQ(o.signal, 15);
  s.argv = {"/no/such/program"};
  o = corvid::external::runProcess(s);
  EXPECT_FALSE(o.started);
  EXPECT_NE(o.error.find("/no/such/program"), std::string::npos);
  EXPECT_EQ(corvid::external::shellQuote("it's"), "'it'\\''s'");
  EXPECT_FALSE(corvid::external::findOnPath("sh").empty());
  EXPECT_TRUE(corvid::external::findOnPath("no-such-program-anywhere").empty());
}
