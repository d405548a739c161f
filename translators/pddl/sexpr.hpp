#pragma once
/// @file
/// The PDDL lexer: turns text into a tree of s-expressions with the line and column of every
/// token. Comments (`;` to the end of the line) are skipped anywhere; symbols are lowercased
/// (PDDL is case-insensitive). Unbalanced parentheses raise InputError pointing at the
/// unclosed `(` or at the stray `)`.

#include <string>
#include <vector>

#include "translators/pddl/ast.hpp"

namespace corvid::pddl {

/// A symbol or a parenthesised list.
struct SExpr {
  bool isList = false;
  std::string symbol;          ///< lowercase text of a symbol
  std::vector<SExpr> items;    ///< the elements of a list
  Loc loc;                     ///< of the symbol or the opening '('
  Loc end;                     ///< of the closing ')' of a list

  bool isSymbol() const { return !isList; }
  bool isSymbol(const char* s) const { return !isList && symbol == s; }
  /// A list whose first element is the symbol `head`.
  bool isListHead(const char* head) const {
    return isList && !items.empty() && items[0].isSymbol(head);
  }
};

/// Maximum nesting of parentheses accepted; deeper input is rejected (protects the stack).
constexpr int kMaxNesting = 512;

/// Reads every top-level s-expression of `text`. `file` is used in error messages.
/// Throws InputError (kInputError) on unbalanced parentheses or excessive nesting.
std::vector<SExpr> readSExprs(const std::string& text, const std::string& file);

}  // namespace corvid::pddl
