#include "lgp/stream_search.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>

#include "lgp/bound_batch.hpp"
#include "planners/ipc/skeleton_stream.hpp"

namespace corvid::lgp {
namespace {

using Ops = std::vector<task::OperatorId>;

/// A distinct prefix and its P1 outcome.
struct Prefix {
  int id = 0;
  bool evaluated = false;
  std::shared_ptr<BoundOutcome> p1;
};

class StreamSearch {
 public:
  StreamSearch(const LgpTask& task, const BoundEvaluator& ev, external::SkeletonStream& stream,
               const SearchOptions& opt, const StreamOptions& streamOpt,
               const StreamSolutionCallback& cb)
      : task_(task), stream_(stream), opt_(opt), streamOpt_(streamOpt), onSolution_(cb) {
    int n = opt.threads > 0 ? opt.threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (int i = 0; i < n; ++i) workers_.push_back(ev.makeWorker());
  }

  StreamSearchResult run() {
    start_ = std::chrono::steady_clock::now();
    result_.search.status = SearchStatus::kExhausted;
    while (step()) progress(false);
    result_.search.stats.elapsed = elapsed();
    progress(true);
    return std::move(result_);
  }

 private:
  /// Up to `lookahead` planner calls, then the evaluation of their skeletons; false when the
  /// search ends.
  bool step() {
    SearchResult& r = result_.search;
    std::vector<Candidate> window;
    bool more = true;
    while (more && static_cast<int>(window.size()) < std::max(1, streamOpt_.lookahead)) {
      const double remaining = opt_.timeLimit - elapsed();
      if (remaining <= 0) {
        r.status = SearchStatus::kTimeLimit;
        more = false;
        break;
      }
      planners::Limits limits;
      limits.timeSeconds = remaining;
      std::optional<planners::Plan> plan = stream_.next(limits);
      recordCall();
      if (!plan) {
        more = endOfStream();
        break;
      }
      ++r.stats.expanded;
      window.push_back(candidate(plan->steps));
      if (static_cast<int>(plan->steps.size()) > opt_.maxDepth) {
        forbid(window.back(), static_cast<std::size_t>(opt_.maxDepth) + 1,
               "longer than --max-depth");
        window.pop_back();
      }
    }
    evaluate(window);
    if (static_cast<int>(r.solutions.size()) < opt_.solutions) return more;
    r.status = SearchStatus::kSolutions;
    return false;
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void recordCall() {
    const auto& c = stream_.calls().back();
    PlannerCall pc;
    pc.index = static_cast<int>(result_.plannerCalls.size()) + 1;
    pc.planner = c.planner;
    pc.status = planners::planStatusName(c.status);
    result_.lastStatus = c.status;
    pc.seconds = c.seconds;
    pc.time = elapsed();
    pc.forbiddenPlans = c.forbiddenPlans;
    pc.forbiddenPrefixes = c.forbiddenPrefixes;
    pc.message = c.message;
    if (c.status == planners::PlanStatus::kSolved) {
      pc.skeleton = skeletonText(skeletonOf(c.plan));
      for (auto op : c.plan) pc.symbolicCost += task_.stepCost[op];
    }
    result_.plannerCalls.push_back(std::move(pc));
  }

  /// The stream gave no skeleton: why decides the search status. Returns false.
  bool endOfStream() {
    SearchResult& r = result_.search;
    switch (result_.lastStatus) {
      case planners::PlanStatus::kUnsolvable:
      case planners::PlanStatus::kIncomplete:
        r.status = SearchStatus::kExhausted;
        break;
      case planners::PlanStatus::kTimeout:
        r.status = SearchStatus::kTimeLimit;
        break;
      default:
        result_.plannerFailed = true;
        r.status =
            elapsed() >= opt_.timeLimit ? SearchStatus::kTimeLimit : SearchStatus::kExhausted;
        break;
    }
    return false;
  }

  pathopt::Skeleton skeletonOf(const Ops& ops) const {
    pathopt::Skeleton s;
    for (auto op : ops) s.steps.push_back(task_.steps[op]);
    return s;
  }

  std::uint64_t seedOf(const Ops& ops, int li) const { return skeletonSeed(opt_.seed, ops, li); }

  double jobTimeLimit(int li) const {
    double remaining = std::max(0.0, opt_.timeLimit - elapsed());
    return opt_.levelTimeLimit[li] > 0 ? std::min(remaining, opt_.levelTimeLimit[li]) : remaining;
  }

  /// A proposed skeleton under evaluation; `call` indexes plannerCalls.
  struct Candidate {
    Ops ops;
    std::size_t call = 0;
    pathopt::Skeleton sk;
    double symCost = 0;
    std::vector<Prefix*> prefixes;  ///< the nodes of ops[0..k), k = 1..n
    std::size_t infeasibleAt = 0;   ///< length of the shortest P1-infeasible prefix, 0 if none
    std::shared_ptr<BoundOutcome> p2;
  };

  /// Records the verdict on c's planner call and, with `toStream`, forbids c's first
  /// `length` steps in the stream.
  void forbid(const Candidate& c, std::size_t length, std::string verdict,
              bool toStream = true) {
    Ops prefix(c.ops.begin(), c.ops.begin() + static_cast<std::ptrdiff_t>(length));
    if (toStream) stream_.forbidPrefix(prefix);
    PlannerCall& pc = result_.plannerCalls[c.call];
    pc.verdict = std::move(verdict);
    pc.forbidden = skeletonText(skeletonOf(prefix));
  }

  void leave(const std::vector<Candidate*>& cs, const std::string& verdict) {
    for (Candidate* c : cs) result_.plannerCalls[c->call].verdict = verdict;
  }

  Prefix& prefixNode(const Ops& prefix) {
    auto it = prefixes_.find(prefix);
    if (it == prefixes_.end()) it = prefixes_.emplace(prefix, Prefix{}).first;
    return it->second;
  }

  Candidate candidate(const Ops& ops) {
    Candidate c;
    c.ops = ops;
    c.call = result_.plannerCalls.size() - 1;
    c.sk = skeletonOf(ops);
    for (auto op : ops) c.symCost += task_.stepCost[op];
    for (std::size_t k = 1; k <= ops.size(); ++k)
      c.prefixes.push_back(
          &prefixNode(Ops(ops.begin(), ops.begin() + static_cast<std::ptrdiff_t>(k))));
    return c;
  }

  static std::size_t shortestInfeasible(const Candidate& c) {
    for (std::size_t j = 0; j < c.prefixes.size(); ++j)
      if (c.prefixes[j]->evaluated && !c.prefixes[j]->p1->feasible) return j + 1;
    return 0;
  }

  /// P1 of the candidates' prefixes not solved before, in batches of batchP1 in candidate and
  /// prefix order; a candidate takes no more jobs once a prefix of it is known infeasible.
  /// False when time ran out first.
  bool evaluatePrefixes(std::vector<Candidate>& window) {
    for (;;) {
      std::vector<Prefix*> batch;
      std::vector<const Candidate*> owner;
      std::vector<std::size_t> length;
      for (Candidate& c : window) {
        if ((c.infeasibleAt = shortestInfeasible(c)) > 0) continue;
        for (std::size_t k = 0; k < c.prefixes.size(); ++k) {
          Prefix* p = c.prefixes[k];
          if (p->evaluated || std::find(batch.begin(), batch.end(), p) != batch.end()) continue;
          if (static_cast<int>(batch.size()) >= std::max(1, opt_.batchP1)) break;
          batch.push_back(p);
          owner.push_back(&c);
          length.push_back(k + 1);
        }
      }
      if (batch.empty()) return true;
      if (elapsed() >= opt_.timeLimit) return false;
      std::vector<pathopt::Skeleton> skeletons;
      std::vector<BoundJob> jobs(batch.size());
      for (std::size_t i = 0; i < batch.size(); ++i) {
        const Ops prefix(owner[i]->ops.begin(),
                         owner[i]->ops.begin() + static_cast<std::ptrdiff_t>(length[i]));
        skeletons.push_back(skeletonOf(prefix));
        jobs[i].level = pathopt::BoundLevel::kPose;
        jobs[i].seed = seedOf(prefix, 0);
        jobs[i].timeLimit = jobTimeLimit(0);
      }
      for (std::size_t i = 0; i < batch.size(); ++i) jobs[i].skeleton = &skeletons[i];
      std::vector<BoundOutcome> outcomes;
      evaluateBoundJobs(workers_, jobs, outcomes, opt_.processes);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        Prefix& p = *batch[i];
        p.id = static_cast<int>(++result_.search.stats.nodes);
        addBoundRecord(result_.search, boundRecord(p.id, skeletons[i], 1, outcomes[i], elapsed()));
        p.evaluated = true;
        p.p1 = std::make_shared<BoundOutcome>(std::move(outcomes[i]));
      }
    }
  }

