#pragma once
/// @file
/// Bound jobs in forked child processes: for evaluators whose solver is not thread-safe.
/// Each job runs in its own child (copy-on-write image of the parent, so the worker and its
/// scene are there already); the outcome comes back as JSON through a pipe. A child may run
/// a chain of two jobs (a P2 and then the P3 it initialises, PoolTask in bound_batch.hpp):
/// each outcome is sent as soon as it exists, as one length-prefixed frame.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "lgp/bound_evaluator.hpp"

namespace corvid::lgp {

/// Serialises the outcome (warmStart is dropped: it is a pointer into the child).
std::string outcomeToText(const BoundOutcome& o);
BoundOutcome outcomeFromText(const std::string& text);

/// Solver traces as JSON: [{"violation": [...], "objective": [...]}, ...] (in the outcome
/// text and in summary.json's evaluations).
nlohmann::json tracesToJson(const std::vector<SolveTrace>& traces);
std::vector<SolveTrace> tracesFromJson(const nlohmann::json& a);

/// "<decimal length>\n<payload>": one message of a child's pipe.
std::string frameText(const std::string& payload);
/// Removes every complete frame from the front of `buffer` and appends its payload to
/// `payloads`; an incomplete tail stays. Throws std::runtime_error on a malformed header.
void takeFrames(std::string& buffer, std::vector<std::string>& payloads);

/// Evaluates `jobs` with `worker`, at most `parallel` children at a time; outcomes[i] gets
/// job i's outcome (status "error: ..." when a child fails). Call from a single-threaded
/// parent only.
void evaluateInChildProcesses(BoundWorker& worker, const std::vector<BoundJob>& jobs,
                              std::vector<BoundOutcome>& outcomes, std::size_t parallel);

/// Children that run one task each and report its outcomes (stage 0, then stage 1 of a
/// chained task) as they arrive; the parent polls them. Single-threaded parent only.
class ChildProcesses {
 public:
  /// Runs in the child: evaluates the task and calls `emit(stage, outcome)` per outcome.
  using Body = std::function<void(const std::function<void(int, const BoundOutcome&)>& emit)>;
  struct Message {
    int ticket = 0;
    int stage = 0;
    BoundOutcome outcome;
  };

  ChildProcesses();
  ~ChildProcesses();  ///< kills and reaps the children still running
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;

  /// Forks a child running `body` for `ticket`, which is to send `stages` outcomes (1 or 2:
  /// with 2, the second is expected only when the first is feasible). A fork or pipe
  /// failure becomes an error outcome of stage 0, returned by the next poll().
  void start(int ticket, int stages, Body body);
  /// Number of children not yet reaped.
  std::size_t running() const;
  /// Waits up to `timeout` seconds (< 0: without limit) for output of any child and returns
  /// the outcomes completed meanwhile, plus an error outcome for each stage a child that
  /// ended owed. Returns at once when no child runs.
  std::vector<Message> poll(double timeout);
  /// Kills every child still running (SIGKILL) and reaps it; their outcomes are dropped.
  void killAll();
  /// User + system CPU seconds used so far by the children not yet reaped (from
  /// /proc/PID/stat; 0 for a child whose entry cannot be read).
  double runningCpuSeconds() const;

 private:
  struct Child;
  std::vector<std::unique_ptr<Child>> children_;
  std::vector<Message> pending_;
};

}  // namespace corvid::lgp
