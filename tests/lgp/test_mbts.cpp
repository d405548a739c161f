// Search logic of MBTS against a deterministic evaluator: pruning, generalisation of
// infeasibility, ordering, N solutions, determinism across thread counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "lgp/bound_batch.hpp"
#include "lgp/fixed_skeleton.hpp"
#include "lgp/goal_distance.hpp"
#include "lgp/mbts.hpp"
#include "lgp/symbolic_state.hpp"

namespace corvid::lgp {
namespace {

using pathopt::BoundLevel;

/// Appends a ground operator with unconditional adds, its skeleton step (no mode effects),
/// its frames (`args`, or the name when it has none) and symbolic cost 0.1.
void addOperator(LgpTask& t, const std::string& name, const std::vector<std::string>& args,
                 const std::vector<task::Literal>& pre, const std::vector<task::FactId>& add) {
  task::Operator o;
  o.name = name;
  o.args = args;
  o.precondition = pre;
  for (auto f : add) o.effects.push_back({{}, f, false});
  t.symbolic.operators.push_back(o);
  pathopt::SkeletonStep s;
  s.action = name;
  s.args = args;
  t.steps.push_back(s);
  t.relatedFrames.push_back(args.empty() ? std::vector<std::string>{name} : args);
  t.stepCost.push_back(0.1);
}

/// Two grippers g, h; a tool; a ball out of reach until the tool pulls it.
/// Facts: 0 tool-held, 1 ball-near, 2 ball-held, 3 g-busy.
LgpTask makeTask() {
  LgpTask t;
  auto& g = t.symbolic;
  for (const char* f : {"tool-held", "ball-near", "ball-held", "g-busy"})
    g.facts.push_back({f, {}, false});
  auto op = [&](std::string name, std::vector<std::string> args,
                std::vector<task::Literal> pre, std::vector<task::FactId> add) {
    addOperator(t, name, args, pre, add);
  };
  op("grasp", {"h", "tool"}, {{0, true}}, {0});               // 0
  op("pull", {"tool", "ball"}, {{0, false}, {1, true}}, {1});  // 1
  op("grasp", {"g", "ball"}, {{2, true}, {3, true}}, {2, 3});  // 2
  op("wave", {"h"}, {}, {});                                   // 3
  g.goal = {{2, false}};
  t.goalText = {"(ball-held)"};
  return t;
}

bool graspsBallOnlyAfterPull(const std::vector<pathopt::SkeletonStep>& steps) {
  bool pulled = false;
  for (const auto& s : steps) {
    if (s.action == "pull") pulled = true;
    if (s.action == "grasp" && s.args[1] == "ball" && !pulled) return false;
  }
  return true;
}

/// grasp g ball is feasible only after the pull; cost = 1 per step plus a per-level offset,
/// plus a seed-dependent jitter at P3 (so that determinism tests see the seed).
class TableEvaluator : public BoundEvaluator {
 public:
  struct Log {
    std::mutex mutex;
    std::multiset<std::string> calls;
  };
  explicit TableEvaluator(Log* log = nullptr) : log_(log) {}
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      Log* log;
      explicit W(Log* l) : log(l) {}
      BoundOutcome evaluate(const BoundJob& job) override {
        const auto& steps = job.skeleton->steps;
        std::string text = skeletonText(*job.skeleton);
        if (log) {
          std::lock_guard<std::mutex> lock(log->mutex);
          log->calls.insert(std::to_string(static_cast<int>(job.level)) + " " + text);
        }
        BoundOutcome o;
        o.feasible = graspsBallOnlyAfterPull(steps);
        o.cost = static_cast<double>(steps.size());
        for (const auto& s : steps)
          if (s.action == "wave") o.cost += 5;
        o.cost += 0.01 * static_cast<int>(job.level);
        if (job.level == BoundLevel::kPath) o.cost += 1e-6 * static_cast<double>(job.seed % 1000);
        o.status = o.feasible ? "converged" : "infeasible";
        return o;
      }
    };
    return std::make_unique<W>(log_);
  }

 private:
  Log* log_;
};

SearchOptions quietOptions() {
  SearchOptions o;
  o.timeLimit = 30;
  o.maxDepth = 4;
  o.threads = 1;
  return o;
}

