#pragma once
/// @file
/// The TaskPlanner behind every built-in search spec (see planner_catalogue.hpp): compiles
/// the GroundTask, builds the heuristic, runs the search under the limits, and reports the
/// plans in task operator ids with their real (PDDL) costs.

#include <memory>

#include "planners/heuristics/heuristic.hpp"
#include "planners/planner_catalogue.hpp"
#include "planners/task_planner.hpp"

namespace corvid::planners {

class BuiltinPlanner : public TaskPlanner {
 public:
  BuiltinPlanner(ComponentConfig search, unsigned seed);
  std::string name() const override { return search_.canonical(); }
  PlanResult solve(const PlanningInput& input, const Limits& limits) override;

 private:
  ComponentConfig search_;
  unsigned seed_;
};

/// Builds the heuristic a validated config names, for `task`.
std::unique_ptr<Heuristic> makeHeuristic(const ComponentConfig& config, const SearchTask& task);

/// CPU time consumed by this process so far, in seconds.
double processCpuSeconds();

/// Peak resident memory of this process (VmHWM) in MiB, 0 when unknown.
double peakMemoryMiB();

}  // namespace corvid::planners