  /// Orders candidates by the last bound's cost plus the symbolic cost (stable: ties keep
  /// the planner's order).
  static void orderBy(std::vector<Candidate*>& cs,
                      const std::function<double(const Candidate&)>& cost) {
    std::stable_sort(cs.begin(), cs.end(), [&](const Candidate* a, const Candidate* b) {
      return cost(*a) + a->symCost < cost(*b) + b->symCost;
    });
  }

  /// P1 on the prefixes of every candidate, then P2 and P3 on the whole skeletons that pass.
  void evaluate(std::vector<Candidate>& window) {
    if (window.empty()) return;
    if (!evaluatePrefixes(window)) {
      std::vector<Candidate*> all;
      for (Candidate& c : window) all.push_back(&c);
      leave(all, "time limit");
      return;
    }
    std::vector<Candidate*> level;
    for (Candidate& c : window) {
      if ((c.infeasibleAt = shortestInfeasible(c)) > 0)
        forbid(c, c.infeasibleAt, "P1 infeasible at step " + std::to_string(c.infeasibleAt));
      else
        level.push_back(&c);
    }
    // As mbts: each skeleton's P2, with its P3 chained in the same worker (initialised from
    // that P2), cheapest P1 first on every free slot; outcomes are recorded as they arrive.
    // The prefixes to forbid are handed to the stream at the end, in candidate order, so
    // that the planner's next call does not depend on which solve ended first.
    orderBy(level, [](const Candidate& c) { return c.prefixes.back()->p1->cost; });
    SearchResult& r = result_.search;
    std::vector<std::pair<std::size_t, std::string>> verdicts(level.size(), {0, std::string()});
    BoundPool pool(workers_, opt_.processes);
    std::map<int, std::size_t> running;  // ticket -> index into level
    std::size_t next = 0;
    std::string cut;
    for (;;) {
      if (static_cast<int>(r.solutions.size()) >= opt_.solutions) cut = "search ended first";
      else if (elapsed() >= opt_.timeLimit) cut = "time limit";
      if (!cut.empty()) break;
      while (next < level.size() && pool.busy() < pool.slots()) {
        const Candidate& c = *level[next];
        PoolTask t;
        t.skeleton = c.sk;
        t.level = pathopt::BoundLevel::kSequence;
        t.seed = seedOf(c.ops, 1);
        t.timeLimit = opt_.levelTimeLimit[1];
        t.previous = c.prefixes.back()->p1;
        t.deadline = steadySeconds() + std::max(0.0, opt_.timeLimit - elapsed());
        t.chained = true;
        t.chainedLevel = pathopt::BoundLevel::kPath;
        t.chainedSeed = seedOf(c.ops, 2);
        t.chainedTimeLimit = opt_.levelTimeLimit[2];
        running[static_cast<int>(next)] = next;
        pool.start(static_cast<int>(next), std::move(t));
        ++next;
      }
      if (pool.busy() == 0) break;
      for (auto& e : pool.wait(std::max(0.0, opt_.timeLimit - elapsed()))) {
        const std::size_t i = running.at(e.ticket);
        Candidate& c = *level[i];
        if (e.stage == 1 && e.outcome.status == kNotStartedStatus) continue;
        if (e.stage == 1 && static_cast<int>(r.solutions.size()) >= opt_.solutions) continue;
        addBoundRecord(r, boundRecord(c.prefixes.back()->id, c.sk, e.stage + 2, e.outcome,
                                      elapsed()));
        if (e.stage == 0) {
          if (!e.outcome.feasible) {
            verdicts[i] = {c.ops.size(), "P2 infeasible"};
            running.erase(e.ticket);
          } else {
            c.p2 = std::make_shared<BoundOutcome>(std::move(e.outcome));
          }
          continue;
        }
        running.erase(e.ticket);
        if (!e.outcome.feasible) {
          verdicts[i] = {c.ops.size(), "P3 infeasible"};
          continue;
        }
        const double costs[3] = {c.prefixes.back()->p1->cost, c.p2->cost, e.outcome.cost};
        r.solutions.push_back(makeSolution(c.prefixes.back()->id, c.ops, c.sk, c.symCost, costs,
                                           e.outcome, elapsed()));
        const int index = static_cast<int>(r.solutions.size());
        verdicts[i] = {c.ops.size(), "solution " + std::to_string(index)};
        forbid(c, c.ops.size(), verdicts[i].second, false);
        if (onSolution_) onSolution_(result_, index - 1);
      }
    }
    pool.stop();
    for (std::size_t i = 0; i < level.size(); ++i) {
      if (verdicts[i].first > 0)
        forbid(*level[i], verdicts[i].first, verdicts[i].second);
      else
        leave({level[i]}, cut.empty() ? "time limit" : cut);
    }
  }