/// The records of one level, in merge order: "skeleton+cost" or "skeleton-" per line.
std::string levelTrace(const SearchResult& r, int level, bool withStatus = false) {
  std::string out;
  for (const auto& rec : r.records)
    if (rec.level == level)
      out += rec.skeleton + (rec.feasible ? "+" : "-") + std::to_string(rec.cost) +
             (withStatus ? " " + rec.status : "") + "\n";
  return out;
}

std::string solutionTrace(const SearchResult& r) {
  std::string out;
  for (const auto& s : r.solutions) out += "S" + skeletonText(s.skeleton) + std::to_string(s.cost) + "\n";
  return out;
}

/// One of the two is a prefix of the other: runs cut at different moments agree up to it.
/// The lines of `text`, sorted: for levels whose records follow the clock.
std::string sortedLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t eol = text.find('\n', at);
    if (eol == std::string::npos) eol = text.size();
    lines.push_back(text.substr(at, eol - at));
    at = eol + 1;
  }
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

/// P1 in merge order; P2, P3 and the solutions as sets.
std::string searchTrace(const SearchResult& r, bool withStatus = false) {
  return levelTrace(r, 1, withStatus) + "--\n" + sortedLines(levelTrace(r, 2, withStatus)) +
         "--\n" + sortedLines(levelTrace(r, 3, withStatus)) + "--\n" +
         sortedLines(solutionTrace(r));
}

bool prefixConsistent(const std::string& a, const std::string& b) {
  return a.size() <= b.size() ? b.compare(0, a.size(), a) == 0 : a.compare(0, b.size(), b) == 0;
}

TEST(Mbts, FindsThePullSkeletonFirst) {
  LgpTask t = makeTask();
  TableEvaluator ev;
  SearchOptions o = quietOptions();
  o.solutions = 1;
  SearchResult r = solveMbts(t, ev, o);
  ASSERT_EQ(r.status, SearchStatus::kSolutions);
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_EQ(skeletonText(r.solutions[0].skeleton), "(grasp h tool) (pull tool ball) (grasp g ball)");
  EXPECT_NEAR(r.solutions[0].cost, 3.03, 1e-3);
  EXPECT_NEAR(r.solutions[0].boundCost[0], 3.01, 1e-9);
  EXPECT_NEAR(r.solutions[0].boundCost[1], 3.02, 1e-9);
  EXPECT_NEAR(r.solutions[0].symbolicCost, 0.3, 1e-9);
}

TEST(Mbts, InfeasibleP1PrunesSubtreeAndStopsBeforeP2) {
  LgpTask t = makeTask();
  TableEvaluator::Log log;
  TableEvaluator ev(&log);
  SearchOptions o = quietOptions();
  o.solutions = 100;
  SearchResult r = solveMbts(t, ev, o);
  EXPECT_EQ(r.status, SearchStatus::kExhausted);
  // A terminal that failed P1 never reaches P2.
  EXPECT_EQ(log.calls.count("1 (grasp g ball)"), 1u);
  EXPECT_EQ(log.calls.count("2 (grasp g ball)"), 0u);
  for (const auto& rec : r.records) {
    if (rec.level > 1) {
      EXPECT_NE(rec.skeleton.find("pull"), std::string::npos) << rec.skeleton;
    }
  }
}

TEST(Mbts, InfeasibilityGeneralisesToSiblingsUntilAFrameIsTouched) {
  LgpTask t = makeTask();
  TableEvaluator::Log withLog, withoutLog;
  SearchOptions o = quietOptions();
  o.solutions = 100;
  SearchResult with = solveMbts(t, TableEvaluator(&withLog), o);
  o.generalise = false;
  SearchResult without = solveMbts(t, TableEvaluator(&withoutLog), o);
  // (grasp h tool) touches neither g nor ball: the literal from the root cuts the grasp there.
  EXPECT_EQ(withLog.calls.count("1 (grasp h tool) (grasp g ball)"), 0u);
  EXPECT_EQ(withoutLog.calls.count("1 (grasp h tool) (grasp g ball)"), 1u);
  EXPECT_EQ(withLog.calls.count("1 (wave h) (grasp g ball)"), 0u);
  // The pull touches the ball: the literal ends there and the grasp is evaluated (feasible).
  EXPECT_EQ(withLog.calls.count("1 (grasp h tool) (pull tool ball) (grasp g ball)"), 1u);
  EXPECT_GT(with.stats.generalisedPruned, 0);
  EXPECT_EQ(without.stats.generalisedPruned, 0);
  EXPECT_LT(with.stats.bounds[0], without.stats.bounds[0]);
  EXPECT_EQ(with.solutions.size(), without.solutions.size());
}

