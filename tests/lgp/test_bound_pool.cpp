// The job queue of the bound solves: chained jobs (P2 then P3 in the same worker), outcomes
// by ticket, threads and child processes alike; the framing of a child's pipe.
#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <map>
#include <stdexcept>

#include "lgp/bound_batch.hpp"
#include "lgp/outcome_pipe.hpp"

namespace corvid::lgp {
namespace {

using pathopt::BoundLevel;

/// Feasible unless the skeleton's first action is "bad"; cost = 10 * level + seed; a P3
/// reads the warmStart of its previous outcome (its P2) and adds it to the cost.
class CountingWorker : public BoundWorker {
 public:
  BoundOutcome evaluate(const BoundJob& job) override {
    BoundOutcome o;
    const std::string& a = job.skeleton->steps.at(0).action;
    if (a == "throws") throw std::runtime_error("solver exploded");
    o.feasible = a != "bad" && !(a == "badPath" && job.level == BoundLevel::kPath);
    o.cost = 10.0 * static_cast<int>(job.level) + static_cast<double>(job.seed);
    o.status = o.feasible ? "converged" : "infeasible";
    if (job.level == BoundLevel::kSequence) o.warmStart = std::make_shared<const double>(o.cost);
    if (job.level == BoundLevel::kPath) {
      if (!job.previous || !job.previous->warmStart) {
        o.feasible = false;
        o.status = "no warm start";
      } else {
        o.cost += *static_cast<const double*>(job.previous->warmStart.get());
      }
    }
    return o;
  }
};

PoolTask chainedTask(const std::string& action, std::uint64_t seed) {
  PoolTask t;
  t.skeleton.steps.push_back(pathopt::SkeletonStep{});
  t.skeleton.steps[0].action = action;
  t.level = BoundLevel::kSequence;
  t.seed = seed;
  t.chained = true;
  t.chainedLevel = BoundLevel::kPath;
  t.chainedSeed = seed + 100;
  return t;
}

/// Runs the tasks (at most slots at a time) and returns "ticket/stage" -> outcome.
std::map<std::string, BoundOutcome> runAll(bool processes, const std::vector<PoolTask>& tasks) {
  std::vector<std::unique_ptr<BoundWorker>> workers;
  workers.push_back(std::make_unique<CountingWorker>());
  workers.push_back(std::make_unique<CountingWorker>());
  BoundPool pool(workers, processes);
  std::map<std::string, BoundOutcome> got;
  std::size_t next = 0;
  while (next < tasks.size() || pool.busy() > 0) {
    while (next < tasks.size() && pool.busy() < pool.slots()) {
      pool.start(static_cast<int>(next), tasks[next]);
      ++next;
    }
    for (auto& e : pool.wait(-1))
      got[std::to_string(e.ticket) + "/" + std::to_string(e.stage)] = e.outcome;
  }
  return got;
}

TEST(BoundPool, ChainsThePathBoundToAFeasibleFirstInThreadsAndProcesses) {
  std::vector<PoolTask> tasks = {chainedTask("ok", 1), chainedTask("bad", 2),
                                 chainedTask("badPath", 3), chainedTask("throws", 4),
                                 chainedTask("ok", 5)};
  for (bool processes : {false, true}) {
    auto got = runAll(processes, tasks);
    ASSERT_EQ(got.size(), 8u) << "processes " << processes;
    // P2 cost 21, P3 cost 30 + 101 + the P2's warm start 21: the chained job saw its P2.
    EXPECT_DOUBLE_EQ(got.at("0/0").cost, 21);
    EXPECT_TRUE(got.at("0/1").feasible);
    EXPECT_DOUBLE_EQ(got.at("0/1").cost, 152);
    EXPECT_FALSE(got.at("1/0").feasible);
    EXPECT_EQ(got.count("1/1"), 0u) << "no P3 after an infeasible P2";
    EXPECT_TRUE(got.at("2/0").feasible);
    EXPECT_FALSE(got.at("2/1").feasible);
    EXPECT_EQ(got.at("2/1").status, "infeasible");
    EXPECT_EQ(got.at("3/0").status, "error: solver exploded");
    EXPECT_EQ(got.count("3/1"), 0u);
    EXPECT_DOUBLE_EQ(got.at("4/1").cost, 30 + 105 + 25);
  }
}

TEST(BoundPool, ChainedJobAfterTheDeadlineIsNotStarted) {
  PoolTask t = chainedTask("ok", 1);
  t.deadline = steadySeconds() - 1;
  for (bool processes : {false, true}) {
    auto got = runAll(processes, {t});
    ASSERT_EQ(got.size(), 2u);
    EXPECT_TRUE(got.at("0/0").feasible);
    EXPECT_FALSE(got.at("0/1").feasible);
    EXPECT_EQ(got.at("0/1").status, kNotStartedStatus);
  }
}

/// Burns about `seconds` of CPU, then returns a feasible outcome.
class SpinningWorker : public BoundWorker {
 public:
  explicit SpinningWorker(double seconds) : seconds_(seconds) {}
  BoundOutcome evaluate(const BoundJob&) override {
    std::clock_t start = std::clock();
    volatile double x = 0;
    while (static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC < seconds_) x = x + 1;
    BoundOutcome o;
    o.feasible = true;
    return o;
  }

