// Heuristic values computed by hand on tiny tasks (see hand_tasks.hpp), preferred
// operators, dead ends, and admissibility against uniform-cost search over all states.
#include <gtest/gtest.h>

#include <map>

#include "hand_tasks.hpp"
#include "planners/builtin_planner.hpp"
#include "planners/heuristics/lmcut_heuristic.hpp"
#include "planners/heuristics/relaxation_heuristic.hpp"
#include "planners/search/successor_generator.hpp"

namespace corvid::planners {
namespace {

Cost valueAtInit(const task::GroundTask& gt, const std::string& spec,
                 std::vector<task::OperatorId>* preferred = nullptr) {
  SearchTask t(gt);
  auto h = makeHeuristic(parseHeuristicSpec(spec), t);
  std::vector<Word> s(t.numWords());
  t.initialState(s.data());
  return h->evaluate(s.data(), preferred);
}

struct Expected {
  const char* task;
  Cost hmax, hadd, ff, lmcut, blind;
};

TEST(Heuristics, HandComputedValuesAtTheInitialState) {
  std::map<std::string, task::GroundTask> tasks;
  for (auto& ht : testing::handTasks()) tasks[ht.name] = ht.task;
  const Expected cases[] = {
      {"chain", 4, 6, 4, 4, 1},   {"shared", 4, 7, 7, 6, 3}, {"elevator", 3, 3, 3, 3, 1},
      {"blocked", 1, 1, 1, 1, 1}, {"bits6", 2, 7, 7, 7, 1},  {"token", 1, 2, 2, 2, 1},
  };
  for (const auto& c : cases) {
    const auto& gt = tasks.at(c.task);
    EXPECT_EQ(valueAtInit(gt, "hmax"), c.hmax) << c.task;
    EXPECT_EQ(valueAtInit(gt, "hadd"), c.hadd) << c.task;
    EXPECT_EQ(valueAtInit(gt, "ff"), c.ff) << c.task;
    EXPECT_EQ(valueAtInit(gt, "lmcut"), c.lmcut) << c.task;
    EXPECT_EQ(valueAtInit(gt, "blind"), c.blind) << c.task;  // cheapest operator
  }
}

TEST(Heuristics, AxiomsAreZeroCostRelaxedOperators) {
  auto gt = testing::axiomTask();
  // Relaxed: a = 1, b = 1, d = 1 (axiom), nd true in the state, g = 2 by the shortcut.
  EXPECT_EQ(valueAtInit(gt, "hmax"), 2);
  EXPECT_EQ(valueAtInit(gt, "hadd"), 3);
  EXPECT_EQ(valueAtInit(gt, "ff"), 2);
  Cost lm = valueAtInit(gt, "lmcut");
  EXPECT_GE(lm, 2);
  EXPECT_LE(lm, 3);
}

TEST(Heuristics, CostTypesChangeTheOperatorPrices) {
  auto gt = testing::chainTask();
  EXPECT_EQ(valueAtInit(gt, "hadd(cost=one)"), 3);      // p1 1, p2 1 (o2), g 1+1+1
  EXPECT_EQ(valueAtInit(gt, "ff(cost=plusone)"), 7);    // o4 2 + o1 3 + o3 2
}

TEST(Heuristics, FFPrefersTheApplicableRelaxedPlanOperators) {
  std::vector<task::OperatorId> preferred;
  EXPECT_EQ(valueAtInit(testing::chainTask(), "ff", &preferred), 4);
  EXPECT_EQ(preferred, std::vector<task::OperatorId>{0});  // o1 only: o3, o4 need p1
  preferred.clear();
  valueAtInit(testing::sharedTask(), "ff", &preferred);
  std::sort(preferred.begin(), preferred.end());
  EXPECT_EQ(preferred, (std::vector<task::OperatorId>{0, 1}));
}

TEST(Heuristics, RelaxedUnreachableGoalIsADeadEnd) {
  testing::TaskBuilder b;
  b.op("a", {"x"}, {"y"});
  b.init({"y"});
  b.goal({"x"});
  for (const char* h : {"hmax", "hadd", "ff", "lmcut"})
    EXPECT_EQ(valueAtInit(b.task(), h), Heuristic::kDeadEnd) << h;
}

// Exact goal distances of every reachable state by Dijkstra over the explicit state space.
std::map<std::vector<Word>, Cost> goalDistances(const SearchTask& t, const SuccessorGenerator& g) {
  std::map<std::vector<Word>, std::vector<std::pair<std::vector<Word>, Cost>>> preds;
  std::vector<std::vector<Word>> stack;
  std::vector<Word> s(t.numWords());
  t.initialState(s.data());
  std::map<std::vector<Word>, bool> seen{{s, true}};
  stack.push_back(s);
  while (!stack.empty()) {
    auto cur = stack.back();
    stack.pop_back();
    std::vector<task::OperatorId> ops;
    g.applicable(cur.data(), ops);
    for (auto o : ops) {
      std::vector<Word> next(t.numWords());
      t.apply(cur.data(), o, next.data());
      preds[next].push_back({cur, t.cost(o)});
      if (seen.emplace(next, true).second) stack.push_back(next);
    }
  }
  std::map<std::vector<Word>, Cost> dist;
  std::vector<std::pair<Cost, std::vector<Word>>> heap;
  for (auto& [st, _] : seen)
    if (t.isGoal(st.data())) heap.push_back({0, st});
  std::make_heap(heap.begin(), heap.end(), std::greater<>());
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    auto [d, st] = heap.back();
    heap.pop_back();
    if (dist.count(st)) continue;
    dist[st] = d;
    for (auto& [p, c] : preds[st])
      if (!dist.count(p)) {
        heap.push_back({d + c, p});
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
  }
  for (auto& [st, _] : seen)
    if (!dist.count(st)) dist[st] = kInfiniteCost;
  return dist;
}

TEST(Heuristics, AdmissibleOnEveryReachableStateOfTheHandTasks) {
  for (auto& ht : testing::handTasks()) {
    SearchTask t(ht.task);
    SuccessorGenerator g(ht.task);
    auto dist = goalDistances(t, g);
    for (const char* spec : {"blind", "hmax", "lmcut"}) {
      auto h = makeHeuristic(parseHeuristicSpec(spec), t);
      for (auto& [st, d] : dist) {
        Cost v = h->evaluate(st.data(), nullptr);
        if (v == Heuristic::kDeadEnd) {
          EXPECT_EQ(d, kInfiniteCost) << ht.name << " " << spec << " unsafe dead end";
        } else if (d < kInfiniteCost) {
          EXPECT_LE(v, d) << ht.name << " " << spec;
        }
      }
    }
  }
}

}  // namespace
}  // namespace corvid::planners