TEST(Mbts, CollectsNSolutionsRankedByCost) {
  LgpTask t = makeTask();
  TableEvaluator ev;
  SearchOptions o = quietOptions();
  o.solutions = 3;
  SearchResult r = solveMbts(t, ev, o);
  ASSERT_EQ(r.status, SearchStatus::kSolutions);
  ASSERT_EQ(r.solutions.size(), 3u);
  std::set<std::string> distinct;
  for (const auto& s : r.solutions) distinct.insert(skeletonText(s.skeleton));
  EXPECT_EQ(distinct.size(), 3u);
  auto rank = r.ranking();
  for (std::size_t i = 1; i < rank.size(); ++i)
    EXPECT_LE(r.solutions[rank[i - 1]].cost, r.solutions[rank[i]].cost);
  EXPECT_EQ(skeletonText(r.solutions[rank[0]].skeleton),
            "(grasp h tool) (pull tool ball) (grasp g ball)");
  for (std::size_t i = 1; i < r.solutions.size(); ++i)
    EXPECT_LE(r.solutions[i - 1].time, r.solutions[i].time);
}

TEST(Mbts, ExhaustsTheDepthLimitedTree) {
  LgpTask t = makeTask();
  TableEvaluator ev;
  SearchOptions o = quietOptions();
  o.solutions = 1000;
  o.maxDepth = 4;
  SearchResult r = solveMbts(t, ev, o);
  EXPECT_EQ(r.status, SearchStatus::kExhausted);
  // Goal skeletons of length <= 4 containing grasp h tool, pull, grasp g ball in order, plus
  // at most one wave anywhere (before the final grasp): 1 + 3 = 4.
  EXPECT_EQ(r.solutions.size(), 4u);
  for (const auto& s : r.solutions) EXPECT_LE(s.skeleton.steps.size(), 4u);
}

TEST(Mbts, DeterministicAcrossThreadCounts) {
  LgpTask t = makeTask();
  // Exhausting the tree: the same P1 sequence, and the same P2/P3 outcomes and solutions.
  std::vector<std::string> full;
  // Stopping at 2 solutions: the P1 sequences agree up to where the runs were cut.
  std::vector<SearchResult> cut;
  for (int threads : {1, 2, 4}) {
    SearchOptions o = quietOptions();
    o.threads = threads;
    o.seed = 7;
    o.solutions = 1000;
    SearchResult r = solveMbts(t, TableEvaluator(), o);
    EXPECT_EQ(r.status, SearchStatus::kExhausted);
    full.push_back(searchTrace(r));
    o.solutions = 2;
    cut.push_back(solveMbts(t, TableEvaluator(), o));
    EXPECT_EQ(cut.back().solutions.size(), 2u);
  }
  EXPECT_EQ(full[0], full[1]);
  EXPECT_EQ(full[0], full[2]);
  for (std::size_t k = 1; k < cut.size(); ++k)
    EXPECT_TRUE(prefixConsistent(levelTrace(cut[0], 1), levelTrace(cut[k], 1)));

  SearchOptions o = quietOptions();
  o.solutions = 1000;
  o.seed = 8;
  SearchResult other = solveMbts(t, TableEvaluator(), o);
  EXPECT_NE(full[0], searchTrace(other)) << "the seed reaches the evaluator";
}

TEST(Mbts, ChildProcessesGiveTheSameSearchAsThreads) {
  LgpTask t = makeTask();
  std::vector<std::string> runs;
  for (bool processes : {false, true}) {
    TableEvaluator ev;
    SearchOptions o = quietOptions();
    o.solutions = 1000;
    o.threads = 2;
    o.processes = processes;
    SearchResult r = solveMbts(t, ev, o);
    runs.push_back(searchTrace(r, true));
    EXPECT_EQ(r.solutions.size(), 4u);
  }
  EXPECT_EQ(runs[0], runs[1]);
}

