#pragma once
/// @file
/// The lifted PDDL abstract syntax tree produced by the parser (translators/pddl/parser.hpp)
/// and consumed by the grounder, the plan validator, the PDDL exporter and the LGP
/// translator.
///
/// Conventions, valid for every node:
/// - all names are lowercase (PDDL is case-insensitive); variables keep their leading '?';
/// - every node carries `loc`, the line and column (1-based) of its first token in the file
///   named by the enclosing Domain::file or Problem::file;
/// - a list of types with more than one entry is an `(either t1 t2 ...)`; an empty list means
///   the root type "object".
/// After a successful parse plus semantic check (checkDomain/checkProblem) every predicate,
/// type, constant, object, function and variable referenced is declared and arities match.

#include <string>
#include <vector>

#include "common/diagnostics.hpp"

namespace corvid::pddl {

/// Line and column of a token, 1-based; 0 means unknown. The file is the Domain's or Problem's.
struct Loc {
  int line = 0;
  int column = 0;
};

/// A name with a (possibly `either`) type: a parameter, a quantified variable, a constant,
/// an object, or a type with its parent types.
struct TypedName {
  std::string name;                ///< e.g. "?x", "a", "truck"
  std::vector<std::string> types;  ///< empty = "object"; several = (either ...)
  Loc loc;
};

/// An argument of an atom: a variable ("?x") or a constant/object name.
struct Term {
  std::string name;
  Loc loc;
  bool isVariable() const { return !name.empty() && name[0] == '?'; }
};

/// `(pred t1 ... tn)`. Equality is the predicate "=" with two arguments. Also used for
/// function terms `(f t1 ... tn)` inside numeric expressions.
struct Atom {
  std::string predicate;
  std::vector<Term> args;
  Loc loc;
};

/// A goal description (precondition, goal, derived-predicate body, `when` condition).
struct Formula {
  enum class Kind {
    kTrue,    ///< `()` or `(and)`
    kAtom,    ///< `atom`
    kNot,     ///< children[0]
    kAnd,     ///< children
    kOr,      ///< children
    kImply,   ///< children[0] -> children[1]
    kExists,  ///< vars, children[0]
    kForall,  ///< vars, children[0]
  };
  Kind kind = Kind::kTrue;
  Atom atom;
  std::vector<Formula> children;
  std::vector<TypedName> vars;
  Loc loc;
};

/// A numeric expression in an `increase` or in the metric: a number or a function term.
struct NumericExpr {
  enum class Kind { kNumber, kFunction };
  Kind kind = Kind::kNumber;
  double value = 0;
  Atom function;  ///< kFunction: the function name in `predicate`, its arguments
  Loc loc;
};

/// An effect.
struct Effect {
  enum class Kind {
    kAnd,       ///< children (empty for `()` / `(and)`)
    kAdd,       ///< atom becomes true
    kDelete,    ///< `(not atom)`: atom becomes false
    kForall,    ///< vars, children[0]
    kWhen,      ///< condition, children[0]
    kIncrease,  ///< `(increase (total-cost) value)`: `atom` is the fluent (total-cost)
  };
  Kind kind = Kind::kAnd;
  Atom atom;
  std::vector<Effect> children;
  std::vector<TypedName> vars;
  Formula condition;
  NumericExpr value;
  Loc loc;
};

struct PredicateDecl {
  std::string name;
  std::vector<TypedName> params;
  Loc loc;
};

/// `(:functions (f ?x - t) - number)`. corvid supports only `total-cost` as a fluent and
/// other functions as static values used by `increase (total-cost) ...`.
struct FunctionDecl {
  std::string name;
  std::vector<TypedName> params;
  Loc loc;
};

struct Action {
  std::string name;
  std::vector<TypedName> params;
  Formula precondition;  ///< kTrue when absent
  Effect effect;         ///< empty kAnd when absent
  Loc loc;
};

/// `(:derived (head ?x - t ...) body)`. Several rules may share a head predicate.
struct DerivedRule {
  std::string predicate;
  std::vector<TypedName> params;
  Formula body;
  Loc loc;
};

struct Domain {
  std::string file;  ///< path given to the parser, used in error messages
  std::string name;
  Loc loc;
  std::vector<std::string> requirements;  ///< e.g. ":strips", ":typing"; hints only
  std::vector<TypedName> types;           ///< each type with its parents (`types`)
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<Action> actions;
  std::vector<DerivedRule> derived;

  SourceLocation where(const Loc& l) const { return SourceLocation{file, l.line, l.column}; }
  const PredicateDecl* findPredicate(const std::string& n) const;
  const FunctionDecl* findFunction(const std::string& n) const;
  const Action* findAction(const std::string& n) const;
  /// True when `predicate` is the head of some `:derived` rule.
  bool isDerived(const std::string& predicate) const;
};

/// `(= (f a b) 3)` in `:init`.
struct FunctionValue {
  Atom function;
  double value = 0;
  Loc loc;
};

struct Problem {
  std::string file;
  std::string name;
  std::string domainName;
  Loc loc;
  Loc domainNameLoc;  ///< of NAME in (:domain NAME)
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;                 ///< ground atoms true initially
  std::vector<FunctionValue> initValues;  ///< ground function values
  Formula goal;
  bool hasMetric = false;  ///< `(:metric minimize (total-cost))` present
  NumericExpr metric;      ///< the minimised expression when hasMetric

  SourceLocation where(const Loc& l) const { return SourceLocation{file, l.line, l.column}; }
};

}  // namespace corvid::pddl
