// The skeleton-stream search against a deterministic evaluator: infeasible prefixes are
// forbidden and never proposed again, shared prefixes are solved once, N solutions, the depth
// limit, determinism, and the planner behind the stream: built-in, corvid as an external
// process, the npm strips planner, and scripted planners that crash or write no plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "lgp/results.hpp"
#include "lgp/stream_search.hpp"
#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/process_runner.hpp"
#include "planners/ipc/skeleton_stream.hpp"
#include "tests/ipc_planners/cli_helpers.hpp"

namespace corvid::lgp {
namespace {

namespace fs = std::filesystem;
using pathopt::BoundLevel;

/// A door to a room: the key opens it, forcing it is geometrically impossible, a stone can be
/// carried but makes the path (P3) infeasible. Facts: 0 key, 1 stone, 2 door, 3 in.
LgpTask doorTask() {
  LgpTask t;
  auto& g = t.symbolic;
  g.domainName = "door";
  g.problemName = "door1";
  for (const char* f : {"key", "stone", "door", "in"}) g.facts.push_back({f, {}, false});
  auto op = [&](std::string name, std::string arg, std::vector<task::Literal> pre,
                task::FactId add) {
    task::Operator o;
    o.name = name;
    o.args = {arg};
    o.precondition = std::move(pre);
    o.effects.push_back({{}, add, false});
    g.operators.push_back(o);
    t.steps.push_back({name, {arg}, {}});
    t.relatedFrames.push_back({arg});
    t.stepCost.push_back(0.1);
  };
  op("take", "key", {{0, true}}, 0);                // 0
  op("take", "stone", {{1, true}}, 1);              // 1
  op("open", "door", {{0, false}, {2, true}}, 2);   // 2
  op("force", "door", {{2, true}}, 2);              // 3
  op("enter", "room", {{2, false}, {3, true}}, 3);  // 4
  g.goal = {{3, false}};
  t.goalText = {"(in)"};
  return t;
}

/// The door task's geometry: forcing the door is infeasible at every level, the stone makes
/// the path (P3) infeasible; cost = steps + 0.01 level (+ a seed jitter at P3, so determinism
/// tests see the seed). Every evaluation is counted in the log, by "level skeleton".
struct DoorLog {
  std::mutex mutex;
  std::map<std::string, int> calls;
};

BoundOutcome doorOutcome(const BoundJob& job, DoorLog* log) {
  const std::string text = skeletonText(*job.skeleton);
  const int level = static_cast<int>(job.level);
  if (log) {
    std::lock_guard<std::mutex> lock(log->mutex);
    ++log->calls[std::to_string(level) + " " + text];
  }
  const bool forced = text.find("force") != std::string::npos;
  const bool stone = text.find("stone") != std::string::npos;
  BoundOutcome o;
  o.feasible = !forced && !(stone && job.level == BoundLevel::kPath);
  o.status = o.feasible ? "converged" : "infeasible";
  o.cost = static_cast<double>(job.skeleton->steps.size()) + 0.01 * level +
           (level == 3 ? 1e-6 * static_cast<double>(job.seed % 1000) : 0.0);
  return o;
}

class DoorEvaluator : public BoundEvaluator {
  struct Worker : BoundWorker {
    DoorLog* log = nullptr;
    BoundOutcome evaluate(const BoundJob& job) override { return doorOutcome(job, log); }
  };

 public:
  using Log = DoorLog;
  explicit DoorEvaluator(DoorLog* log = nullptr) : log_(log) {}
  std::unique_ptr<BoundWorker> makeWorker() const override {
    auto w = std::make_unique<Worker>();
    w->log = log_;
    return w;
  }

