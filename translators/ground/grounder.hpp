#pragma once
/// @file
/// Grounding by relaxed reachability: a fixpoint over the relaxed task (delete effects and
/// negative fluent conditions ignored) finds every reachable atom; each operator copy and
/// axiom is then instantiated only for the parameter bindings that the reachable atoms of its
/// positive conditions admit (a join, never a blind enumeration of object tuples, except for
/// variables that no positive condition binds). Static predicates are evaluated and compiled
/// away, `=` is resolved, action costs are read from :init.

#include "translators/ground/normal_task.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::ground {

/// Strata of the derived predicates (index: predicate id; -1 for non-derived ones).
/// Throws InputError when a derived predicate depends negatively on itself.
std::vector<int> stratify(const NormalTask& task);

/// Grounds `task` (normalised from `domain` and `problem`). Throws InputError for missing
/// cost values or non-stratifiable derived predicates.
task::GroundTask groundTask(const NormalTask& task, const pddl::Domain& domain,
                            const pddl::Problem& problem, const pddl::Universe& universe);

}  // namespace corvid::ground
