#pragma once
/// @file
/// The normalised lifted task, the grounder's input: every formula is a conjunction of
/// literals (negations pushed to atoms, `imply` eliminated, universal quantifiers expanded
/// over the typed objects, disjunctions split into copies or auxiliary derived predicates,
/// existential variables turned into extra free variables), every effect is a flat list of
/// `forall vars: when condition: literal`.

#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"
#include "translators/pddl/universe.hpp"

namespace corvid::ground {

/// An argument: a variable index (>= 0) or an object id `o` encoded as `-1 - o`.
using Arg = int;
inline Arg objectArg(int object) { return -1 - object; }
inline bool isObjectArg(Arg a) { return a < 0; }
inline int argObject(Arg a) { return -1 - a; }

/// Predicate id reserved for equality.
constexpr int kEqualityPredicate = 0;

struct NLiteral {
  int predicate = -1;
  std::vector<Arg> args;
  bool negated = false;
};

struct NPredicate {
  std::string name;
  int arity = 0;
  bool derived = false;  ///< head of an axiom (declared :derived or auxiliary)
  bool fluent = false;   ///< changed by some effect
  pddl::Loc loc;         ///< declaration, or the formula an auxiliary predicate came from
  std::string file;
};

/// One conditional effect, instantiated for every binding of `vars` that satisfies `condition`.
struct NEffect {
  std::vector<int> vars;
  std::vector<NLiteral> condition;
  NLiteral literal;  ///< negated = delete effect
};

/// A cost term: `value` when `function` is empty, else the value of (function args) in :init.
struct NCost {
  double value = 0;
  std::string function;
  std::vector<Arg> args;
  pddl::Loc loc;
};

/// One disjunct of an action's precondition.
struct NOperator {
  const pddl::Action* action = nullptr;
  int numParams = 0;          ///< variables 0..numParams-1 are the action's parameters
  std::vector<int> preVars;   ///< parameters plus this copy's existential variables
  std::vector<NLiteral> precondition;
  std::vector<NEffect> effects;
  std::vector<NCost> costs;   ///< summed
};

struct NAxiom {
  int head = -1;
  std::vector<Arg> headArgs;
  std::vector<int> vars;  ///< every variable of head and body
  std::vector<NLiteral> body;
};

/// Variable types of one action or axiom (indexed by variable).
struct VarTable {
  std::vector<std::vector<std::string>> types;
  int add(const std::vector<std::string>& t) {
    types.push_back(t);
    return static_cast<int>(types.size()) - 1;
  }
};

struct NormalTask {
  std::vector<NPredicate> predicates;  ///< [0] is "="
  std::vector<NOperator> operators;
  std::vector<VarTable> operatorVars;  ///< per operator
  std::vector<NAxiom> axioms;
  std::vector<VarTable> axiomVars;     ///< per axiom
  std::vector<NLiteral> goal;          ///< ground
  std::vector<NLiteral> init;          ///< ground positive atoms
  bool goalImpossible = false;         ///< the goal simplified to false
};

/// Normalises a checked domain/problem pair. Throws InputError for unsupported
/// constructs (e.g. a cost increase inside a conditional effect).
NormalTask normalize(const pddl::Domain& domain, const pddl::Problem& problem,
                     const pddl::Universe& universe);

}  // namespace corvid::ground