 private:
  DoorLog* log_;
};

SearchOptions options(int solutions) {
  SearchOptions o;
  o.timeLimit = 60;
  o.solutions = solutions;
  o.threads = 1;
  o.maxDepth = 4;
  return o;
}

const std::string& kCorvid = corvid::testing::corvidBinary();
const std::string kFake = std::string(CORVID_SOURCE_DIR) + "/scripts/fake-planners/fake-planner.sh";

bool stripsInstalled() {
  return fs::exists(fs::path(CORVID_SOURCE_DIR) / "scripts/strips-planner/node_modules/strips") &&
         !external::findOnPath("node").empty();
}

StreamSearchResult solveWith(const std::string& spec, int solutions, DoorEvaluator::Log* log,
                             const LgpTask& t) {
  external::registerExternalPlanners();
  external::SkeletonStream stream(t.symbolic, planners::makePlanner(spec));
  return solveSkeletonStream(t, DoorEvaluator(log), stream, options(solutions));
}

/// What every planner behind the stream must give on the door task: the key skeleton as a
/// solution, the forced door forbidden as a prefix after P1, no prefix solved twice.
void expectDoorSolved(const StreamSearchResult& r, const DoorEvaluator::Log& log) {
  ASSERT_FALSE(r.plannerFailed) << r.plannerCalls.back().message;
  ASSERT_EQ(r.search.status, SearchStatus::kSolutions);
  ASSERT_EQ(r.search.solutions.size(), 1u);
  EXPECT_EQ(skeletonText(r.search.solutions[0].skeleton), "(take key) (open door) (enter room)");
  EXPECT_NEAR(r.search.solutions[0].cost, 3.03, 1e-3);
  EXPECT_NEAR(r.search.solutions[0].boundCost[0], 3.01, 1e-9);
  EXPECT_NEAR(r.search.solutions[0].symbolicCost, 0.3, 1e-9);
  for (const auto& [call, count] : log.calls) EXPECT_EQ(count, 1) << call << " solved twice";
  bool forbiddenForce = false;
  for (const auto& c : r.plannerCalls) {
    EXPECT_GT(c.seconds, 0);
    if (c.verdict.rfind("P1 infeasible at step", 0) == 0) {
      EXPECT_NE(c.forbidden.find("(force door)"), std::string::npos) << c.forbidden;
      forbiddenForce = true;
    }
  }
  EXPECT_TRUE(forbiddenForce);
  ASSERT_GE(r.plannerCalls.size(), 2u);
  EXPECT_GT(r.plannerCalls.back().forbiddenPrefixes, 0);
  EXPECT_EQ(r.plannerCalls.back().verdict, "solution 1");
  // Nothing proposed after a forbidden prefix starts with it.
  for (std::size_t i = 0; i < r.plannerCalls.size(); ++i)
    for (std::size_t j = i + 1; j < r.plannerCalls.size(); ++j)
      if (!r.plannerCalls[i].forbidden.empty()) {
        EXPECT_NE(r.plannerCalls[j].skeleton.rfind(r.plannerCalls[i].forbidden, 0), 0u)
            << r.plannerCalls[j].skeleton << " starts with " << r.plannerCalls[i].forbidden;
      }
}

/// Every planner behind the stream: built-in A*, corvid as an external process, the npm
/// strips planner. All are optimal in length here (unit costs), so the forced door comes first.
struct StreamPlanner {
  std::string name;
  std::string spec;
  std::string plannerName;  ///< as recorded in the calls
  std::string missing;      ///< why the test skips, if it does
};

std::vector<StreamPlanner> streamPlanners() {
  const std::string corvidSpec =
      "external:" + external::shellQuote(kCorvid) +
      " plan {domain} {problem} --plan-file {plan} --planner 'astar(blind)'";
  return {{"builtin_astar_blind", "astar(blind)", "astar(h=blind)", ""},
          {"corvid_as_process", corvidSpec, corvidSpec,
           fs::exists(kCorvid) ? "" : "corvid binary not built: " + kCorvid},
          {"npm_strips", "external:strips", "external:strips",
           stripsInstalled() ? "" : "node or the npm strips package is missing"}};
}

class EveryPlanner : public ::testing::TestWithParam<StreamPlanner> {};

TEST_P(EveryPlanner, ForbidsInfeasiblePrefixesUntilTheKeySkeletonSolves) {
  const StreamPlanner& p = GetParam();
  if (!p.missing.empty()) GTEST_SKIP() << p.missing;
  LgpTask t = doorTask();
  DoorEvaluator::Log log;
  StreamSearchResult r = solveWith(p.spec, 1, &log, t);
  expectDoorSolved(r, log);
  EXPECT_EQ(r.plannerCalls[0].planner, p.plannerName);
  EXPECT_EQ(r.plannerCalls[0].skeleton, "(force door) (enter room)");
  EXPECT_EQ(r.plannerCalls[0].verdict, "P1 infeasible at step 1");
  EXPECT_EQ(r.plannerCalls[0].forbidden, "(force door)");
  EXPECT_EQ(r.plannerCalls[0].forbiddenPrefixes, 0);
  EXPECT_EQ(r.plannerCalls[1].forbiddenPrefixes, 1);
  EXPECT_EQ(log.calls.count("2 (force door) (enter room)"), 0u) << "P2 after an infeasible P1";
}

INSTANTIATE_TEST_SUITE_P(StreamSearch, EveryPlanner, ::testing::ValuesIn(streamPlanners()),
                         [](const ::testing::TestParamInfo<StreamPlanner>& i) {
                           return i.param.name;
                         });

TEST(StreamSearch, SharedPrefixesAreSolvedOnceAndStoneSkeletonsFailAtP3) {
  LgpTask t = doorTask();
  DoorEvaluator::Log log;
  StreamSearchResult r = solveWith("astar(blind)", 3, &log, t);
  for (const auto& [call, count] : log.calls) EXPECT_EQ(count, 1) << call << " solved twice";
  EXPECT_EQ(log.calls.count("1 (take key)"), 1u);
  bool p3Infeasible = false;
  for (const auto& c : r.plannerCalls) p3Infeasible = p3Infeasible || c.verdict == "P3 infeasible";
  EXPECT_TRUE(p3Infeasible);
  for (const auto& s : r.search.solutions)
    EXPECT_EQ(skeletonText(s.skeleton).find("stone"), std::string::npos);
  // Records of one prefix carry one node id; ids count the distinct prefixes.
  std::map<std::string, int> ids;
  for (const auto& rec : r.search.records) {
    auto [it, fresh] = ids.emplace(rec.skeleton, rec.node);
    EXPECT_EQ(it->second, rec.node) << rec.skeleton;
  }
  EXPECT_EQ(r.search.stats.nodes,
            static_cast<long long>(log.calls.size() - r.search.stats.bounds[1] -
                                   r.search.stats.bounds[2]));
}

TEST(StreamSearch, ExhaustsWhenThePlannerHasNoMoreSkeletonsWithinTheDepthLimit) {
  LgpTask t = doorTask();
  SearchOptions o = options(100);
  o.maxDepth = 3;
  external::SkeletonStream stream(t.symbolic, planners::makePlanner("astar(blind)"));
  StreamSearchResult r = solveSkeletonStream(t, DoorEvaluator(), stream, o);
  EXPECT_EQ(r.search.status, SearchStatus::kExhausted);
  EXPECT_FALSE(r.plannerFailed);
  EXPECT_EQ(r.lastStatus, planners::PlanStatus::kUnsolvable);
  // Within three steps only the key skeleton solves: (take key) (open door) (enter room).
  ASSERT_EQ(r.search.solutions.size(), 1u);
  bool cut = false;
  for (const auto& c : r.plannerCalls) {
    if (c.verdict == "longer than --max-depth") {
      cut = true;
      EXPECT_GT(c.skeleton.size(), 0u);
      EXPECT_EQ(std::count(c.forbidden.begin(), c.forbidden.end(), '('), 4);
    }
  }
  EXPECT_TRUE(cut);
}

TEST(StreamSearch, DeterministicAcrossThreadsAndProcesses) {
  LgpTask t = doorTask();
  std::vector<std::string> runs;
  for (int mode = 0; mode < 3; ++mode) {
    SearchOptions o = options(5);
    o.threads = mode == 0 ? 1 : 2;
    o.processes = mode == 2;
    o.seed = 5;
    external::SkeletonStream stream(t.symbolic, planners::makePlanner("astar(blind)"));
    StreamSearchResult r = solveSkeletonStream(t, DoorEvaluator(), stream, o);
    std::string trace;
    for (const auto& rec : r.search.records)
      trace += std::to_string(rec.level) + rec.skeleton + (rec.feasible ? "+" : "-") +
               std::to_string(rec.cost) + "\n";
    EXPECT_EQ(r.search.status, SearchStatus::kExhausted);
    EXPECT_EQ(r.search.solutions.size(), 1u);
    runs.push_back(trace);
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
}

TEST(StreamSearch, ALookaheadRoundSolvesEachPrefixOnce) {
  LgpTask t = doorTask();
  DoorEvaluator::Log log;
  external::SkeletonStream stream(t.symbolic, planners::makePlanner("astar(blind)"));
  StreamOptions so;
  so.lookahead = 3;
  StreamSearchResult r = solveSkeletonStream(t, DoorEvaluator(&log), stream, options(5), {}, so);
  EXPECT_EQ(r.search.status, SearchStatus::kExhausted);
  ASSERT_EQ(r.search.solutions.size(), 1u);
  EXPECT_EQ(skeletonText(r.search.solutions[0].skeleton), "(take key) (open door) (enter room)");
  for (const auto& [call, count] : log.calls) EXPECT_EQ(count, 1) << call << " solved twice";
  // Round 1 proposes three skeletons before any P1 result: the second and third calls see no
  // forbidden prefix, only the plans proposed before them.
  ASSERT_GE(r.plannerCalls.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.plannerCalls[k].forbiddenPrefixes, 0) << k;
    EXPECT_EQ(r.plannerCalls[k].forbiddenPlans, k) << k;
  }
  EXPECT_GT(r.plannerCalls[3].forbiddenPrefixes, 0);
  // Every proposed skeleton gets a verdict.
  for (const auto& c : r.plannerCalls) {
    if (!c.skeleton.empty()) {
      EXPECT_FALSE(c.verdict.empty()) << c.skeleton;
    }
  }
}

TEST(StreamSearch, SummaryRecordsThePlannerCalls) {
  LgpTask t = doorTask();
  StreamSearchResult r = solveWith("astar(blind)", 1, nullptr, t);
  SummaryInfo info;
  info.plannerCalls = &r.plannerCalls;
  auto j = nlohmann::json::parse(summaryJson(r.search, info, true));
  ASSERT_TRUE(j.contains("planner_calls"));
  ASSERT_EQ(j["planner_calls"].size(), r.plannerCalls.size());
  const auto& first = j["planner_calls"][0];
  EXPECT_EQ(first["index"], 1);
  EXPECT_EQ(first["planner"], "astar(h=blind)");
  EXPECT_EQ(first["status"], "solved");
  EXPECT_EQ(first["skeleton"], "(force door) (enter room)");
  EXPECT_EQ(first["verdict"], "P1 infeasible at step 1");
  EXPECT_EQ(first["forbidden"], "(force door)");
  EXPECT_GT(first["seconds"].get<double>(), 0);
  EXPECT_EQ(j["planner_calls"].back()["verdict"], "solution 1");
  EXPECT_GT(j["planner_calls"].back()["forbiddenPrefixes"].get<int>(), 0);
  SummaryInfo plain;
  EXPECT_FALSE(nlohmann::json::parse(summaryJson(r.search, plain, true)).contains("planner_calls"));
}

StreamSearchResult solveWithFake(const std::string& mode, const fs::path& dir) {
  LgpTask t = doorTask();
  const std::string pids = (dir / "pids").string();
  return solveWith("external:sh " + external::shellQuote(kFake) + " " + mode + " {plan} " +
                       external::shellQuote(pids),
                   1, nullptr, t);
}

class StreamSearchFailures : public ::testing::Test {
 protected:
  corvid::testing::TestDir tmp_{"corvid-stream"};
  const fs::path& dir_ = tmp_.path();
};

TEST_F(StreamSearchFailures, ACrashingPlannerEndsTheSearchWithItsMessage) {
  StreamSearchResult r = solveWithFake("segfault", dir_);
  EXPECT_TRUE(r.plannerFailed);
  EXPECT_EQ(r.lastStatus, planners::PlanStatus::kError);
  ASSERT_EQ(r.plannerCalls.size(), 1u);
  EXPECT_EQ(r.plannerCalls[0].status, "error");
  EXPECT_NE(r.plannerCalls[0].message.find("crashed: signal 11"), std::string::npos)
      << r.plannerCalls[0].message;
  EXPECT_TRUE(r.search.records.empty());
  EXPECT_TRUE(r.search.solutions.empty());
}

TEST_F(StreamSearchFailures, APlannerWithoutAPlanEndsTheSearchWithItsMessage) {
  StreamSearchResult r = solveWithFake("no-plan", dir_);
  EXPECT_TRUE(r.plannerFailed);
  ASSERT_EQ(r.plannerCalls.size(), 1u);
  EXPECT_NE(r.plannerCalls[0].message.find("wrote no plan"), std::string::npos)
      << r.plannerCalls[0].message;
}

TEST_F(StreamSearchFailures, AnUnsolvableVerdictIsNotAFailure) {
  StreamSearchResult r = solveWithFake("unsolvable", dir_);
  EXPECT_FALSE(r.plannerFailed);
  EXPECT_EQ(r.lastStatus, planners::PlanStatus::kUnsolvable);
  EXPECT_EQ(r.search.status, SearchStatus::kExhausted);
}

}  // namespace
}  // namespace corvid::lgp