/// P2 hands a token (its own cost) to P3 as warmStart; P3 is feasible only with the token of
/// the P2 that the search recorded for the node, and its cost carries the token. A P3 that
/// re-solved its P2, or got none (as through a pipe), is infeasible.
class WarmStartEvaluator : public BoundEvaluator {
 public:
  explicit WarmStartEvaluator(double slowPathSeconds = 0, std::string slowSkeleton = "")
      : slowPathSeconds_(slowPathSeconds), slowSkeleton_(std::move(slowSkeleton)) {}
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      double slow;
      std::string slowSkeleton;
      W(double s, std::string k) : slow(s), slowSkeleton(std::move(k)) {}
      BoundOutcome evaluate(const BoundJob& job) override {
        BoundOutcome o = TableEvaluator().makeWorker()->evaluate(job);
        if (job.level == BoundLevel::kSequence && o.feasible)
          o.warmStart = std::make_shared<const double>(o.cost);
        if (job.level == BoundLevel::kPath) {
          if (slow > 0 && skeletonText(*job.skeleton) == slowSkeleton)
            std::this_thread::sleep_for(std::chrono::duration<double>(slow));
          const double* token = job.previous && job.previous->warmStart
                                    ? static_cast<const double*>(job.previous->warmStart.get())
                                    : nullptr;
          o.feasible = token != nullptr && *token == job.previous->cost;
          o.cost = token ? *token + 1000 : -1;
          o.status = token ? "converged" : "no warm start";
        }
        return o;
      }
    };
    return std::make_unique<W>(slowPathSeconds_, slowSkeleton_);
  }

 private:
  double slowPathSeconds_;
  std::string slowSkeleton_;
};

TEST(Mbts, PathBoundStartsFromItsOwnP2AlsoInChildProcesses) {
  LgpTask t = makeTask();
  for (bool processes : {false, true}) {
    SearchOptions o = quietOptions();
    o.solutions = 1000;
    o.threads = 2;
    o.processes = processes;
    SearchResult r = solveMbts(t, WarmStartEvaluator(), o);
    ASSERT_EQ(r.solutions.size(), 4u) << "processes " << processes;
    for (const auto& s : r.solutions) EXPECT_DOUBLE_EQ(s.cost, s.boundCost[1] + 1000);
    for (const auto& rec : r.records) {
      if (rec.level == 3) {
        EXPECT_EQ(rec.status, "converged") << rec.skeleton;
      }
    }
  }
}

TEST(Mbts, SlowPathBoundHoldsOneSlotAndBacksNothingUp) {
  LgpTask t = makeTask();
  const std::string first = "(grasp h tool) (pull tool ball) (grasp g ball)";
  std::vector<std::string> traces;
  for (int threads : {1, 2}) {
    SearchOptions o = quietOptions();
    o.solutions = 1000;
    o.threads = threads;
    SearchResult r = solveMbts(t, WarmStartEvaluator(0.5, first), o);
    ASSERT_EQ(r.solutions.size(), 4u);
    traces.push_back(searchTrace(r));
    if (threads < 2) {
      EXPECT_EQ(skeletonText(r.solutions[0].skeleton), first) << "its P2 is the first";
      continue;
    }
    // The slow P3 held one slot; the other went on with the P1 batches and the other nodes'
    // P2/P3, which all ended before it, and so did their solutions.
    double slowEnd = -1;
    for (const auto& rec : r.records)
      if (rec.level == 3 && rec.skeleton == first) slowEnd = rec.finished;
    ASSERT_GT(slowEnd, 0);
    for (const auto& rec : r.records) {
      if (rec.skeleton != first) {
        EXPECT_LT(rec.finished, slowEnd) << rec.skeleton;
      }
    }
    EXPECT_EQ(skeletonText(r.solutions.back().skeleton), first);
  }
  EXPECT_EQ(traces[0], traces[1]);
}

TEST(Mbts, TimeLimitZeroReturnsAtOnce) {
  LgpTask t = makeTask();
  TableEvaluator ev;
  SearchOptions o = quietOptions();
  o.timeLimit = 0;
  SearchResult r = solveMbts(t, ev, o);
  EXPECT_EQ(r.status, SearchStatus::kTimeLimit);
  EXPECT_TRUE(r.records.empty());
}


