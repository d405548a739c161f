#pragma once
/// @file
/// Compatibility compilation: rewrites a lifted task into plain PDDL that weak planners
/// read, and remembers how to map their plans back.
///
/// What is compiled away (see docs/external.md for the full account):
/// - quantifiers: expanded over the objects of their types;
/// - disjunctions and `imply` in preconditions: one action copy per disjunct of the DNF;
///   in the goal: one auxiliary zero-effect "goal" action per disjunct that adds a fresh
///   goal fact (these steps are dropped when mapping plans back);
/// - conditional effects: split into action copies, one per combination of "fires" /
///   "fails because literal l is false" of the `when` conditions (exact, exponential;
///   above `maxVariantsPerAction` copies the task is rejected as unsupported);
/// - equality: static predicates `eq`/`neq` (names made unique) listed in `:init`;
/// - an add and a delete of unifiable atoms in one action: copies for "same" and "different"
///   arguments so that "add wins" holds even for planners that apply effects in order;
/// - negative preconditions and goals: a complement predicate `not-p` for each predicate
///   used negatively, kept in step by every effect on `p` and listed in `:init`;
/// - `either` types: static type predicates (all typing, when `stripsProfile`);
/// - action costs: dropped with a warning unless `keepCosts`.
/// The `stripsProfile` (for the npm `strips` planner) also renames every name to lowercase
/// letters and digits (no hyphen, never starting with "and"/"not"), turns constants used in
/// actions into extra parameters, gives every action at least one parameter, one
/// precondition literal and one effect, and orders positive literals first so that no `not`
/// opens an `and`.
/// Derived predicates are kept as they are (a warning says so), except in the strips
/// profile, which rejects them.

#include <map>
#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"

namespace corvid::exporter {

struct CompatOptions {
  bool stripsProfile = false;
  bool keepCosts = false;
  int maxVariantsPerAction = 1024;
  long long maxInitFacts = 2000000;  ///< complement and static facts together
};

/// How an exported action maps back to the original.
struct ActionOrigin {
  std::string action;         ///< original action name
  int numParams = 0;          ///< the first numParams arguments are the original ones
  bool auxiliary = false;     ///< a compilation step with no original (dropped)
};

/// What an exported predicate stands for.
struct PredicateOrigin {
  enum class Kind { kSame, kComplement, kStatic, kGoal };
  Kind kind = Kind::kSame;
  std::string predicate;  ///< original predicate (kSame, kComplement)
};

struct CompatTask {
  pddl::Domain domain;
  pddl::Problem problem;
  std::map<std::string, ActionOrigin> actions;        ///< by exported name
  std::map<std::string, PredicateOrigin> predicates;  ///< by exported name
  std::map<std::string, std::string> objects;         ///< exported name -> original
  std::vector<std::string> warnings;
  bool stripsProfile = false;

  /// Maps a plan step of the exported task back: original action name and arguments;
  /// returns false for auxiliary steps (to be dropped). Unknown names are kept as they are.
  bool mapStepBack(const std::string& name, const std::vector<std::string>& args,
                   std::string* origName, std::vector<std::string>* origArgs) const;
};

/// Compiles `domain` + `problem` (both checked). Throws InputError with
/// ExitCode::kUnsupported when a construct cannot be compiled within the options' bounds.
CompatTask compileCompat(const pddl::Domain& domain, const pddl::Problem& problem,
                         const CompatOptions& options);

/// Writes the compiled task as PDDL (typed lists ungrouped in the strips profile, where the
/// planner's grammar wants a type after every parameter).
std::string writeCompatDomain(const CompatTask& t);
std::string writeCompatProblem(const CompatTask& t);

}  // namespace corvid::exporter
