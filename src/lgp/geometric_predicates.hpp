#pragma once
/// @file
/// The geometric vocabulary of physical PDDL domains (seed, Table I): which predicate names
/// are geometric, their arity, argument roles, and whether they are kinematic switches or
/// constraints. Geometric predicates may appear only in action effects; the LGP translator
/// turns them into pathopt::ModeEffect records and keeps them out of the symbolic state.
///
/// Persistence: switches (staFree, staOn, dynFree, dynOn, push) always persist until the
/// next switch of the same object. Constraints (touch, impulse, inside, above) hold at the
/// switch slice only; written with the suffix "-during" (e.g. `above-during`) they hold over
/// the whole following phase.

#include <string>

#include "pathopt/skeleton.hpp"

namespace corvid::lgp {

struct GeometricPredicate {
  pathopt::Predicate predicate;
  const char* name;   ///< lowercase PDDL name, e.g. "stafree"
  const char* camel;  ///< spelling of Table I, e.g. "staFree"
  int arity;
  bool isSwitch;      ///< a kinematic switch (creates a joint), always persistent
  const char* roles;  ///< argument roles for documentation and messages
};

/// The entry of `p`.
const GeometricPredicate& geometricPredicate(pathopt::Predicate p);

/// Result of looking up a PDDL predicate name.
struct GeometricMatch {
  const GeometricPredicate* info = nullptr;  ///< null when the name is not geometric
  bool during = false;                       ///< the "-during" form
};

/// Classifies a lowercase PDDL predicate name ("touch", "above-during", ...).
GeometricMatch matchGeometric(const std::string& lowercaseName);

/// The moved object of a switch (the last argument: the child of a joint, the flying or
/// pushed object's frame for dynFree and push is its first resp. second argument).
int switchedObjectIndex(pathopt::Predicate p);

}  // namespace corvid::lgp
