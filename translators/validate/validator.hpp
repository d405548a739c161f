#pragma once
/// @file
/// Plan validation on the lifted task, independent of the grounder: each step instantiates
/// its action schema with the plan's arguments, evaluates the precondition formula
/// (quantifiers, disjunctions, equality, derived predicates by a stratified fixpoint), applies
/// the effects (conditional and universal ones evaluated in the state before the step; an atom
/// both added and deleted stays true), and at the end checks the goal. Messages follow VAL's
/// style, e.g. "Plan failed to execute: step 3 (stack a b): unsatisfied precondition (clear b)".

#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"
#include "translators/validate/plan_file.hpp"

namespace corvid::validate {

struct ValidationResult {
  bool valid = false;
  /// The plan's cost: the final total-cost when the problem has `(:metric minimize
  /// (total-cost))`, the number of steps otherwise. Meaningful only when valid.
  double cost = 0;
  /// 1-based index of the failing step; 0 when the failure is the goal or the plan is valid.
  int failedStep = 0;
  /// "Plan valid, cost 6", or what failed; plan-file locations are included when known.
  std::string message;
};

/// Validates `steps` against a checked domain/problem pair. Never throws for a bad plan (an
/// unknown action, a wrong argument count, an unknown object or a failing step all give an
/// invalid result); throws InputError only for a task the validator cannot evaluate
/// (non-stratifiable derived predicates).
ValidationResult validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                              const std::vector<PlanStep>& steps);

/// Parses the three files and validates. Throws InputError for malformed files.
ValidationResult validatePlanFiles(const std::string& domainPath, const std::string& problemPath,
                                   const std::string& planPath);

/// "6" for integral costs, "6.5" otherwise.
std::string formatCost(double cost);

}  // namespace corvid::validate