/// P1 of a node costs its own step: 0 for the three "spin" steps (like a throw or a flight,
/// whose P1 is nearly free), 1 for the others; every bound is feasible unless the ball is
/// grasped before the pull.
class OwnStepEvaluator : public BoundEvaluator {
 public:
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      BoundOutcome evaluate(const BoundJob& job) override {
        const auto& steps = job.skeleton->steps;
        BoundOutcome o;
        o.feasible = graspsBallOnlyAfterPull(steps);
        const bool spin = steps.back().action.rfind("spin", 0) == 0;
        o.cost = job.level == BoundLevel::kPose ? (spin ? 0.0 : 1.0) : static_cast<double>(steps.size());
        o.status = o.feasible ? "converged" : "infeasible";
        return o;
      }
    };
    return std::make_unique<W>();
  }
};

TEST(Mbts, NearlyFreeStepsDoNotStarveShallowAlternatives) {
  LgpTask t = makeTask();
  auto& g = t.symbolic;
  for (const char* name : {"spinA", "spinB", "spinC"}) {
    task::Operator o;
    o.name = name;
    g.operators.push_back(o);
    pathopt::SkeletonStep s;
    s.action = name;
    t.steps.push_back(s);
    t.relatedFrames.push_back({});
    t.stepCost.push_back(0.1);
  }
  OwnStepEvaluator ev;
  SearchOptions o = quietOptions();
  o.maxDepth = 8;
  o.maxNodes = 3000;
  o.solutions = 1;
  // 3^7 spin-only paths cost 0 at P1: in cost order alone the three-step pull (path cost 3)
  // waits behind all of them and the node limit ends the search first.
  SearchResult r = solveMbts(t, ev, o);
  ASSERT_EQ(r.status, SearchStatus::kSolutions);
  EXPECT_EQ(skeletonText(r.solutions[0].skeleton), "(grasp h tool) (pull tool ball) (grasp g ball)");
  EXPECT_LT(r.stats.nodes, 1000);
}


/// A chain a -> b -> c (goal c) by steps s1, s2, s3, and a "wave" that changes nothing.
LgpTask makeChainTask() {
  LgpTask t;
  auto& g = t.symbolic;
  for (const char* f : {"a", "b", "c"}) g.facts.push_back({f, {}, false});
  auto op = [&](std::string name, std::vector<task::Literal> pre, std::vector<task::FactId> add) {
    addOperator(t, name, {}, pre, add);
  };
  op("s1", {}, {0});
  op("s2", {{0, false}}, {1});
  op("s3", {{1, false}}, {2});
  op("wave", {}, {});
  g.goal = {{2, false}};
  t.goalText = {"(c)"};
  return t;
}

TEST(GoalDistance, IsTheExactSymbolicDistanceWithinTheDepthLimit) {
  const LgpTask t = makeChainTask();
  GoalDistance d(t.symbolic, t.stepCost, 6);
  ASSERT_TRUE(d.complete());
  // {}, {a}, {a b}, {a b c}: wave and repeated steps lead back to the same states.
  EXPECT_EQ(d.numStates(), 4u);
  SymbolicState s = initialState(t.symbolic);
  EXPECT_EQ(d.steps(s), 3);
  EXPECT_NEAR(d.cost(s), 0.3, 1e-12);
  s = successor(t.symbolic, s, 0);
  EXPECT_EQ(d.steps(s), 2);
  s = successor(t.symbolic, successor(t.symbolic, s, 1), 2);
  EXPECT_EQ(d.steps(s), 0);
  // Two steps cannot reach the goal: the enumeration stops before it.
  GoalDistance shallow(t.symbolic, t.stepCost, 2);
  EXPECT_TRUE(shallow.complete());
  EXPECT_EQ(shallow.steps(initialState(t.symbolic)), GoalDistance::kUnreachable);
  // Over the state cap: no information rather than a wrong one.
  GoalDistance capped(t.symbolic, t.stepCost, 6, 2);
  EXPECT_FALSE(capped.complete());
  EXPECT_EQ(capped.steps(initialState(t.symbolic)), 0);
  EXPECT_EQ(capped.cost(initialState(t.symbolic)), 0.0);
}

