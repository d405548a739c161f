// One conformance suite for the TaskPlanner interface, run against every implementation:
// the built-in searches (makePlanner), corvid's own planner launched as an external process
// through the adapter, the npm `strips` planner through its wrapper, and Fast Downward and
// pyperplan when they are on PATH (skipped otherwise). Every plan is validated by corvid's
// validator; optimal planners must reproduce the known optimal costs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/process_runner.hpp"
#include "planners/task_planner.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/validator.hpp"

namespace fs = std::filesystem;
using corvid::planners::PlanStatus;

namespace {

struct Implementation {
  std::string name;
  std::string spec;    // for makePlanner
  bool optimal;        // proves optimal costs and unsolvability
  std::function<std::string()> missing;  // why it cannot run here ("" when it can)
};

struct Problem {
  std::string name, domain, problem;
  double optimalCost;  // < 0: unsolvable
};

std::string corvidBinary() { return std::string(CORVID_BINARY_DIR) + "/bin/corvid"; }

std::string needs(const std::string& program) {
  return corvid::external::findOnPath(program).empty() ? program + " is not on PATH" : "";
}

/// A preset runs only when its program (the first word of its command) is on PATH.
std::function<std::string()> presetMissing(const std::string& preset) {
  return [preset] {
    std::string cmd = corvid::external::presetConfig(preset)->commandTemplate;
    return needs(cmd.substr(0, cmd.find(' ')));
  };
}

std::vector<Implementation> implementations() {
  const std::string bin = corvid::external::shellQuote(corvidBinary());
  auto corvidMissing = [] {
    return fs::exists(corvidBinary()) ? "" : std::string("corvid binary not built: ") + corvidBinary();
  };
  return {
      {"builtin_astar_lmcut", "astar(lmcut)", true, [] { return std::string(); }},
      {"builtin_astar_blind", "astar(blind)", true, [] { return std::string(); }},
      {"builtin_bfs", "bfs", true, [] { return std::string(); }},
      {"builtin_lazy_gbfs_ff", "lazy-gbfs(ff)", false, [] { return std::string(); }},
      {"builtin_eager_gbfs_hadd", "eager-gbfs(hadd)", false, [] { return std::string(); }},
      {"corvid_process_astar_lmcut",
       "external:" + bin + " plan {domain} {problem} --plan-file {plan} --planner 'astar(lmcut)'",
       true, corvidMissing},
      {"corvid_process_default", "external:" + bin + " plan {domain} {problem} --plan-file {plan}",
       false, corvidMissing},
      {"npm_strips", "external:strips", true,
       [] {
         std::string n = needs("node");
         if (!n.empty()) return n;
         fs::path mod = fs::path(CORVID_SOURCE_DIR) / "scripts/strips-planner/node_modules/strips";
         return fs::exists(mod) ? std::string() : "npm ci has not installed " + mod.string();
       }},
      {"fast_downward_astar_lmcut", "external:fd-astar-lmcut", true, presetMissing("fd-astar-lmcut")},
      {"fast_downward_lama_first", "external:fd-lama-first", false, presetMissing("fd-lama-first")},
      {"pyperplan_astar_lmcut", "external:pyperplan-astar-lmcut", true,
       presetMissing("pyperplan-astar-lmcut")},
  };
}

std::vector<Problem> problems() {
  const std::string s = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/";
  const std::string d = std::string(CORVID_SOURCE_DIR) + "/tests/ipc_planners/data/";
  return {
      {"blocks_4_0", s + "blocks/domain.pddl", s + "blocks/probBLOCKS-4-0.pddl", 6},
      {"blocks_4_1", s + "blocks/domain.pddl", s + "blocks/probBLOCKS-4-1.pddl", 10},
      {"miconic_s1_0", s + "miconic/domain.pddl", s + "miconic/s1-0.pddl", 4},
      {"miconic_s2_0", s + "miconic/domain.pddl", s + "miconic/s2-0.pddl", 7},
      {"miconic_simpleadl_s1_0", s + "miconic-simpleadl/domain.pddl",
       s + "miconic-simpleadl/s1-0.pddl", 4},
      {"tokens_unsolvable", d + "tokens-domain.pddl", d + "tokens-unsolvable.pddl", -1},
  };
}

void PrintTo(const Implementation& i, std::ostream* os) { *os << i.name; }
void PrintTo(const Problem& p, std::ostream* os) { *os << p.name; }

using Param = std::tuple<Implementation, Problem>;

class TaskPlannerConformance : public ::testing::TestWithParam<Param> {
 protected:
  static void SetUpTestSuite() { corvid::external::registerExternalPlanners(); }
};

TEST_P(TaskPlannerConformance, SolvesOrProvesUnsolvableWithValidPlans) {
  const auto& [impl, prob] = GetParam();
  if (std::string why = impl.missing(); !why.empty()) GTEST_SKIP() << why;
  auto domain = corvid::pddl::parseDomainFile(prob.domain);
  auto problem = corvid::pddl::parseProblemFile(prob.problem, domain);
  auto task = corvid::translators::groundTask(domain, problem);
  auto planner = corvid::planners::makePlanner(impl.spec, 1);
  ASSERT_TRUE(planner);
  EXPECT_FALSE(planner->name().empty());
  corvid::planners::PlanningInput input;
  input.task = &task;
  input.domainFile = prob.domain;
  input.problemFile = prob.problem;
  corvid::planners::Limits limits;
  limits.timeSeconds = 120;
  auto result = planner->solve(input, limits);

  if (prob.optimalCost < 0) {
    EXPECT_TRUE(result.plans.empty());
    if (impl.optimal) {
      EXPECT_EQ(result.status, PlanStatus::kUnsolvable) << result.message;
    } else {
      EXPECT_TRUE(result.status == PlanStatus::kUnsolvable || result.status == PlanStatus::kIncomplete)
          << corvid::planners::planStatusName(result.status) << ": " << result.message;
    }
    return;
  }
  ASSERT_EQ(result.status, PlanStatus::kSolved) << result.message;
  ASSERT_FALSE(result.plans.empty());
  for (std::size_t k = 1; k < result.plans.size(); ++k)
    EXPECT_LE(result.plans[k].cost, result.plans[k - 1].cost) << "anytime costs must not increase";
  for (const auto& plan : result.plans) {
    std::vector<corvid::validate::PlanStep> steps;
    double cost = 0;
    for (auto op : plan.steps) {
      ASSERT_GE(op, 0);
      ASSERT_LT(op, task.numOperators());
      corvid::validate::PlanStep s;
      s.action = task.operators[op].name;
      s.args = task.operators[op].args;
      steps.push_back(s);
      cost += task.operators[op].cost;
    }
    auto v = corvid::validate::validatePlan(domain, problem, steps);
    EXPECT_TRUE(v.valid) << v.message;
    EXPECT_DOUBLE_EQ(plan.cost, cost);
    EXPECT_DOUBLE_EQ(v.cost, cost);
  }
  const auto* best = result.best();
  if (impl.optimal) {
    EXPECT_DOUBLE_EQ(best->cost, prob.optimalCost) << impl.name << " claims optimality";
  } else {
    EXPECT_GE(best->cost, prob.optimalCost);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllPlanners, TaskPlannerConformance,
    ::testing::Combine(::testing::ValuesIn(implementations()), ::testing::ValuesIn(problems())),
    [](const ::testing::TestParamInfo<Param>& info) {
      return std::get<0>(info.param).name + "__" + std::get<1>(info.param).name;
    });

}  // namespace
