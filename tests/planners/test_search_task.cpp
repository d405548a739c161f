// State packing, operator application (conditional effects, add-after-delete), axioms and
// the successor generator, checked against the literal PDDL semantics.
#include <gtest/gtest.h>

#include <algorithm>

#include "hand_tasks.hpp"
#include "planners/search/search_task.hpp"
#include "planners/search/state_registry.hpp"
#include "planners/search/successor_generator.hpp"

namespace corvid::planners {
namespace {

using testing::TaskBuilder;

std::vector<Word> stateOf(const SearchTask& t, const std::vector<task::FactId>& facts) {
  std::vector<Word> s(t.numWords(), 0);
  for (auto f : facts) setFact(s.data(), f);
  return s;
}

TEST(SearchTask, ConditionsAreEvaluatedInTheOldStateAndAddWins) {
  TaskBuilder b;
  auto o = b.op("o", {}, {});
  b.conditional(o, {"p"}, "q");
  b.conditional(o, {"q"}, "-p");  // q is false before: must not fire
  b.conditional(o, {"p"}, "-r");
  b.conditional(o, {}, "r");      // add wins over the conditional delete
  b.init({"p", "r"});
  b.goal({"q"});
  SearchTask t(b.task());
  auto s = stateOf(t, {b.id("p"), b.id("r")});
  std::vector<Word> out(t.numWords());
  t.apply(s.data(), o, out.data());
  EXPECT_TRUE(testFact(out.data(), b.id("p")));
  EXPECT_TRUE(testFact(out.data(), b.id("q")));
  EXPECT_TRUE(testFact(out.data(), b.id("r")));
  EXPECT_TRUE(t.isGoal(out.data()));
}

TEST(SearchTask, ToggleByConditionalEffects) {
  TaskBuilder b;
  auto o = b.op("toggle", {}, {});
  b.conditional(o, {"on"}, "-on");
  b.conditional(o, {"!on"}, "on");
  b.init({});
  b.goal({"on"});
  SearchTask t(b.task());
  std::vector<Word> s(t.numWords()), a(t.numWords()), c(t.numWords());
  t.initialState(s.data());
  t.apply(s.data(), o, a.data());
  EXPECT_TRUE(testFact(a.data(), b.id("on")));
  t.apply(a.data(), o, c.data());
  EXPECT_FALSE(testFact(c.data(), b.id("on")));
}

TEST(SearchTask, StratifiedAxiomsFollowTheBasicFacts) {
  auto gt = testing::axiomTask();
  SearchTask t(gt);
  std::vector<Word> s(t.numWords());
  t.initialState(s.data());
  auto fid = [&](const std::string& n) {
    for (int i = 0; i < gt.numFacts(); ++i)
      if (gt.facts[i].predicate == n) return i;
    return -1;
  };
  EXPECT_FALSE(testFact(s.data(), fid("d")));
  EXPECT_TRUE(testFact(s.data(), fid("nd")));
  setFact(s.data(), fid("a"));
  setFact(s.data(), fid("b"));
  t.evaluateAxioms(s.data());
  EXPECT_TRUE(testFact(s.data(), fid("d")));
  EXPECT_FALSE(testFact(s.data(), fid("nd")));
  clearFact(s.data(), fid("b"));
  t.evaluateAxioms(s.data());
  EXPECT_FALSE(testFact(s.data(), fid("d")));
  EXPECT_TRUE(testFact(s.data(), fid("nd")));
}

TEST(SearchTask, RecursiveAxiomsReachTheirFixpoint) {
  // reach(x) <- at(x); reach(y) <- reach(x), edge(x,y) for a chain of 70 nodes (two words).
  TaskBuilder b;
  const int n = 70;
  for (int i = 0; i < n; ++i) b.fact("reach" + std::to_string(i), true);
  b.axiom("reach0", {"at0"}, 0);
  for (int i = 1; i < n; ++i)
    b.axiom("reach" + std::to_string(i), {"reach" + std::to_string(i - 1)}, 0);
  b.op("noop", {}, {"at0"});
  b.init({});
  b.goal({"reach69"});
  SearchTask t(b.task());
  std::vector<Word> s(t.numWords()), out(t.numWords());
  t.initialState(s.data());
  EXPECT_FALSE(t.isGoal(s.data()));
  t.apply(s.data(), 0, out.data());
  EXPECT_TRUE(t.isGoal(out.data()));
  EXPECT_GE(t.numWords(), 2);
}

TEST(SuccessorGenerator, AgreesWithTestingEveryOperator) {
  for (auto& ht : testing::handTasks()) {
    SearchTask t(ht.task);
    SuccessorGenerator gen(ht.task);
    const int n = ht.task.numFacts();
    ASSERT_LE(n, 16) << ht.name;
    for (int mask = 0; mask < (1 << n); ++mask) {
      std::vector<Word> s(t.numWords(), 0);
      for (int f = 0; f < n; ++f)
        if (mask >> f & 1) setFact(s.data(), f);
      std::vector<task::OperatorId> got, want;
      gen.applicable(s.data(), got);
      for (int o = 0; o < t.numOperators(); ++o)
        if (t.applicable(s.data(), o)) want.push_back(o);
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want) << ht.name << " state " << mask;
    }
  }
}

TEST(StateRegistry, StoresEachStateOnce) {
  StateRegistry r(3);
  std::vector<Word> s(3);
  for (int i = 0; i < 5000; ++i) {
    s = {Word(i), Word(i) * 7, Word(i % 3)};
    auto [id, isNew] = r.insert(s.data());
    EXPECT_TRUE(isNew);
    EXPECT_EQ(id, i);
  }
  for (int i = 0; i < 5000; i += 7) {
    s = {Word(i), Word(i) * 7, Word(i % 3)};
    auto [id, isNew] = r.insert(s.data());
    EXPECT_FALSE(isNew);
    EXPECT_EQ(id, i);
    EXPECT_TRUE(std::equal(s.begin(), s.end(), r.state(id)));
  }
  EXPECT_EQ(r.size(), 5000);
}

}  // namespace
}  // namespace corvid::planners
