// Plan validation on the lifted task: valid plans with their costs, and the VAL-style
// messages for failing preconditions, unreached goals and malformed steps.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "ground_search.hpp"
#include "task_files.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/validator.hpp"

namespace corvid {
namespace {

struct Task {
  pddl::Domain domain;
  pddl::Problem problem;
};

Task sample(const std::string& dom, const std::string& prob) {
  std::string dir = testing::sampleDir() + "/" + dom + "/";
  Task t;
  t.domain = pddl::parseDomainFile(dir + "domain.pddl");
  t.problem = pddl::parseProblemFile(dir + prob, t.domain);
  return t;
}

validate::ValidationResult check(const Task& t, const std::string& plan) {
  return validate::validatePlan(t.domain, t.problem, validate::parsePlan(plan, "plan.txt"));
}

const char* kBlocksPlan =
    "; optimal plan for blocks 4-0\n"
    "(pick-up b)\n(stack b a)\n(PICK-UP C)  ; upper case is fine\n(stack c b)\n"
    "(pick-up d)\n(stack d c)\n; cost = 6 (unit cost)\n";

TEST(PddlValidate, BlocksValidPlan) {
  Task t = sample("blocks", "probBLOCKS-4-0.pddl");
  auto r = check(t, kBlocksPlan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.cost, 6);
  EXPECT_EQ(r.message, "Plan valid, cost 6");
}

TEST(PddlValidate, TimedPlanFormIsAccepted) {
  Task t = sample("blocks", "probBLOCKS-4-0.pddl");
  auto r = check(t, "0.000: (pick-up b) [1.000]\n1: (stack b a) [1]\n2: (pick-up c)\n3: (stack c b)\n"
                    "4: (pick-up d)\n5: (stack d c)\n");
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.cost, 6);
}

TEST(PddlValidate, UnsatisfiedPreconditionNamesStepAndLiteral) {
  Task t = sample("blocks", "probBLOCKS-4-0.pddl");
  auto r = check(t, "(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failedStep, 4);
  EXPECT_EQ(r.message, "plan.txt:4:1: Plan failed to execute: step 4 (stack c a): unsatisfied precondition (clear a)");
}

TEST(PddlValidate, GoalNotSatisfied) {
  Task t = sample("blocks", "probBLOCKS-4-0.pddl");
  auto r = check(t, "(pick-up b)\n(stack b a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failedStep, 0);
  EXPECT_EQ(r.message, "Goal not satisfied: (on d c)");
  EXPECT_EQ(check(t, "").message, "Goal not satisfied: (on d c)");
}

TEST(PddlValidate, UnknownActionArgumentsAndObjects) {
  Task t = sample("blocks", "probBLOCKS-4-0.pddl");
  EXPECT_EQ(check(t, "(pick-up b)\n  (fly b)\n").message,
            "plan.txt:2:3: Plan failed to execute: step 2 (fly b): unknown action 'fly'");
  EXPECT_EQ(check(t, "(pick-up b a)\n").message,
            "plan.txt:1:1: Plan failed to execute: step 1 (pick-up b a): wrong number of arguments: "
            "action pick-up takes 1, the plan gives 2");
  EXPECT_EQ(check(t, "(pick-up e)\n").message,
            "plan.txt:1:1: Plan failed to execute: step 1 (pick-up e): plan.txt:1:10: unknown object 'e'");
}

TEST(PddlValidate, ArgumentTypeMismatch) {
  Task t = sample("elevators-sat08-strips", "p01.pddl");
  auto r = check(t, "(move-up-slow fast0 n0 n2)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.message, "plan.txt:1:1: Plan failed to execute: step 1 (move-up-slow fast0 n0 n2): "
                       "plan.txt:1:15: object fast0 is of type fast-elevator, but parameter ?lift "
                       "must be of type slow-elevator");
}

TEST(PddlValidate, GripperHandPlan) {
  Task t = sample("gripper", "prob01.pddl");
  const char* plan =
      "(pick ball1 rooma left)\n(pick ball2 rooma right)\n(move rooma roomb)\n"
      "(drop ball1 roomb left)\n(drop ball2 roomb right)\n(move roomb rooma)\n"
      "(pick ball3 rooma left)\n(pick ball4 rooma right)\n(move rooma roomb)\n"
      "(drop ball3 roomb left)\n(drop ball4 roomb right)\n";
  auto r = check(t, plan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.cost, 11);
  // Dropping a ball the robot does not carry.
  auto bad = check(t, "(pick ball1 rooma left)\n(move rooma roomb)\n(drop ball2 roomb left)\n");
  EXPECT_EQ(bad.message, "plan.txt:3:1: Plan failed to execute: step 3 (drop ball2 roomb left): "
                         "unsatisfied precondition (carry ball2 left)");
}

TEST(PddlValidate, ConditionalEffectsMiconicSimpleAdl) {
  Task t = sample("miconic-simpleadl", "s1-0.pddl");
  EXPECT_TRUE(check(t, "(up f0 f1)\n(stop f1)\n(down f1 f0)\n(stop f0)\n").valid);
  // Stopping at f0 first boards nobody: the goal is missed.
  EXPECT_EQ(check(t, "(stop f0)\n(up f0 f1)\n(down f1 f0)\n(stop f0)\n").message,
            "Goal not satisfied: (served p0)");
}

const char* kElevatorsPlan = R"(
(move-down-slow slow0-0 n4 n3) (board p0 slow0-0 n3 n0 n1) (move-up-slow slow0-0 n3 n4)
(leave p0 slow0-0 n4 n1 n0)
(move-down-slow slow0-0 n4 n1) (board p1 slow0-0 n1 n0 n1) (move-up-slow slow0-0 n1 n4)
(leave p1 slow0-0 n4 n1 n0) (board p1 slow1-0 n4 n0 n1) (move-up-slow slow1-0 n4 n5)
(leave p1 slow1-0 n5 n1 n0)
(move-up-slow slow1-0 n5 n7) (board p2 slow1-0 n7 n0 n1) (move-down-slow slow1-0 n7 n6)
(leave p2 slow1-0 n6 n1 n0)
(move-down-slow slow0-0 n4 n0) (board p3 slow0-0 n0 n0 n1) (move-up-slow slow0-0 n0 n2)
(leave p3 slow0-0 n2 n1 n0)
)";

TEST(PddlValidate, ActionCostsElevators) {
  Task t = sample("elevators-sat08-strips", "p01.pddl");
  // 12 (p0) + 22 (p1) + 13 (p2) + 16 (p3), from the travel-slow values of the problem.
  auto r = check(t, kElevatorsPlan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.cost, 63);
  EXPECT_EQ(r.message, "Plan valid, cost 63");
  // The grounded task charges the same.
  task::GroundTask g = translators::groundTask(t.domain, t.problem);
  testing::State s(g.numFacts(), false);
  for (auto f : g.init) s[f] = true;
  double cost = 0;
  for (const auto& step : validate::parsePlan(kElevatorsPlan, "p")) {
    const task::Operator* op = nullptr;
    for (const auto& o : g.operators)
      if (o.str() == step.str() && testing::holds(o.precondition, s)) op = &o;
    ASSERT_NE(op, nullptr) << step.str();
    s = testing::apply(g, *op, s);
    cost += op->cost;
  }
  EXPECT_TRUE(testing::holds(g.goal, s));
  EXPECT_EQ(cost, 63);
}

const char* kAdl = R"(
(define (domain adl) (:requirements :adl :derived-predicates)
  (:predicates (p ?x) (q ?x) (ok ?x) (all-p) (marked ?x))
  (:derived (ok ?x) (or (p ?x) (q ?x)))
  (:derived (all-p) (forall (?x) (p ?x)))
  (:action make-p :parameters (?x) :precondition (ok ?x) :effect (p ?x))
  (:action mark-all :parameters ()
     :precondition (exists (?x) (p ?x))
     :effect (forall (?x) (when (not (p ?x)) (marked ?x))))
  (:action finish :parameters () :precondition (all-p) :effect (and)))
)";

TEST(PddlValidate, DerivedPredicatesQuantifiersAndWhen) {
  Task t;
  t.domain = pddl::parseDomain(kAdl, "adl.pddl");
  t.problem = pddl::parseProblem(
      "(define (problem a1) (:domain adl) (:objects a b c) (:init (p a) (q b))"
      " (:goal (and (marked c) (p b) (not (marked a)))))", "a1.pddl");
  pddl::checkProblem(t.domain, t.problem);
  EXPECT_TRUE(check(t, "(mark-all)\n(make-p b)\n").valid);
  EXPECT_EQ(check(t, "(make-p b)\n(make-p c)\n").message,
            "plan.txt:2:1: Plan failed to execute: step 2 (make-p c): unsatisfied precondition (ok c)");
  EXPECT_EQ(check(t, "(make-p b)\n(finish)\n").message,
            "plan.txt:2:1: Plan failed to execute: step 2 (finish): unsatisfied precondition (all-p)");
  // mark-all after make-p b marks only c; the goal wants (marked c): fine. Marking before
  // anything marks b and c, and a stays unmarked.
  EXPECT_TRUE(check(t, "(make-p b)\n(mark-all)\n").valid);
}

TEST(PddlValidate, CostsFollowTheMetric) {
  std::string dir = std::string(CORVID_SOURCE_DIR) + "/tests/pddl/malformed/";
  Task t;
  t.domain = pddl::parseDomainFile(dir + "cost-domain.pddl");
  const char* withMetric =
      "(define (problem c2) (:domain costs) (:objects a b c)"
      " (:init (at a) (road a b) (road b c) (= (len a b) 3) (= (len b c) 4) (= (total-cost) 0))"
      " (:goal (at c)) (:metric minimize (total-cost)))";
  t.problem = pddl::parseProblem(withMetric, "c2.pddl");
  pddl::checkProblem(t.domain, t.problem);
  EXPECT_EQ(check(t, "(go a b)\n(go b c)\n").message, "Plan valid, cost 7");
  EXPECT_EQ(translators::groundTask(t.domain, t.problem).operators.size(), 2u);
  // A missing cost value makes the step fail under the metric...
  t.problem = pddl::parseProblemFile(dir + "missing-cost.pddl", t.domain);
  EXPECT_EQ(check(t, "(go a b)\n(go b c)\n").message,
            "plan.txt:2:1: Plan failed to execute: step 2 (go b c): the value of (len b c) is undefined");
  // ... and is irrelevant without it: the cost is the plan length.
  t.problem = pddl::parseProblem(
      "(define (problem c3) (:domain costs) (:objects a b c) (:init (at a) (road a b) (road b c))"
      " (:goal (at c)))", "c3.pddl");
  pddl::checkProblem(t.domain, t.problem);
  EXPECT_EQ(check(t, "(go a b)\n(go b c)\n").message, "Plan valid, cost 2");
  task::GroundTask g = translators::groundTask(t.domain, t.problem);
  EXPECT_FALSE(g.hasActionCosts);
  for (const auto& o : g.operators) EXPECT_EQ(o.cost, 1);
}

TEST(PddlValidate, MalformedPlanFiles) {
  try {
    validate::parsePlan("(pick-up b)\n(stack (b) a)\n", "bad.plan");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().column, 8);
  }
  try {
    validate::parsePlan("pick-up b\n", "bad.plan");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.plan:1:1: error: expected a plan step (action arg ...), found 'pick-up'");
  }
  try {
    validate::parsePlan("(pick-up b\n", "bad.plan");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 1);
  }
}

TEST(PddlValidate, FileLevelHelper) {
  std::string path = std::string(CORVID_BINARY_DIR) + "/pddl-validate-test.plan";
  {
    std::ofstream out(path);
    out << kBlocksPlan;
  }
  std::string dir = testing::sampleDir() + "/blocks/";
  auto r = validate::validatePlanFiles(dir + "domain.pddl", dir + "probBLOCKS-4-0.pddl", path);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.cost, 6);
  std::remove(path.c_str());
  EXPECT_THROW(validate::validatePlanFiles(dir + "domain.pddl", dir + "probBLOCKS-4-0.pddl", path),
               InputError);
}

}  // namespace
}  // namespace corvid
