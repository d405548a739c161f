#include "lgp/bound_batch.hpp"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>

#include "lgp/outcome_pipe.hpp"

namespace corvid::lgp {

void evaluateBoundJobs(const std::vector<std::unique_ptr<BoundWorker>>& workers,
                       const std::vector<BoundJob>& jobs, std::vector<BoundOutcome>& outcomes,
                       bool processes) {
  outcomes.assign(jobs.size(), BoundOutcome{});
  if (jobs.empty()) return;
  if (processes) {
    evaluateInChildProcesses(*workers[0], jobs, outcomes, workers.size());
    return;
  }
  // Job i goes to worker i mod n: which worker solves a job never changes its outcome.
  const std::size_t n = std::min(workers.size(), jobs.size());
  auto stride = [&](std::size_t first) {
    for (std::size_t i = first; i < jobs.size(); i += n) {
      try {
        outcomes[i] = workers[first]->evaluate(jobs[i]);
      } catch (const std::exception& e) {
        outcomes[i].feasible = false;
        outcomes[i].status = std::string("error: ") + e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n; ++t) threads.emplace_back(stride, t);
  stride(0);
  for (auto& t : threads) t.join();
}

BoundRecord boundRecord(int node, const pathopt::Skeleton& sk, int level, const BoundOutcome& o,
                        double time) {
  return BoundRecord{node,          skeletonText(sk), level,        o.feasible, o.cost,
                     o.eqViolation, o.ineqViolation,  o.iterations, o.seconds,  time,
                     o.status};
}

void addBoundRecord(SearchResult& result, const BoundRecord& record) {
  const int li = record.level - 1;
  ++result.stats.bounds[li];
  result.stats.boundSeconds[li] += record.seconds;
  if (!record.feasible) ++result.stats.infeasible[li];
  result.records.push_back(record);
}

Solution makeSolution(int node, const std::vector<task::OperatorId>& operators,
                      const pathopt::Skeleton& sk, double symbolicCost, const double boundCost[3],
                      const BoundOutcome& p3, double time) {
  return Solution{
      node,      time, p3.cost,      symbolicCost, {boundCost[0], boundCost[1], boundCost[2]},
      operators, sk,   p3.trajectory};
}

std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace corvid::lgp