 private:
  double seconds_;
};

TEST(BoundPool, CountsTheCpuOfRunningChildren) {
  std::vector<std::unique_ptr<BoundWorker>> workers;
  workers.push_back(std::make_unique<SpinningWorker>(0.5));
  BoundPool pool(workers, true);
  PoolTask t = chainedTask("ok", 1);
  t.chained = false;
  pool.start(0, t);
  double seen = 0;
  while (pool.busy() > 0) {
    seen = std::max(seen, pool.runningCpuSeconds());
    pool.wait(0.02);
  }
  EXPECT_GT(seen, 0.0) << "a spinning child's CPU shows while it runs";
  EXPECT_EQ(pool.runningCpuSeconds(), 0.0) << "nothing runs any more";
}

TEST(OutcomePipe, OutcomeTextKeepsTracesAndAttempts) {
  BoundOutcome o;
  o.feasible = true;
  o.iterations = 3;
  o.status = "converged";
  o.traces = {{{1.0, 1e-3, 1e-9}, {4.0, 3.5, 3.25}}, {{2.0}, {0.125}}};
  const BoundOutcome back = outcomeFromText(outcomeToText(o));
  ASSERT_EQ(back.traces.size(), 2u);
  EXPECT_EQ(back.traces[0].violation, o.traces[0].violation);
  EXPECT_EQ(back.traces[0].objective, o.traces[0].objective);
  EXPECT_EQ(back.traces[1].objective, o.traces[1].objective);
  EXPECT_TRUE(outcomeFromText(outcomeToText(BoundOutcome{})).traces.empty());
  o.attempts = {"plain start: infeasible, violation 0.5, 30 iterations", "restart 1: feasible"};
  EXPECT_EQ(outcomeFromText(outcomeToText(o)).attempts, o.attempts);
  EXPECT_TRUE(outcomeFromText(outcomeToText(BoundOutcome{})).attempts.empty());
}

TEST(OutcomePipe, FramesSurviveSplitReads) {
  const std::string a = frameText("{\"x\":1}"), b = frameText(""), c = frameText("hello\nworld");
  const std::string all = a + b + c;
  for (std::size_t cut = 0; cut <= all.size(); ++cut) {
    std::string buffer = all.substr(0, cut);
    std::vector<std::string> got;
    takeFrames(buffer, got);
    buffer += all.substr(cut);
    takeFrames(buffer, got);
    ASSERT_EQ(got.size(), 3u) << "cut at " << cut;
    EXPECT_EQ(got[0], "{\"x\":1}");
    EXPECT_EQ(got[1], "");
    EXPECT_EQ(got[2], "hello\nworld");
    EXPECT_TRUE(buffer.empty());
  }
  std::string bad = "12x\n";
  std::vector<std::string> got;
  EXPECT_THROW(takeFrames(bad, got), std::runtime_error);
}

}  // namespace
}  // namespace corvid::lgp
