#pragma once
/// @file
/// Pieces every driver of bound solves shares (the skeleton-stream search, the evaluation of
/// one given skeleton): running a batch of bound jobs on the workers, in threads or in forked
/// child processes, and turning outcomes into the records and solutions of a SearchResult.

#include <cstdint>
#include <memory>
#include <vector>

#include "lgp/bound_evaluator.hpp"
#include "lgp/mbts.hpp"

namespace corvid::lgp {

/// Evaluates `jobs` and stores job i's outcome in `outcomes[i]` (resized to jobs.size()).
/// With `processes`, each job runs in a forked child of this process, at most
/// workers.size() at a time, with worker 0 (call from a single-threaded parent); otherwise on
/// min(workers.size(), jobs.size()) threads, one worker each. An exception thrown by a worker
/// becomes an infeasible outcome with status "error: <what>". Precondition: !workers.empty().
void evaluateBoundJobs(const std::vector<std::unique_ptr<BoundWorker>>& workers,
                       const std::vector<BoundJob>& jobs, std::vector<BoundOutcome>& outcomes,
                       bool processes);

/// The summary record of `outcome`: the bound of `level` (1..3) on skeleton `sk` of tree node
/// `node`, merged at `time` (wall seconds since the start of the search).
BoundRecord boundRecord(int node, const pathopt::Skeleton& sk, int level,
                        const BoundOutcome& outcome, double time);

/// Counts `record` in the statistics (bounds, infeasible, bound seconds) and appends it.
void addBoundRecord(SearchResult& result, const BoundRecord& record);

/// The solution of a P3-feasible skeleton: P3 cost and trajectory from `p3`, the bound costs
/// P1..P3 from `boundCost`, found at `time`.
Solution makeSolution(int node, const std::vector<task::OperatorId>& operators,
                      const pathopt::Skeleton& sk, double symbolicCost, const double boundCost[3],
                      const BoundOutcome& p3, double time);

/// A well-mixed 64-bit hash step (splitmix64), for job seeds.
std::uint64_t mixSeed(std::uint64_t x);

}  // namespace corvid::lgp
