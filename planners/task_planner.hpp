#pragma once
/// @file
/// The one interface every task planner implements — built-in searches, external IPC
/// planners, and (later) skeleton sources for the LGP search — so that one conformance
/// suite tests them all and the harness can compare them.

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::planners {

enum class PlanStatus {
  kSolved,       ///< at least one plan; for anytime planners the last is the best
  kUnsolvable,   ///< proved: no plan exists
  kIncomplete,   ///< search space exhausted by an incomplete method, no plan
  kTimeout,      ///< time or expansion limit hit, no plan
  kOutOfMemory,  ///< memory limit hit, no plan
  kError,        ///< crash, invalid output, bad configuration; see `message`
};

const char* planStatusName(PlanStatus s);

/// Limits of one solve. Infinite / negative values mean "no limit".
struct Limits {
  double timeSeconds = std::numeric_limits<double>::infinity();
  double memoryMiB = std::numeric_limits<double>::infinity();
  long long maxExpansions = -1;
  /// Optional external cancellation (e.g. SIGINT or an outer LGP deadline).
  const std::atomic<bool>* cancel = nullptr;
};

/// Termination condition built from Limits: cheap to poll in inner loops.
class Termination {
 public:
  explicit Termination(const Limits& limits);
  /// True once any limit is hit; `expansions` is the caller's count so far.
  bool reached(long long expansions = 0);
  /// Which limit was hit (kTimeout or kOutOfMemory); valid after reached() returned true.
  PlanStatus why() const { return why_; }
  double elapsedSeconds() const;

 private:
  Limits limits_;
  std::chrono::steady_clock::time_point start_;
  PlanStatus why_ = PlanStatus::kTimeout;
  unsigned polls_ = 0;
};

struct Plan {
  std::vector<task::OperatorId> steps;
  double cost = 0;
  double foundAfterSeconds = 0;  ///< since the start of solve()
};

struct SearchStatistics {
  long long expanded = 0;
  long long generated = 0;
  long long evaluated = 0;
  long long reopened = 0;
  double seconds = 0;            ///< wall-clock time of solve()
  double cpuSeconds = 0;         ///< CPU time of this process during solve()
  double peakMemoryMiB = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kError;
  std::vector<Plan> plans;  ///< in the order found; cost non-increasing
  std::string message;      ///< human-readable reason for non-solved statuses
  SearchStatistics stats;
  /// Every setting that determined the run (planner name, options, seed, ...).
  std::vector<std::pair<std::string, std::string>> settings;

  const Plan* best() const { return plans.empty() ? nullptr : &plans.back(); }
};

/// What a planner is given. External planners need the PDDL files; built-in ones the task.
struct PlanningInput {
  const task::GroundTask* task = nullptr;
  std::string domainFile;
  std::string problemFile;
  /// Optional: called with every improving plan as soon as it is found (anytime planners
  /// call it several times), before solve() returns.
  std::function<void(const Plan&)> onPlan;
};

class TaskPlanner {
 public:
  virtual ~TaskPlanner() = default;
  /// The configuration as it would be written on the command line, e.g. "lazy-gbfs(ff)".
  virtual std::string name() const = 0;
  virtual PlanResult solve(const PlanningInput& input, const Limits& limits) = 0;
};

/// Builds a planner from a command-line spec (see `corvid plan --help` for the grammar).
/// Throws UsageError with a precise message for an unknown or malformed spec.
std::unique_ptr<TaskPlanner> makePlanner(const std::string& spec, unsigned seed = 0);

/// Planner families outside this folder (e.g. `external:`) register a factory for a prefix.
using PlannerFactory =
    std::function<std::unique_ptr<TaskPlanner>(const std::string& rest, unsigned seed)>;
void registerPlannerFactory(const std::string& prefix, PlannerFactory factory);

}  // namespace corvid::planners
