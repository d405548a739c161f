#pragma once
/// @file
/// The grounded, normalised planning task: the contract between the PDDL front end
/// (translators/, which produces it) and every task planner (planners/, which consumes it).
///
/// Propositional facts with negative preconditions, conditional effects, derived facts
/// computed by stratified axioms, and real-valued action costs. Static facts are compiled
/// away by the grounder; only reachable operators are present. Quantifiers and disjunctions
/// are gone: a disjunctive precondition became several operators that share `name` and
/// `args`, so a plan step maps back to one PDDL action whichever copy was used.

#include <cstdint>
#include <string>
#include <vector>

namespace corvid::task {

using FactId = std::int32_t;
using OperatorId = std::int32_t;

/// A fact, or its negation.
struct Literal {
  FactId fact = -1;
  bool negated = false;
  bool operator==(const Literal& o) const { return fact == o.fact && negated == o.negated; }
};

/// One (possibly conditional) effect: when every literal of `condition` holds in the state
/// *before* the operator is applied, `fact` is added (or deleted when `del`). PDDL semantics:
/// all conditions are evaluated in the old state; when the same fact is both added and
/// deleted, the add wins.
struct Effect {
  std::vector<Literal> condition;
  FactId fact = -1;
  bool del = false;
};

struct Operator {
  std::string name;               ///< PDDL action name, lowercase, e.g. "pick-up"
  std::vector<std::string> args;  ///< object names, lowercase, in parameter order
  std::vector<Literal> precondition;
  std::vector<Effect> effects;
  double cost = 1.0;              ///< 1 without :action-costs

  /// "(pick-up a b)", the IPC plan-file form.
  std::string str() const {
    std::string s = "(" + name;
    for (const auto& a : args) s += " " + a;
    return s + ")";
  }
};

/// Derived fact `head` holds when all of `body` holds. Axioms of one `stratum` may use
/// negated derived facts only of lower strata; evaluation is a fixpoint per stratum,
/// lowest first, starting from "all derived facts false".
struct Axiom {
  std::vector<Literal> body;
  FactId head = -1;
  int stratum = 0;
};

struct Fact {
  std::string predicate;          ///< lowercase predicate name
  std::vector<std::string> args;  ///< lowercase object names
  bool derived = false;           ///< computed by axioms, never an effect

  std::string str() const {
    std::string s = "(" + predicate;
    for (const auto& a : args) s += " " + a;
    return s + ")";
  }
};

struct GroundTask {
  std::string domainName;
  std::string problemName;
  std::vector<Fact> facts;
  std::vector<Operator> operators;
  std::vector<Axiom> axioms;      ///< sorted by stratum
  std::vector<FactId> init;       ///< the non-derived facts true initially
  std::vector<Literal> goal;      ///< conjunction; may mention derived facts
  bool hasActionCosts = false;    ///< the problem minimises total-cost
  /// False when the grounder already proved the goal unreachable (relaxed); planners may
  /// report unsolvable at once.
  bool goalRelaxedReachable = true;

  int numFacts() const { return static_cast<int>(facts.size()); }
  int numOperators() const { return static_cast<int>(operators.size()); }
};

}  // namespace corvid::task
