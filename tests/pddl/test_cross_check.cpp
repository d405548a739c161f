// End-to-end check of grounding and validation against each other and against the IPC
// optima: a uniform-cost search on the grounded task must reach the optimal cost of
// optimal-costs.csv, and its plan must validate on the lifted task with that same cost.

#include <gtest/gtest.h>

#include "ground_search.hpp"
#include "task_files.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/validator.hpp"

namespace corvid {
namespace {

std::vector<validate::PlanStep> toSteps(const task::GroundTask& t, const std::vector<task::OperatorId>& plan) {
  std::vector<validate::PlanStep> steps;
  for (auto id : plan) {
    validate::PlanStep s;
    s.action = t.operators[id].name;
    s.args = t.operators[id].args;
    s.argWhere.resize(s.args.size());
    steps.push_back(s);
  }
  return steps;
}

/// Tasks small enough for blind uniform-cost search in well under a second each.
const std::pair<const char*, const char*> kSmall[] = {
    {"blocks", "probBLOCKS-4-0.pddl"},      {"blocks", "probBLOCKS-4-1.pddl"},
    {"blocks", "probBLOCKS-5-0.pddl"},      {"gripper", "prob01.pddl"},
    {"gripper", "prob02.pddl"},             {"miconic", "s1-0.pddl"},
    {"miconic", "s2-0.pddl"},               {"miconic", "s3-0.pddl"},
    {"miconic", "s4-0.pddl"},               {"miconic-simpleadl", "s1-0.pddl"},
    {"miconic-simpleadl", "s2-0.pddl"},     {"miconic-simpleadl", "s3-0.pddl"},
    {"philosophers", "p01-phil2.pddl"},     {"philosophers", "p02-phil3.pddl"},
    {"philosophers", "p03-phil4.pddl"},     {"satellite", "p01-pfile1.pddl"},
    {"depot", "p01.pddl"},                  {"sokoban-sat08-strips", "p01.pddl"},
};

TEST(PddlCrossCheck, OptimalCostsAndLiftedValidation) {
  auto optimal = testing::optimalCosts();
  for (auto [dom, prob] : kSmall) {
    SCOPED_TRACE(std::string(dom) + "/" + prob);
    std::string dir = testing::sampleDir() + "/" + dom + "/";
    pddl::Domain d = pddl::parseDomainFile(dir + "domain.pddl");
    pddl::Problem p = pddl::parseProblemFile(dir + prob, d);
    task::GroundTask g = translators::groundTask(d, p);
    testing::SearchResult r = testing::uniformCostSearch(g, 2000000);
    ASSERT_TRUE(r.solved) << "expanded " << r.expanded;
    ASSERT_TRUE(optimal.count({dom, prob}));
    EXPECT_DOUBLE_EQ(r.cost, (optimal[{dom, prob}]));
    validate::ValidationResult v = validate::validatePlan(d, p, toSteps(g, r.plan));
    EXPECT_TRUE(v.valid) << v.message;
    EXPECT_DOUBLE_EQ(v.cost, r.cost);
    EXPECT_EQ(v.message, "Plan valid, cost " + validate::formatCost(r.cost));
  }
}

}  // namespace
}  // namespace corvid
