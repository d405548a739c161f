#include "lgp/stream_search.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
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
               const SearchOptions& opt, const StreamSolutionCallback& cb)
      : task_(task), stream_(stream), opt_(opt), onSolution_(cb) {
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
  /// One planner call and the evaluation of its skeleton; false when the search ends.
  bool step() {
    SearchResult& r = result_.search;
    const double remaining = opt_.timeLimit - elapsed();
    if (remaining <= 0) {
      r.status = SearchStatus::kTimeLimit;
      return false;
    }
    planners::Limits limits;
    limits.timeSeconds = remaining;
    std::optional<planners::Plan> plan = stream_.next(limits);
    recordCall();
    if (!plan) return endOfStream();
    ++r.stats.expanded;
    evaluate(plan->steps);
    if (static_cast<int>(r.solutions.size()) < opt_.solutions) return true;
    r.status = SearchStatus::kSolutions;
    return false;
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  PlannerCall& call() { return result_.plannerCalls.back(); }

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
      case planners::PlanStatus::kIncomplete: r.status = SearchStatus::kExhausted; break;
      case planners::PlanStatus::kTimeout: r.status = SearchStatus::kTimeLimit; break;
      default:
        result_.plannerFailed = true;
        r.status = elapsed() >= opt_.timeLimit ? SearchStatus::kTimeLimit : SearchStatus::kExhausted;
        break;
    }
    return false;
  }

  pathopt::Skeleton skeletonOf(const Ops& ops) const {
    pathopt::Skeleton s;
    for (auto op : ops) s.steps.push_back(task_.steps[op]);
    return s;
  }

  std::uint64_t seedOf(const Ops& ops, int li) const {
    std::uint64_t h = mixSeed(opt_.seed + 0x5eed);
    for (auto op : ops) h = mixSeed(h ^ static_cast<std::uint64_t>(op + 1));
    return mixSeed(h ^ static_cast<std::uint64_t>(li + 1));
  }

  double jobTimeLimit(int li) const {
    double remaining = std::max(0.0, opt_.timeLimit - elapsed());
    return opt_.levelTimeLimit[li] > 0 ? std::min(remaining, opt_.levelTimeLimit[li]) : remaining;
  }

  void forbid(const Ops& ops, std::size_t length, std::string verdict) {
    Ops prefix(ops.begin(), ops.begin() + static_cast<std::ptrdiff_t>(length));
    stream_.forbidPrefix(prefix);
    call().verdict = std::move(verdict);
    call().forbidden = skeletonText(skeletonOf(prefix));
  }

  Prefix& prefixNode(const Ops& prefix) {
    auto it = prefixes_.find(prefix);
    if (it == prefixes_.end()) it = prefixes_.emplace(prefix, Prefix{}).first;
    return it->second;
  }

  /// P1 of every prefix not solved before, in batches; the length of the shortest infeasible
  /// prefix, or 0 when all are feasible (or time ran out: `cut`).
  std::size_t evaluatePrefixes(const Ops& ops, bool* cut) {
    const std::size_t n = ops.size();
    std::vector<Prefix*> nodes;
    for (std::size_t k = 1; k <= n; ++k) nodes.push_back(&prefixNode(Ops(ops.begin(), ops.begin() + k)));
    std::size_t k = 0;
    while (k < n) {
      auto firstInfeasible = [&]() -> std::size_t {
        for (std::size_t j = 0; j < n; ++j)
          if (nodes[j]->evaluated && !nodes[j]->p1->feasible) return j + 1;
        return 0;
      };
      if (std::size_t f = firstInfeasible()) return f;
      if (elapsed() >= opt_.timeLimit) {
        *cut = true;
        return 0;
      }
      std::vector<std::size_t> batch;
      for (; k < n && static_cast<int>(batch.size()) < std::max(1, opt_.batchP1); ++k)
        if (!nodes[k]->evaluated) batch.push_back(k);
      if (batch.empty()) break;
      std::vector<pathopt::Skeleton> skeletons;
      std::vector<BoundJob> jobs(batch.size());
      for (std::size_t b : batch) skeletons.push_back(skeletonOf(Ops(ops.begin(), ops.begin() + b + 1)));
      for (std::size_t i = 0; i < batch.size(); ++i) {
        jobs[i].skeleton = &skeletons[i];
        jobs[i].level = pathopt::BoundLevel::kPose;
        jobs[i].seed = seedOf(Ops(ops.begin(), ops.begin() + batch[i] + 1), 0);
        jobs[i].timeLimit = jobTimeLimit(0);
      }
      std::vector<BoundOutcome> outcomes;
      evaluateBoundJobs(workers_, jobs, outcomes, opt_.processes);
      for (std::size_t i = 0; i < batch.size(); ++i) {
        Prefix& p = *nodes[batch[i]];
        p.id = static_cast<int>(++result_.search.stats.nodes);
        addBoundRecord(result_.search, boundRecord(p.id, skeletons[i], 1, outcomes[i], elapsed()));
        p.evaluated = true;
        p.p1 = std::make_shared<BoundOutcome>(std::move(outcomes[i]));
      }
    }
    for (std::size_t j = 0; j < n; ++j)
      if (!nodes[j]->p1->feasible) return j + 1;
    return 0;
  }

  /// One bound job on the whole skeleton at level li (1 = P2, 2 = P3).
  BoundOutcome solveLevel(const Ops& ops, const pathopt::Skeleton& sk, int li, int node,
                          const BoundOutcome* previous) {
    std::vector<BoundJob> jobs(1);
    jobs[0].skeleton = &sk;
    jobs[0].level = static_cast<pathopt::BoundLevel>(li + 1);
    jobs[0].seed = seedOf(ops, li);
    jobs[0].previous = previous;
    jobs[0].timeLimit = jobTimeLimit(li);
    std::vector<BoundOutcome> outcomes;
    evaluateBoundJobs(workers_, jobs, outcomes, opt_.processes);
    addBoundRecord(result_.search, boundRecord(node, sk, li + 1, outcomes[0], elapsed()));
    return std::move(outcomes[0]);
  }

  void evaluate(const Ops& ops) {
    if (static_cast<int>(ops.size()) > opt_.maxDepth) {
      forbid(ops, static_cast<std::size_t>(opt_.maxDepth) + 1, "longer than --max-depth");
      return;
    }
    bool cut = false;
    if (std::size_t k = evaluatePrefixes(ops, &cut)) {
      forbid(ops, k, "P1 infeasible at step " + std::to_string(k));
      return;
    }
    if (cut) {
      call().verdict = "time limit";
      return;
    }
    const Prefix& whole = prefixNode(ops);
    const pathopt::Skeleton sk = skeletonOf(ops);
    if (elapsed() >= opt_.timeLimit) {
      call().verdict = "time limit";
      return;
    }
    BoundOutcome p2 = solveLevel(ops, sk, 1, whole.id, whole.p1.get());
    if (!p2.feasible) {
      forbid(ops, ops.size(), "P2 infeasible");
      return;
    }
    if (elapsed() >= opt_.timeLimit) {
      call().verdict = "time limit";
      return;
    }
    BoundOutcome p3 = solveLevel(ops, sk, 2, whole.id, &p2);
    if (!p3.feasible) {
      forbid(ops, ops.size(), "P3 infeasible");
      return;
    }
    SearchResult& r = result_.search;
    double symCost = 0;
    for (auto op : ops) symCost += task_.stepCost[op];
    const double costs[3] = {whole.p1->cost, p2.cost, p3.cost};
    r.solutions.push_back(makeSolution(whole.id, ops, sk, symCost, costs, p3, r.records.back().time));
    const int index = static_cast<int>(r.solutions.size());
    forbid(ops, ops.size(), "solution " + std::to_string(index));
    if (onSolution_) onSolution_(result_, index - 1);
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
                                       const StreamSolutionCallback& onSolution) {
  StreamSearch s(task, evaluator, stream, options, onSolution);
  return s.run();
}

}  // namespace corvid::lgp
