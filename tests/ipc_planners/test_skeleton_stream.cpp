// Skeleton streams by forbid-plan reformulation: k distinct valid plans, forbidden prefixes
// respected, exhaustion reported, and the same through an external process.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/forbid_plans.hpp"
#include "planners/ipc/process_runner.hpp"
#include "planners/ipc/skeleton_stream.hpp"
#include "planners/ipc/strips_ground_writer.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/validator.hpp"

using corvid::external::SkeletonStream;
using corvid::planners::PlanStatus;

namespace {

const std::string kBlocks = std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample/blocks/";
const std::string kData = std::string(CORVID_SOURCE_DIR) + "/tests/ipc_planners/data/";

struct Loaded {
  corvid::pddl::Domain domain;
  corvid::pddl::Problem problem;
  corvid::task::GroundTask task;
};

Loaded load(const std::string& d, const std::string& p) {
  Loaded l;
  l.domain = corvid::pddl::parseDomainFile(d);
  l.problem = corvid::pddl::parseProblemFile(p, l.domain);
  l.task = corvid::translators::groundTask(l.domain, l.problem);
  return l;
}

void expectValid(const Loaded& l, const corvid::planners::Plan& plan) {
  std::vector<corvid::validate::PlanStep> steps;
  for (auto op : plan.steps) {
    corvid::validate::PlanStep s;
    s.action = l.task.operators[op].name;
    s.args = l.task.operators[op].args;
    steps.push_back(s);
  }
  auto v = corvid::validate::validatePlan(l.domain, l.problem, steps);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_DOUBLE_EQ(v.cost, plan.cost);
}

TEST(SkeletonStream, GivesKDistinctValidPlansInCostOrderWithAnOptimalPlanner) {
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  SkeletonStream stream(l.task, corvid::planners::makePlanner("astar(lmcut)"));
  auto plans = stream.take(6, {});
  ASSERT_EQ(plans.size(), 6u);
  std::set<std::vector<corvid::task::OperatorId>> distinct;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    expectValid(l, plans[k]);
    distinct.insert(plans[k].steps);
    if (k) {
      EXPECT_GE(plans[k].cost, plans[k - 1].cost) << "top-k order";
    }
  }
  EXPECT_EQ(distinct.size(), 6u);
  EXPECT_DOUBLE_EQ(plans[0].cost, 6);
  ASSERT_EQ(stream.calls().size(), 6u);
  EXPECT_EQ(stream.calls()[5].forbiddenPlans, 5);
  EXPECT_EQ(stream.calls()[0].planner, "astar(h=lmcut)");
}

TEST(SkeletonStream, ForbiddenPrefixesAreAvoided) {
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  SkeletonStream stream(l.task, corvid::planners::makePlanner("astar(lmcut)"));
  auto first = stream.next({});
  ASSERT_TRUE(first);
  std::vector<corvid::task::OperatorId> prefix(first->steps.begin(), first->steps.begin() + 2);
  stream.forbidPrefix(prefix);
  for (int k = 0; k < 4; ++k) {
    auto p = stream.next({});
    ASSERT_TRUE(p);
    expectValid(l, *p);
    ASSERT_GE(p->steps.size(), 2u);
    EXPECT_FALSE(p->steps[0] == prefix[0] && p->steps[1] == prefix[1])
        << "plan starts with the forbidden prefix";
  }
  EXPECT_EQ(stream.calls().back().forbiddenPrefixes, 1);
}

TEST(SkeletonStream, ReportsExhaustionWhenEveryPlanIsForbidden) {
  auto l = load(kData + "tokens-domain.pddl", kData + "tokens-one.pddl");
  SkeletonStream stream(l.task, corvid::planners::makePlanner("astar(blind)"));
  auto plans = stream.take(3, {});
  ASSERT_EQ(plans.size(), 1u);  // (use a) is the only plan
  EXPECT_EQ(l.task.operators[plans[0].steps[0]].str(), "(use a)");
  ASSERT_EQ(stream.calls().size(), 2u);
  EXPECT_EQ(stream.calls()[1].status, PlanStatus::kUnsolvable);
}

TEST(ForbidPlans, ExtensionsAndShorterPlansStayAllowed) {
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  SkeletonStream stream(l.task, corvid::planners::makePlanner("astar(lmcut)"));
  auto first = stream.next({});
  ASSERT_TRUE(first);
  auto f = corvid::external::forbidPlans(l.task, {first->steps}, {});
  // Replaying the forbidden plan in the reformulated task must end outside the goal.
  std::vector<bool> state(f.task.facts.size(), false);
  for (auto x : f.task.init) state[x] = true;
  for (auto op : first->steps) {
    int chosen = -1;
    for (int o = 0; o < f.task.numOperators(); ++o) {
      if (f.origin[o] != op) continue;
      bool ok = true;
      for (const auto& lit : f.task.operators[o].precondition) ok = ok && state[lit.fact] != lit.negated;
      if (ok) chosen = o;
    }
    ASSERT_GE(chosen, 0);
    std::vector<std::pair<int, bool>> ch;
    for (const auto& e : f.task.operators[chosen].effects) ch.push_back({e.fact, !e.del});
    for (auto& c : ch) if (!c.second) state[c.first] = false;
    for (auto& c : ch) if (c.second) state[c.first] = true;
  }
  bool goal = true;
  for (const auto& g : f.task.goal) goal = goal && state[g.fact] != g.negated;
  EXPECT_FALSE(goal) << "the forbidden plan still reaches the goal";
  EXPECT_EQ(f.origin.size(), f.task.operators.size());
  EXPECT_EQ(f.task.numOperators(), 2 * l.task.numOperators() + static_cast<int>(first->steps.size()));
}