/// Every bound feasible; costs 1 per step.
class AllFeasibleEvaluator : public BoundEvaluator {
 public:
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      BoundOutcome evaluate(const BoundJob& job) override {
        BoundOutcome o;
        o.feasible = true;
        o.cost = static_cast<double>(job.skeleton->steps.size());
        o.status = "converged";
        return o;
      }
    };
    return std::make_unique<W>();
  }
};

TEST(Mbts, NodesThatCannotReachTheGoalWithinTheDepthLimitAreNeverEvaluated) {
  const LgpTask t = makeChainTask();
  SearchOptions o = quietOptions();
  o.maxDepth = 3;
  o.solutions = 100;
  SearchResult r = solveMbts(t, AllFeasibleEvaluator(), o);
  EXPECT_EQ(r.status, SearchStatus::kExhausted);
  // Only the chain itself: any wave leaves the goal four steps away.
  EXPECT_EQ(levelTrace(r, 1), "(s1)+1.000000\n(s1) (s2)+2.000000\n(s1) (s2) (s3)+3.000000\n");
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_GT(r.stats.distancePruned, 0);
  EXPECT_EQ(r.stats.symbolicStates, 4);
  // Without it, the original rule drops only non-goal nodes at the depth limit.
  o.goalDistance = false;
  SearchResult plain = solveMbts(t, AllFeasibleEvaluator(), o);
  EXPECT_EQ(plain.solutions.size(), 1u);
  EXPECT_EQ(plain.stats.distancePruned, 0);
  EXPECT_GT(plain.stats.bounds[0], 3);
  // Two steps: the goal is out of reach, and not one bound is solved.
  o.goalDistance = true;
  o.maxDepth = 2;
  SearchResult none = solveMbts(t, AllFeasibleEvaluator(), o);
  EXPECT_EQ(none.status, SearchStatus::kExhausted);
  EXPECT_TRUE(none.records.empty());
}

/// TableEvaluator, except that the P2 of `hard` fails at its first start (with more starts
/// to come) and is feasible with the others; `slowSeconds` of sleep in every P2 of `slow`.
class TwoPassEvaluator : public BoundEvaluator {
 public:
  TwoPassEvaluator(std::string hard, std::string slow = "", double slowSeconds = 0)
      : hard_(std::move(hard)), slow_(std::move(slow)), slowSeconds_(slowSeconds) {}
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      std::string hard, slow;
      double slowSeconds;
      BoundOutcome evaluate(const BoundJob& job) override {
        BoundOutcome o = TableEvaluator().makeWorker()->evaluate(job);
        o.seconds = 0.01;  // what the P1 share counts
        const std::string text = skeletonText(*job.skeleton);
        if (job.level != BoundLevel::kSequence) return o;
        if (text == slow) std::this_thread::sleep_for(std::chrono::duration<double>(slowSeconds));
        if (text == hard && job.effort == BoundEffort::kFirst) {
          o.feasible = false;
          o.moreStarts = true;
          o.status = "infeasible";
        }
        if (text == hard && job.effort == BoundEffort::kRest) o.status = "converged (rest)";
        return o;
      }
    };
    auto w = std::make_unique<W>();
    w->hard = hard_;
    w->slow = slow_;
    w->slowSeconds = slowSeconds_;
    return w;
  }

 private:
  std::string hard_, slow_;
  double slowSeconds_;
};

TEST(Mbts, ASecondPassGivesAP2ItsOtherStartsAfterEveryFirstPass) {
  const LgpTask t = makeTask();
  const std::string pull = "(grasp h tool) (pull tool ball) (grasp g ball)";
  SearchOptions o = quietOptions();
  o.solutions = 1000;
  SearchResult r = solveMbts(t, TwoPassEvaluator(pull), o);
  ASSERT_EQ(r.solutions.size(), 4u);
  std::vector<const BoundRecord*> p2;
  for (const auto& rec : r.records)
    if (rec.level == 2 && rec.skeleton == pull) p2.push_back(&rec);
  ASSERT_EQ(p2.size(), 2u);
  EXPECT_FALSE(p2[0]->feasible);
  EXPECT_NE(p2[0]->status.find("first pass; the other starts are queued"), std::string::npos);
  EXPECT_TRUE(p2[1]->feasible);
  EXPECT_EQ(p2[1]->status, "converged (rest)");
  EXPECT_GE(p2[1]->started, p2[0]->finished);
  // One pass: the node's P2 makes all its starts at once and it is found first again.
  o.twoPassP2 = false;
  o.solutions = 1;
  SearchResult one = solveMbts(t, TwoPassEvaluator(pull), o);
  ASSERT_EQ(one.solutions.size(), 1u);
  EXPECT_EQ(skeletonText(one.solutions[0].skeleton), pull);
  for (const auto& rec : one.records) EXPECT_EQ(rec.status.find("first pass"), std::string::npos);
}

