#pragma once
/// @file
/// Bound jobs in forked child processes: for evaluators whose solver is not thread-safe.
/// Each job runs in its own child (copy-on-write image of the parent, so the worker and its
/// scene are there already); the outcome comes back as JSON through a pipe.

#include <string>
#include <vector>

#include "lgp/bound_evaluator.hpp"

namespace corvid::lgp {

/// Serialises the outcome (warmStart is dropped: it is a pointer into the child).
std::string outcomeToText(const BoundOutcome& o);
BoundOutcome outcomeFromText(const std::string& text);

/// Evaluates `jobs` with `worker`, at most `parallel` children at a time; outcomes[i] gets
/// job i's outcome (status "error: ..." when a child fails). Call from a single-threaded
/// parent only.
void evaluateInChildProcesses(BoundWorker& worker, const std::vector<BoundJob>& jobs,
                              std::vector<BoundOutcome>& outcomes, std::size_t parallel);

}  // namespace corvid::lgp
