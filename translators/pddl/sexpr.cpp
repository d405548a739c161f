#include "translators/pddl/sexpr.hpp"

#include <cctype>

namespace corvid::pddl {

namespace {

bool isDelimiter(char c) {
  return c == '(' || c == ')' || c == ';' || std::isspace(static_cast<unsigned char>(c));
}

}  // namespace

std::vector<SExpr> readSExprs(const std::string& text, const std::string& file) {
  std::vector<SExpr> top;
  // Open lists, innermost last; the tree is built without recursion so that any input depth
  // up to kMaxNesting is safe.
  std::vector<SExpr> open;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto where = [&](const Loc& l) { return SourceLocation{file, l.line, l.column}; };
  auto emit = [&](SExpr&& e) {
    if (open.empty())
      top.push_back(std::move(e));
    else
      open.back().items.push_back(std::move(e));
  };
  while (i < n) {
    char c = text[i];
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++column;
      ++i;
      continue;
    }
    if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    Loc loc{line, column};
    if (c == '(') {
      if (static_cast<int>(open.size()) >= kMaxNesting)
        throw InputError(where(loc), "parentheses nested deeper than " +
                                         std::to_string(kMaxNesting) + " levels");
      SExpr e;
      e.isList = true;
      e.loc = loc;
      open.push_back(std::move(e));
      ++i;
      ++column;
      continue;
    }
    if (c == ')') {
      if (open.empty())
        throw InputError(where(loc), "unbalanced parentheses: ')' without a matching '('");
      SExpr e = std::move(open.back());
      open.pop_back();
      e.end = loc;
      emit(std::move(e));
      ++i;
      ++column;
      continue;
    }
    SExpr e;
    e.loc = loc;
    std::size_t start = i;
    // A '?' starts a new token, as in other PDDL readers: "(aircraft?a)" is "aircraft ?a".
    ++i;
    while (i < n && !isDelimiter(text[i]) && text[i] != '?') ++i;
    e.symbol.reserve(i - start);
    for (std::size_t k = start; k < i; ++k)
      e.symbol.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[k]))));
    column += static_cast<int>(i - start);
    emit(std::move(e));
  }
  if (!open.empty()) {
    // A missing ')' usually shows as a section keyword such as (:action nested inside the
    // previous section; point at that section, which is where the ')' is missing.
    auto isSection = [](const SExpr& e) {
      return e.isList && !e.items.empty() && e.items[0].isSymbol() &&
             e.items[0].symbol.size() > 1 && e.items[0].symbol[0] == ':';
    };
    for (const SExpr& o : open) {
      for (const SExpr& section : o.items) {
        if (!isSection(section)) continue;
        for (const SExpr& inner : section.items) {
          if (!isSection(inner)) continue;
          throw InputError(where(section.loc),
                           "unbalanced parentheses: this '(' of section " +
                               section.items[0].symbol + " is never closed (section " +
                               inner.items[0].symbol + " at line " +
                               std::to_string(inner.loc.line) + " starts inside it)");
        }
      }
    }
    const SExpr& unclosed = open.back();
    throw InputError(where(unclosed.loc),
                     "unbalanced parentheses: this '(' is never closed (end of file reached)");
  }
  return top;
}

}  // namespace corvid::pddl