TEST(Mbts, TheP1SlotKeepsTheTreeGrowingWhileAChainRuns) {
  const LgpTask t = makeTask();
  const std::string pull = "(grasp h tool) (pull tool ball) (grasp g ball)";
  // Share 1: always open; 1e-6: closed as soon as P1 has had any time and the P2 none;
  // 0: no P1 slot.
  for (double share : {1.0, 1e-6, 0.0}) {
    const bool p1Slot = share == 1.0;
    SearchOptions o = quietOptions();
    o.solutions = 1000;
    o.threads = 1;
    o.p1Share = share;
    SearchResult r = solveMbts(t, TwoPassEvaluator("", pull, 0.4), o);
    ASSERT_EQ(r.solutions.size(), 4u);
    double from = -1, to = -1;
    for (const auto& rec : r.records)
      if (rec.level == 2 && rec.skeleton == pull) {
        from = rec.started;
        to = rec.finished;
      }
    ASSERT_GT(to, from);
    int during = 0;
    for (const auto& rec : r.records)
      if (rec.level == 1 && rec.started > from && rec.finished < to) ++during;
    if (p1Slot) {
      EXPECT_GT(during, 0) << "P1 jobs ran beside the slow P2";
    } else {
      EXPECT_EQ(during, 0) << "share " << share << ": the lane waits for the chain";
    }
  }
}


/// Records the seed of every job by level and skeleton.
class SeedLog : public BoundEvaluator {
 public:
  std::unique_ptr<BoundWorker> makeWorker() const override {
    struct W : BoundWorker {
      const SeedLog* log;
      BoundOutcome evaluate(const BoundJob& job) override {
        {
          std::lock_guard<std::mutex> lock(log->mutex);
          log->seeds[std::to_string(static_cast<int>(job.level)) + " " +
                     skeletonText(*job.skeleton)] = job.seed;
        }
        return TableEvaluator().makeWorker()->evaluate(job);
      }
    };
    auto w = std::make_unique<W>();
    w->log = this;
    return w;
  }
  mutable std::mutex mutex;
  mutable std::map<std::string, std::uint64_t> seeds;
};

TEST(Mbts, ASkeletonGetsTheSameSeedsInTheSearchAndAlone) {
  const LgpTask t = makeTask();
  SeedLog inSearch, alone, otherOrder;
  SearchOptions o = quietOptions();
  o.solutions = 1000;
  o.seed = 5;
  solveMbts(t, inSearch, o);
  // Another search order (no goal distance, expansion on demand) reaches the same nodes.
  o.goalDistance = false;
  o.expandAll = false;
  solveMbts(t, otherOrder, o);
  const std::vector<task::OperatorId> pull{0, 1, 2};
  evaluateSkeleton(t, alone, pull, 5, 30);
  const std::string text = "(grasp h tool) (pull tool ball) (grasp g ball)";
  for (int level = 1; level <= 3; ++level) {
    const std::string key = std::to_string(level) + " " + text;
    ASSERT_EQ(alone.seeds.count(key), 1u) << key;
    EXPECT_EQ(inSearch.seeds.at(key), alone.seeds.at(key)) << key;
    EXPECT_EQ(otherOrder.seeds.at(key), alone.seeds.at(key)) << key;
    EXPECT_EQ(alone.seeds.at(key), skeletonSeed(5, pull, level - 1));
  }
  EXPECT_NE(skeletonSeed(5, pull, 0), skeletonSeed(6, pull, 0));
  EXPECT_NE(skeletonSeed(5, pull, 0), skeletonSeed(5, {0, 1}, 0));
}

}  // namespace
}  // namespace corvid::lgp
