// The malformed-input suite: one small file per error kind (tests/pddl/malformed/), each
// asserting the exit code, the message and the line:column it points at.

#include <gtest/gtest.h>

#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"

namespace corvid {
namespace {

std::string dir() { return std::string(CORVID_SOURCE_DIR) + "/tests/pddl/malformed/"; }

struct Case {
  const char* domain;
  const char* problem;  ///< nullptr: the domain alone is parsed
  ExitCode code;
  const char* message;  ///< expected substring of InputError::message()
  const char* file;     ///< the file the error points into
  int line;
  int column;
};

const Case kCases[] = {
    {"unclosed-section.pddl", nullptr, ExitCode::kInputError,
     "unbalanced parentheses: this '(' of section :action is never closed (section :action at line 7 starts inside it)",
     "unclosed-section.pddl", 3, 3},
    {"unclosed-paren.pddl", nullptr, ExitCode::kInputError,
     "unbalanced parentheses: this '(' is never closed", "unclosed-paren.pddl", 4, 37},
    {"stray-close.pddl", nullptr, ExitCode::kInputError,
     "unbalanced parentheses: ')' without a matching '('", "stray-close.pddl", 3, 41},
    {"unknown-predicate.pddl", nullptr, ExitCode::kInputError, "unknown predicate 'holding'",
     "unknown-predicate.pddl", 5, 31},
    {"unknown-type.pddl", nullptr, ExitCode::kInputError, "unknown type 'blok' of ?x",
     "unknown-type.pddl", 5, 18},
    {"wrong-arity.pddl", nullptr, ExitCode::kInputError,
     "wrong number of arguments for predicate on: expected 2, found 1", "wrong-arity.pddl", 5, 19},
    {"duplicate-predicate.pddl", nullptr, ExitCode::kInputError,
     "duplicate predicate 'p' (first declared at line 2)", "duplicate-predicate.pddl", 4, 16},
    {"duplicate-action.pddl", nullptr, ExitCode::kInputError,
     "duplicate action 'a' (first declared at line 3)", "duplicate-action.pddl", 4, 3},
    {"undeclared-variable.pddl", nullptr, ExitCode::kInputError, "undeclared variable ?y",
     "undeclared-variable.pddl", 6, 16},
    {"constant-type-mismatch.pddl", nullptr, ExitCode::kInputError,
     "type mismatch: 't0' is of type table but argument 1 of clear must be of type block",
     "constant-type-mismatch.pddl", 7, 26},
    {"numeric-fluent.pddl", nullptr, ExitCode::kUnsupported,
     "numeric effect 'decrease' is not supported (numeric fluents beyond total-cost",
     "numeric-fluent.pddl", 8, 13},
    {"numeric-fluents-requirement.pddl", nullptr, ExitCode::kUnsupported,
     "requirement :numeric-fluents is not supported", "numeric-fluents-requirement.pddl", 2, 26},
    {"durative-action.pddl", nullptr, ExitCode::kUnsupported, "durative actions are not supported",
     "durative-action.pddl", 3, 3},
    {"derived-in-effect.pddl", nullptr, ExitCode::kInputError,
     "derived predicate q cannot be changed by an effect", "derived-in-effect.pddl", 6, 22},
    {"unknown-section.pddl", nullptr, ExitCode::kInputError, "unknown domain section :axiom",
     "unknown-section.pddl", 3, 4},
    {"bad-not.pddl", nullptr, ExitCode::kInputError,
     "expected (not formula) with exactly one argument", "bad-not.pddl", 5, 19},
    {"empty.pddl", nullptr, ExitCode::kInputError, "found an empty file", "empty.pddl", 1, 1},
    {"trailing-text.pddl", nullptr, ExitCode::kInputError,
     "unexpected text after the end of (define ...)", "trailing-text.pddl", 3, 1},
    {"base-domain.pddl", "unknown-object.pddl", ExitCode::kInputError, "unknown object 'c'",
     "unknown-object.pddl", 5, 17},
    {"base-domain.pddl", "duplicate-object.pddl", ExitCode::kInputError,
     "duplicate object 'a' (first declared at line 3)", "duplicate-object.pddl", 4, 13},
    {"base-domain.pddl", "wrong-domain.pddl", ExitCode::kInputError,
     "problem p1 is for domain 'blocksworld' but the domain is 'base'", "wrong-domain.pddl", 2, 12},
    {"base-domain.pddl", "goal-arity.pddl", ExitCode::kInputError,
     "wrong number of arguments for predicate clear: expected 1, found 2", "goal-arity.pddl", 6, 15},
    {"cost-domain.pddl", "missing-cost.pddl", ExitCode::kInputError,
     "the cost (len b c) of action go has no value in the :init of", "cost-domain.pddl", 8, 63},
    {"cost-domain.pddl", "metric-maximize.pddl", ExitCode::kUnsupported,
     "only (:metric minimize (total-cost)) is supported", "metric-maximize.pddl", 6, 12},
    {"not-stratifiable.pddl", "not-stratifiable-problem.pddl", ExitCode::kInputError,
     "derived predicates are not stratifiable: q depends on its own negation",
     "not-stratifiable.pddl", 3, 3},
};

TEST(PddlMalformed, EachErrorKindHasMessageAndLocation) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(c.domain) + " " + (c.problem ? c.problem : ""));
    try {
      if (c.problem)
        translators::loadTask(dir() + c.domain, dir() + c.problem);
      else
        pddl::parseDomainFile(dir() + c.domain);
      ADD_FAILURE() << "no error raised";
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
      EXPECT_EQ(e.code(), c.code) << e.what();
      EXPECT_EQ(e.where().file, dir() + c.file) << e.what();
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_EQ(e.where().column, c.column) << e.what();
      // The printed form is what editors jump to.
      std::string prefix = dir() + c.file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": error: ";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
}

TEST(PddlMalformed, MissingFileNamesThePath) {
  try {
    pddl::parseDomainFile(dir() + "does-not-exist.pddl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, dir() + "does-not-exist.pddl");
    EXPECT_NE(e.message().find("cannot open file"), std::string::npos);
  }
}

TEST(PddlMalformed, DeepNestingIsRejectedNotCrashing) {
  std::string text = "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition ";
  for (int i = 0; i < 2000; ++i) text += "(not ";
  try {
    pddl::parseDomain(text, "deep.pddl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("nested deeper than"), std::string::npos);
    EXPECT_EQ(e.where().line, 1);
  }
}

}  // namespace
}  // namespace corvid
