#pragma once
/// @file
/// Internal helpers shared by the domain and problem parsers.

#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"
#include "translators/pddl/sexpr.hpp"

namespace corvid::pddl::detail {

/// Parsing state: the file name for error messages.
struct ParseContext {
  std::string file;

  [[noreturn]] void fail(const Loc& l, const std::string& what) const;
  [[noreturn]] void unsupported(const Loc& l, const std::string& what) const;
  const SExpr& expectList(const SExpr& e, const std::string& what) const;
  const std::string& expectName(const SExpr& e, const std::string& what) const;
  const std::string& expectVariable(const SExpr& e, const std::string& what) const;
};

/// `a b - t c - (either u v) d` from items[first..]; `variables` requires '?' names.
std::vector<TypedName> parseTypedList(const ParseContext& ctx, const SExpr& list,
                                      std::size_t first, bool variables);

Term parseTerm(const ParseContext& ctx, const SExpr& e);
/// `(name t1 ... tn)`; `what` describes the expected thing in errors.
Atom parseAtom(const ParseContext& ctx, const SExpr& e, const std::string& what);
Formula parseFormula(const ParseContext& ctx, const SExpr& e);
Effect parseEffect(const ParseContext& ctx, const SExpr& e);
NumericExpr parseNumeric(const ParseContext& ctx, const SExpr& e);
/// Parses a decimal number; false when `s` is not one.
bool parseNumber(const std::string& s, double* value);

}  // namespace corvid::pddl::detail
