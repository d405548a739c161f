#pragma once
/// @file
/// Pieces every driver of bound solves shares (the skeleton-stream search, the evaluation of
/// one given skeleton): running a batch of bound jobs on the workers, in threads or in forked
/// child processes, and turning outcomes into the records and solutions of a SearchResult.

#include <cstdint>
#include <functional>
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

/// User + system CPU seconds of this process and of its reaped children (bound processes).
double processCpuSeconds();

/// Seconds of the steady (monotonic) clock, shared by forked children: for deadlines.
double steadySeconds();

/// One unit of work of a BoundPool: a bound job that owns its inputs and, optionally, a
/// chained job, the next level of the same skeleton, that the same worker runs right after
/// the first when that is feasible, with the first outcome as `previous` (in memory, warm
/// start included: a P3 starts from its own P2 also in a child process, without re-solving).
struct PoolTask {
  pathopt::Skeleton skeleton;
  pathopt::BoundLevel level = pathopt::BoundLevel::kPose;
  std::uint64_t seed = 0;
  double timeLimit = 0;                          ///< seconds for the first job; 0 = none
  std::shared_ptr<const BoundOutcome> previous;  ///< outcome one level lower, if any
  BoundEffort effort = BoundEffort::kAll;        ///< of the first job (the chained: kAll)
  bool chained = false;
  pathopt::BoundLevel chainedLevel = pathopt::BoundLevel::kPath;
  std::uint64_t chainedSeed = 0;
  double chainedTimeLimit = 0;  ///< seconds for the chained job; 0 = none
  /// steadySeconds() after which no job should run: both limits are clipped to it (a chained
  /// job that would start after it is not run: kNotStartedStatus). 0 = none.
  double deadline = 0;
};

/// Status of a chained job that did not start because its task's deadline had passed.
extern const char* const kNotStartedStatus;

/// Runs `task` on `worker` and calls `emit(0, first)` and, when chained and the first is
/// feasible, `emit(1, chained)` (infeasible, status kNotStartedStatus, after the deadline). A worker's exception becomes an infeasible outcome with
/// status "error: <what>".
void runPoolTask(BoundWorker& worker, const PoolTask& task,
                 const std::function<void(int, const BoundOutcome&)>& emit);

/// A job queue without batch barriers: tasks start as soon as a slot is free (one slot per
/// worker) and report each outcome as it arrives. In threads, one worker per running task;
/// or in forked child processes (`processes`, call from a single-threaded parent), all
/// copies of worker 0. Which slot runs a task never changes its outcomes, so a caller that
/// merges outcomes in a fixed order stays deterministic.
class BoundPool {
 public:
  struct Event {
    int ticket = 0;
    int stage = 0;       ///< 0: the task's job; 1: its chained job
    BoundOutcome outcome;
    double arrival = 0;  ///< steadySeconds() when the outcome reached the caller
  };

  /// Precondition: !workers.empty(); `workers` outlives the pool.
  BoundPool(const std::vector<std::unique_ptr<BoundWorker>>& workers, bool processes);
  ~BoundPool();  ///< stops: children are killed, threads joined
  BoundPool(const BoundPool&) = delete;
  BoundPool& operator=(const BoundPool&) = delete;

  std::size_t slots() const;
  /// Tasks started whose outcomes have not all been returned by wait().
  std::size_t busy() const;
  /// Starts `task` under `ticket`. Precondition: busy() < slots().
  void start(int ticket, PoolTask task);
  /// Waits up to `timeout` seconds (< 0: without limit) until at least one outcome is there
  /// and returns all that are; returns at once when nothing runs.
  std::vector<Event> wait(double timeout);
  /// CPU seconds used so far by running child processes (processes only; in threads, the
  /// process's own CPU time covers the workers).
  double runningCpuSeconds() const;
  /// Ends every running task (children killed; threads finish their job and are joined);
  /// outcomes not yet returned are dropped.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A well-mixed 64-bit hash step (splitmix64), for job seeds.
std::uint64_t mixSeed(std::uint64_t x);

/// The seed of the bound of level index `levelIndex` (0: P1, 1: P2, 2: P3) of the skeleton
/// `ops`, from the search seed. Every driver uses it (mbts, the skeleton stream, `corvid solve
/// --skeleton`), so a skeleton's bounds get the same seeds whichever search reaches it and
/// in whatever order, and `--skeleton` with the same `--seed` repeats them.
std::uint64_t skeletonSeed(std::uint64_t seed, const std::vector<task::OperatorId>& ops,
                           int levelIndex);

}  // namespace corvid::lgp
