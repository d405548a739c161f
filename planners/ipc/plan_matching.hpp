#pragma once
/// @file
/// Maps the text steps of a plan file to the operators of a grounded task by replaying the
/// plan: each step picks the first operator with that name and those arguments whose
/// precondition holds in the current state (copies of one PDDL action that differ only in
/// a disjunct share name and arguments). Derived facts are evaluated by the task's axioms.

#include <string>
#include <vector>

#include "planners/ipc/plan_file.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::external {

struct MatchedPlan {
  bool valid = false;
  std::vector<task::OperatorId> steps;  ///< the replayed prefix (whole plan when valid)
  double cost = 0;                      ///< sum of operator costs of `steps`
  std::string error;                    ///< why not valid: first failing step or unmet goal
};

/// Replays `plan` on `task` from its initial state and checks the goal.
MatchedPlan matchPlan(const task::GroundTask& task, const std::vector<PlanStepText>& plan);

/// The state reached from the initial state by applying `ops` (no applicability check),
/// derived facts included. Exposed for tests.
std::vector<bool> replayState(const task::GroundTask& task,
                              const std::vector<task::OperatorId>& ops);

/// Evaluates the axioms on `state` (non-derived facts set) in place.
void evaluateAxioms(const task::GroundTask& task, std::vector<bool>& state);

/// True when every literal holds in `state`.
bool holds(const std::vector<task::Literal>& lits, const std::vector<bool>& state);

/// Applies operator `op` to `state` (PDDL semantics: conditions read the old state, add wins
/// over delete), then re-evaluates the axioms.
void applyOperator(const task::GroundTask& task, task::OperatorId op, std::vector<bool>& state);

}  // namespace corvid::external
