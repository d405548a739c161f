#pragma once
/// @file
/// The symbolic part of a task: the lifted task without the predicates a geometric backend
/// evaluates. Dropped predicates disappear from declarations, effects, `:init` and derived
/// rules; a dropped atom inside a precondition, goal or `when` condition is replaced by
/// "true" (the backend checks it), and the formulas are simplified.

#include <set>
#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"

namespace corvid::exporter {

/// The geometric predicates of corvid's physical LGP domain (domains/physical.pddl, seed
/// Table I): touch, impulse, staFree, staOn, dynFree, dynOn, inside, above, push, lowercase,
/// and their phase-long "-during" forms.
const std::set<std::string>& geometricPredicates();

/// The predicates of `domain` that are geometric by name (see geometricPredicates()),
/// whether a plain or a "-during" form, and occur only in effects: a predicate that some
/// precondition, `when` condition, derived rule or the goal reads is symbolic (e.g. the
/// static `above` of miconic) and stays.
std::set<std::string> geometricPredicatesOf(const pddl::Domain& domain,
                                            const pddl::Problem* problem = nullptr);

/// The predicates read by preconditions, `when` conditions, derived rules and the goal.
std::set<std::string> readPredicates(const pddl::Domain& domain, const pddl::Problem* problem);

/// Removes `predicates` from the domain and the problem (see the file comment).
void dropPredicates(pddl::Domain& domain, pddl::Problem& problem,
                    const std::set<std::string>& predicates);

/// Simplifies a formula: `(and)`-true children dropped, empty `or` is false, nested `and`s
/// flattened, `not` of constants folded. False is represented as an `or` with no children.
pddl::Formula simplify(pddl::Formula f);
/// Simplifies an effect: empty `and`s and `forall`/`when` over nothing removed; a `when`
/// whose condition is false removed, whose condition is true unwrapped.
pddl::Effect simplify(pddl::Effect e);

bool isTrue(const pddl::Formula& f);
bool isFalse(const pddl::Formula& f);

}  // namespace corvid::exporter