TEST(SkeletonStream, WorksThroughAnExternalProcess) {
  const std::string corvid = std::string(CORVID_BINARY_DIR) + "/bin/corvid";
  if (corvid::external::findOnPath(corvid).empty()) GTEST_SKIP() << "corvid binary not built";
  corvid::external::registerExternalPlanners();
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  SkeletonStream stream(
      l.task, corvid::planners::makePlanner("external:" + corvid::external::shellQuote(corvid) +
                                            " plan {domain} {problem} --plan-file {plan} "
                                            "--planner 'astar(lmcut)'"));
  corvid::planners::Limits limits;
  limits.timeSeconds = 60;
  auto plans = stream.take(3, limits);
  ASSERT_EQ(plans.size(), 3u) << stream.calls().back().message;
  std::set<std::vector<corvid::task::OperatorId>> distinct;
  for (const auto& p : plans) {
    expectValid(l, p);
    distinct.insert(p.steps);
  }
  EXPECT_EQ(distinct.size(), 3u);
  EXPECT_DOUBLE_EQ(plans[0].cost, 6);
  for (const auto& c : stream.calls()) EXPECT_GT(c.seconds, 0);
}

TEST(SkeletonStream, WorksWithTheNpmStripsPlannerThroughItsGroundDialect) {
  const std::string module = std::string(CORVID_SOURCE_DIR) + "/scripts/strips-planner/node_modules/strips";
  if (corvid::external::findOnPath("node").empty() || !std::filesystem::exists(module))
    GTEST_SKIP() << "node or the npm strips package is missing";
  corvid::external::registerExternalPlanners();
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  SkeletonStream stream(l.task, corvid::planners::makePlanner("external:strips"));
  corvid::planners::Limits limits;
  limits.timeSeconds = 120;
  auto first = stream.next(limits);
  ASSERT_TRUE(first) << stream.calls().back().message;
  expectValid(l, *first);
  EXPECT_EQ(first->steps.size(), 6u);  // breadth-first: optimal in length
  std::vector<corvid::task::OperatorId> prefix(first->steps.begin(), first->steps.begin() + 1);
  stream.forbidPrefix(prefix);
  auto second = stream.next(limits);
  ASSERT_TRUE(second) << stream.calls().back().message;
  expectValid(l, *second);
  EXPECT_NE(second->steps[0], prefix[0]);
  EXPECT_EQ(stream.calls()[1].forbiddenPrefixes, 1);
  EXPECT_EQ(stream.calls()[1].planner, "external:strips");
}

TEST(StripsGroundWriter, OpensEveryActionWithTheTokenAndMapsPlansBack) {
  auto l = load(kData + "tokens-domain.pddl", kData + "tokens-one.pddl");
  // Streams write the reformulated task, whose operators are named o0, o1, ...
  auto f = corvid::external::forbidPlans(l.task, {}, {});
  std::string why;
  auto t = corvid::external::writeStripsGroundTask(f.task, &why);
  ASSERT_TRUE(t) << why;
  EXPECT_NE(t->domainText.find(":parameters (?x - object)\n    :precondition (and (tok ?x)"),
            std::string::npos)
      << t->domainText;
  EXPECT_NE(t->domainText.find(":effect (and (tok ?x)"), std::string::npos);
  EXPECT_EQ(t->domainText.find("-ground"), std::string::npos) << "hyphenated names";
  EXPECT_NE(t->problemText.find("(:objects t - object)"), std::string::npos);
  std::string name;
  std::vector<std::string> args;
  ASSERT_TRUE(t->mapStepBack("o0", {"t"}, &name, &args));
  EXPECT_EQ(name, "o0");
  EXPECT_TRUE(args.empty());
}

TEST(StripsGroundWriter, RefusesConditionalEffectsAndSaysSo) {
  auto l = load(kBlocks + "domain.pddl", kBlocks + "probBLOCKS-4-0.pddl");
  l.task.operators[0].effects[0].condition.push_back({0, false});
  std::string why;
  EXPECT_FALSE(corvid::external::writeStripsGroundTask(l.task, &why));
  EXPECT_NE(why.find("takes no conditional effects; operator " + l.task.operators[0].str()),
            std::string::npos)
      << why;
}

}  // namespace
