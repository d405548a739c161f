// The planners on the IPC sample tasks: A* with each admissible heuristic reproduces the
// proven optimal costs (fast tasks; the rest are in scripts/bench-planners.py), every plan
// validates with the lifted-task validator, admissible heuristics never exceed the true
// remaining cost along an optimal plan.
#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>

#include "common/diagnostics.hpp"
#include "ipc_sample.hpp"
#include "planners/builtin_planner.hpp"
#include "planners/plan_text.hpp"
#include "translators/validate/validator.hpp"

namespace corvid::planners {
namespace {

using testing::SampleTask;

PlanResult solve(const task::GroundTask& gt, const std::string& spec, double seconds = 60) {
  auto p = makePlanner(spec);
  PlanningInput in;
  in.task = &gt;
  Limits l;
  l.timeSeconds = seconds;
  return p->solve(in, l);
}

/// Validates with the front end's validator (lifted semantics), returns its cost.
double validated(const SampleTask& t, const task::GroundTask& gt, const Plan& plan) {
  std::string path = ::testing::TempDir() + "corvid_plan_" + std::to_string(::getpid());
  writeFileAtomic(path, planText(gt, plan));
  auto r = validate::validatePlanFiles(t.domainFile, t.problemFile, path);
  std::remove(path.c_str());
  EXPECT_TRUE(r.valid) << t.domain << "/" << t.problem << ": " << r.message;
  return r.cost;
}

struct OptimalCase {
  const char* domain;
  const char* problem;
  const char* heuristics;  // comma-separated admissible heuristics to try
};

// Each solved by A* in well under a second per heuristic in Release.
const OptimalCase kOptimalCases[] = {
    {"blocks", "probBLOCKS-4-0.pddl", "blind,hmax,lmcut"},
    {"blocks", "probBLOCKS-5-0.pddl", "blind,hmax,lmcut"},
    {"blocks", "probBLOCKS-6-0.pddl", "hmax,lmcut"},
    {"gripper", "prob01.pddl", "blind,hmax,lmcut"},
    {"gripper", "prob02.pddl", "blind,hmax,lmcut"},
    {"logistics00", "probLOGISTICS-4-0.pddl", "hmax,lmcut"},
    {"logistics00", "probLOGISTICS-5-0.pddl", "lmcut"},
    {"miconic", "s3-0.pddl", "blind,hmax,lmcut"},
    {"miconic", "s5-0.pddl", "lmcut"},
    {"miconic-simpleadl", "s3-0.pddl", "blind,hmax,lmcut"},
    {"depot", "p01.pddl", "hmax,lmcut"},
    {"satellite", "p01-pfile1.pddl", "blind,hmax,lmcut"},
    {"satellite", "p02-pfile2.pddl", "lmcut"},
    {"philosophers", "p01-phil2.pddl", "blind,hmax,lmcut"},
    {"sokoban-sat08-strips", "p01.pddl", "blind,hmax,lmcut"},
    {"elevators-sat08-strips", "p01.pddl", "lmcut"},
};

TEST(IpcSample, AStarWithAdmissibleHeuristicsReproducesOptimalCosts) {
  for (const auto& c : kOptimalCases) {
    SampleTask t = testing::sampleTask(c.domain, c.problem);
    ASSERT_GT(t.optimalCost, 0) << c.domain << "/" << c.problem << " not in the CSV";
    const auto& gt = testing::grounded(t);
    std::string list = c.heuristics;
    for (size_t pos = 0; pos < list.size();) {
      size_t end = list.find(',', pos);
      if (end == std::string::npos) end = list.size();
      std::string h = list.substr(pos, end - pos);
      pos = end + 1;
      PlanResult r = solve(gt, "astar(" + h + ")");
      ASSERT_EQ(r.status, PlanStatus::kSolved) << c.domain << "/" << c.problem << " " << h;
      EXPECT_DOUBLE_EQ(r.best()->cost, t.optimalCost) << c.domain << "/" << c.problem << " " << h;
      EXPECT_DOUBLE_EQ(validated(t, gt, *r.best()), t.optimalCost);
    }
  }
}

const std::pair<const char*, const char*> kAllTasks[] = {
    {"blocks", "probBLOCKS-4-0.pddl"},        {"blocks", "probBLOCKS-4-1.pddl"},
    {"blocks", "probBLOCKS-5-0.pddl"},        {"blocks", "probBLOCKS-6-0.pddl"},
    {"blocks", "probBLOCKS-7-0.pddl"},        {"blocks", "probBLOCKS-8-0.pddl"},
    {"depot", "p01.pddl"},                    {"depot", "p02.pddl"},
    {"elevators-sat08-strips", "p01.pddl"},   {"elevators-sat08-strips", "p02.pddl"},
    {"elevators-sat08-strips", "p03.pddl"},   {"gripper", "prob01.pddl"},
    {"gripper", "prob02.pddl"},               {"gripper", "prob03.pddl"},
    {"gripper", "prob04.pddl"},               {"gripper", "prob05.pddl"},
    {"logistics00", "probLOGISTICS-4-0.pddl"}, {"logistics00", "probLOGISTICS-4-1.pddl"},
    {"logistics00", "probLOGISTICS-5-0.pddl"}, {"logistics00", "probLOGISTICS-6-0.pddl"},
    {"miconic", "s1-0.pddl"},                 {"miconic", "s2-0.pddl"},
    {"miconic", "s3-0.pddl"},                 {"miconic", "s4-0.pddl"},
    {"miconic", "s5-0.pddl"},                 {"miconic-simpleadl", "s1-0.pddl"},
    {"miconic-simpleadl", "s2-0.pddl"},       {"miconic-simpleadl", "s3-0.pddl"},
    {"philosophers", "p01-phil2.pddl"},       {"philosophers", "p02-phil3.pddl"},
    {"philosophers", "p03-phil4.pddl"},       {"satellite", "p01-pfile1.pddl"},
    {"satellite", "p02-pfile2.pddl"},         {"satellite", "p03-pfile3.pddl"},
    {"satellite", "p04-pfile4.pddl"},         {"sokoban-sat08-strips", "p01.pddl"},
    {"sokoban-sat08-strips", "p02.pddl"},
};

TEST(IpcSample, SatisficingPlansValidateAndNeverBeatTheOptimum) {
  for (const char* spec :
       {"lazy-gbfs(ff(cost=one),preferred=true)", "eager-gbfs(ff(cost=one),preferred=true)"})
    for (const auto& [d, p] : kAllTasks) {
      SampleTask t = testing::sampleTask(d, p);
      const auto& gt = testing::grounded(t);
      PlanResult r = solve(gt, spec, 20);
      ASSERT_EQ(r.status, PlanStatus::kSolved) << d << "/" << p << " " << spec << ": " << r.message;
      double cost = validated(t, gt, *r.best());
      EXPECT_DOUBLE_EQ(cost, r.best()->cost) << d << "/" << p;
      if (t.optimalCost > 0) {
        EXPECT_GE(cost, t.optimalCost) << d << "/" << p;
      }
    }
}

TEST(IpcSample, AdmissibleHeuristicsNeverExceedTheRemainingOptimalCost) {
  for (const auto& c : kOptimalCases) {
    SampleTask t = testing::sampleTask(c.domain, c.problem);
    const auto& gt = testing::grounded(t);
    PlanResult r = solve(gt, "astar(lmcut)");
    ASSERT_EQ(r.status, PlanStatus::kSolved);
    SearchTask st(gt);
    std::vector<std::unique_ptr<Heuristic>> hs;
    for (const char* h : {"blind", "hmax", "lmcut"})
      hs.push_back(makeHeuristic(parseHeuristicSpec(h), st));
    std::vector<Word> s(st.numWords()), next(st.numWords());
    st.initialState(s.data());
    Cost remaining = 0;
    for (auto op : r.best()->steps) remaining += st.cost(op);
    // Along an optimal plan the suffix cost is the true goal distance h*.
    for (size_t i = 0; i <= r.best()->steps.size(); ++i) {
      for (auto& h : hs) EXPECT_LE(h->evaluate(s.data(), nullptr), remaining) << c.domain;
      if (i == r.best()->steps.size()) break;
      auto op = r.best()->steps[i];
      st.apply(s.data(), op, next.data());
      s.swap(next);
      remaining -= st.cost(op);
    }
    EXPECT_EQ(remaining, 0);
    EXPECT_TRUE(st.isGoal(s.data()));
  }
}

TEST(IpcSample, AnytimeImprovesGripperToItsOptimum) {
  SampleTask t = testing::sampleTask("gripper", "prob02.pddl");
  const auto& gt = testing::grounded(t);
  PlanResult r = solve(gt, "anytime(ff)", 30);
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_DOUBLE_EQ(r.best()->cost, t.optimalCost);
  for (const auto& p : r.plans) validated(t, gt, p);
  EXPECT_NE(r.message.find("optimal"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace corvid::planners