  void progress(bool final) {
    if (!opt_.progress) return;
    double t = elapsed();
    if (!final && t - lastProgress_ < opt_.progressInterval) return;
    if (final && printedCalls_ == result_.plannerCalls.size() && printedCalls_ > 0) return;
    lastProgress_ = t;
    printedCalls_ = result_.plannerCalls.size();
    const auto& s = result_.search.stats;
    double plannerSeconds = 0;
    for (const auto& c : result_.plannerCalls) plannerSeconds += c.seconds;
    char line[512];
    std::snprintf(line, sizeof line,
                  "stream %7.2fs | planner %zu calls, %.2fs | %lld prefixes | P1 %lld (%lld "
                  "infeasible) P2 %lld (%lld) P3 %lld (%lld) | solutions %zu",
                  t, result_.plannerCalls.size(), plannerSeconds, s.nodes, s.bounds[0],
                  s.infeasible[0], s.bounds[1], s.infeasible[1], s.bounds[2], s.infeasible[2],
                  result_.search.solutions.size());
    *opt_.progress << line;
    if (!result_.plannerCalls.empty()) {
      const PlannerCall& c = result_.plannerCalls.back();
      if (c.skeleton.empty())
        *opt_.progress << " | last call: " << c.status << ", no skeleton";
      else
        *opt_.progress << " | last: " << c.skeleton << " -> " << c.verdict;
    }
    *opt_.progress << "\n" << std::flush;
  }

  const LgpTask& task_;
  external::SkeletonStream& stream_;
  SearchOptions opt_;
  StreamOptions streamOpt_;
  StreamSolutionCallback onSolution_;
  std::vector<std::unique_ptr<BoundWorker>> workers_;
  std::map<Ops, Prefix> prefixes_;
  StreamSearchResult result_;
  std::chrono::steady_clock::time_point start_;
  double lastProgress_ = -1e9;
  std::size_t printedCalls_ = 0;
};

}  // namespace

StreamSearchResult solveSkeletonStream(const LgpTask& task, const BoundEvaluator& evaluator,
                                       external::SkeletonStream& stream,
                                       const SearchOptions& options,
                                       const StreamSolutionCallback& onSolution,
                                       const StreamOptions& streamOptions) {
  StreamSearch s(task, evaluator, stream, options, streamOptions, onSolution);
  return s.run();
}

}  // namespace corvid::lgp
