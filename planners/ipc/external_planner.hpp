#pragma once
/// @file
/// Any classical planner with the usual IPC command line, behind the TaskPlanner interface.
///
/// `makePlanner("external:SPEC")` (after registerExternalPlanners()) accepts
/// - a preset name: `fd-ALIAS` (Fast Downward's `--alias ALIAS`, e.g. fd-lama-first,
///   fd-seq-opt-lmcut), `fd-astar-lmcut`, `fd-astar-blind`, `fd-gbfs-ff`, `pyperplan`,
///   `pyperplan-gbf-hff`, `pyperplan-astar-lmcut`, `strips` (the npm planner through
///   scripts/strips-planner);
/// - a planutils-style program name found on PATH, run as `NAME domain problem`;
/// - a command template with the placeholders {domain} {problem} {plan} (absolute paths in
///   the call's own temporary folder) and {time} (whole seconds, at least 1) {memory} (MiB);
///   it runs under /bin/sh. Prefix the template with `compat:` or `strips-compat:` to give
///   the planner the compatibility export instead of the plain one.
/// Each solve() exports the task (translators/export) into a fresh temporary folder, runs
/// the planner there under the time and memory limits (process group killed at the limit),
/// collects every plan file it wrote (the {plan} file and {plan}.1..N, sas_plan and
/// sas_plan.1..N, problem.pddl.soln, plan, plan.1..N), parses each leniently, maps compat
/// names back, and validates each against the grounded task. Statuses: kSolved when at least
/// one plan validates; otherwise kError for malformed or invalid plans, crashes and unknown
/// exit codes (with the planner's stderr tail), kTimeout, kOutOfMemory, kUnsolvable and
/// kIncomplete from the limits and the planner's exit code convention.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/task_planner.hpp"
#include "translators/export/exporter.hpp"

namespace corvid::external {

/// How a planner's exit code is read.
enum class ExitConvention {
  kCorvid,       ///< corvid's table: 10 unsolvable, 11 incomplete, 12 timeout, 13 memory
  kFastDownward, ///< driver/returncodes.py: 10/11 unsolvable, 12 incomplete, 20/22 memory, 21/23/24 time
  kGeneric,      ///< only 0 means success; anything else is an error
};

struct ExternalConfig {
  std::string name;             ///< the spec after "external:", for name() and logs
  std::string commandTemplate;  ///< run by /bin/sh after placeholder substitution
  ExitConvention exits = ExitConvention::kCorvid;
  bool compat = false;          ///< give the planner the compat export
  bool stripsProfile = false;   ///< the compat export for the npm strips planner
  bool optimal = false;         ///< the planner proves optimal costs (for tests and logs)
  double graceSeconds = 1.0;    ///< between SIGTERM and SIGKILL at the time limit
};

/// The preset of that name, or nullopt. Does not check that the program is installed.
std::optional<ExternalConfig> presetConfig(const std::string& name);

/// Names of all presets (fd-ALIAS stands for any alias).
std::vector<std::string> presetNames();

/// Builds the config for a spec (see the file comment). Throws UsageError when a preset's
/// program is not on PATH or the spec is empty.
ExternalConfig parseExternalSpec(const std::string& spec);

class ExternalPlanner : public planners::TaskPlanner {
 public:
  explicit ExternalPlanner(ExternalConfig config);
  std::string name() const override { return "external:" + config_.name; }
  planners::PlanResult solve(const planners::PlanningInput& input,
                             const planners::Limits& limits) override;

  /// Runs the planner on an already exported task; plans are mapped back with `exported`
  /// and validated against `task` (the grounded original). Used by skeleton streams.
  /// When `domain` and `problem` (the lifted original) are given, every plan is also
  /// checked by corvid's plan validator (translators/validate), whose message is reported.
  planners::PlanResult solveExported(const exporter::ExportedTask& exported,
                                     const task::GroundTask& task,
                                     const planners::Limits& limits,
                                     const pddl::Domain* domain = nullptr,
                                     const pddl::Problem* problem = nullptr);

  const ExternalConfig& config() const { return config_; }

 private:
  ExternalConfig config_;
};

/// Registers the "external:" prefix with planners::makePlanner. Idempotent.
void registerExternalPlanners();

}  // namespace corvid::external
