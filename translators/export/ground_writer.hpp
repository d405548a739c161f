#pragma once
/// @file
/// Writes a grounded task as propositional PDDL: fact i becomes the nullary predicate `fI`,
/// operator j the parameterless action named by the operator (callers give operators
/// PDDL-safe names, e.g. "o12"). Negated facts in preconditions, conditions, axiom bodies
/// and the goal are compiled to complement facts `nI` kept in step by every effect, so the
/// result needs no :negative-preconditions; conditional effects stay `when`, axioms become
/// `:derived` rules, operator costs `(increase (total-cost) c)` when the task has costs.

#include <string>

#include "translators/task/ground_task.hpp"

namespace corvid::exporter {

struct GroundPddl {
  std::string domainText;
  std::string problemText;
};

/// Precondition: operator names are distinct PDDL names without arguments.
GroundPddl writeGroundTask(const task::GroundTask& task);

}  // namespace corvid::exporter
