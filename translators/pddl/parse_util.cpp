#include "translators/pddl/parse_util.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace corvid::pddl::detail {

void ParseContext::fail(const Loc& l, const std::string& what) const {
  throw InputError(SourceLocation{file, l.line, l.column}, what);
}

void ParseContext::unsupported(const Loc& l, const std::string& what) const {
  throw InputError(SourceLocation{file, l.line, l.column}, what, ExitCode::kUnsupported);
}

const SExpr& ParseContext::expectList(const SExpr& e, const std::string& what) const {
  if (!e.isList) fail(e.loc, "expected " + what + " in parentheses, found '" + e.symbol + "'");
  return e;
}

namespace {

bool isNameText(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c == '?' || c == ':' || c == '(' || c == ')') return false;
  return true;
}

std::string describe(const SExpr& e) { return e.isList ? "'(...)'" : "'" + e.symbol + "'"; }

}  // namespace

const std::string& ParseContext::expectName(const SExpr& e, const std::string& what) const {
  if (e.isList || !isNameText(e.symbol)) fail(e.loc, "expected " + what + ", found " + describe(e));
  return e.symbol;
}

const std::string& ParseContext::expectVariable(const SExpr& e, const std::string& what) const {
  if (e.isList || e.symbol.size() < 2 || e.symbol[0] != '?' || !isNameText(e.symbol.substr(1)))
    fail(e.loc, "expected " + what + " (a variable like ?x), found " + describe(e));
  return e.symbol;
}

std::vector<TypedName> parseTypedList(const ParseContext& ctx, const SExpr& list,
                                      std::size_t first, bool variables) {
  std::vector<TypedName> out;
  std::size_t pendingStart = 0;
  const auto& items = list.items;
  for (std::size_t i = first; i < items.size(); ++i) {
    const SExpr& e = items[i];
    if (e.isSymbol("-")) {
      if (i + 1 >= items.size()) ctx.fail(e.loc, "expected a type after '-'");
      const SExpr& t = items[i + 1];
      std::vector<std::string> types;
      if (t.isList) {
        if (!t.isListHead("either") || t.items.size() < 2)
          ctx.fail(t.loc, "expected a type name or (either type ...) after '-'");
        for (std::size_t k = 1; k < t.items.size(); ++k)
          types.push_back(ctx.expectName(t.items[k], "a type name in (either ...)"));
      } else {
        types.push_back(ctx.expectName(t, "a type name after '-'"));
      }
      if (pendingStart == out.size()) ctx.fail(e.loc, "'-' must follow at least one name");
      for (std::size_t k = pendingStart; k < out.size(); ++k) out[k].types = types;
      pendingStart = out.size();
      ++i;
      continue;
    }
    TypedName n;
    n.loc = e.loc;
    n.name = variables ? ctx.expectVariable(e, "a parameter") : ctx.expectName(e, "a name");
    out.push_back(std::move(n));
  }
  return out;
}

Term parseTerm(const ParseContext& ctx, const SExpr& e) {
  if (e.isList)
    ctx.unsupported(e.loc, "function terms as arguments are not supported (numeric fluents "
                           "beyond total-cost are outside corvid's PDDL subset)");
  Term t;
  t.loc = e.loc;
  if (!e.symbol.empty() && e.symbol[0] == '?')
    t.name = ctx.expectVariable(e, "a variable");
  else
    t.name = ctx.expectName(e, "an object, constant or variable");
  return t;
}

Atom parseAtom(const ParseContext& ctx, const SExpr& e, const std::string& what) {
  ctx.expectList(e, what);
  if (e.items.empty()) ctx.fail(e.loc, "expected " + what + ", found '()'");
  Atom a;
  a.loc = e.loc;
  const SExpr& head = e.items[0];
  if (head.isSymbol("="))
    a.predicate = "=";
  else
    a.predicate = ctx.expectName(head, "a predicate name");
  for (std::size_t i = 1; i < e.items.size(); ++i) a.args.push_back(parseTerm(ctx, e.items[i]));
  return a;
}

namespace {

bool isComparison(const std::string& s) {
  return s == "<" || s == ">" || s == "<=" || s == ">=";
}

std::vector<TypedName> parseQuantifierVars(const ParseContext& ctx, const SExpr& e) {
  if (e.items.size() != 3)
    ctx.fail(e.loc, "expected (" + e.items[0].symbol + " (?vars) body), found " +
                        std::to_string(e.items.size() - 1) + " arguments");
  const SExpr& vars = ctx.expectList(e.items[1], "a variable list");
  return parseTypedList(ctx, vars, 0, true);
}

}  // namespace

Formula parseFormula(const ParseContext& ctx, const SExpr& e) {
  ctx.expectList(e, "a formula");
  Formula f;
  f.loc = e.loc;
  if (e.items.empty()) return f;
  const SExpr& head = e.items[0];
  if (head.isList) ctx.fail(head.loc, "expected a predicate or connective, found '(...)'");
  const std::string& h = head.symbol;
  if (h == "and" || h == "or") {
    f.kind = h == "and" ? Formula::Kind::kAnd : Formula::Kind::kOr;
    for (std::size_t i = 1; i < e.items.size(); ++i)
      f.children.push_back(parseFormula(ctx, e.items[i]));
    if (f.kind == Formula::Kind::kAnd && f.children.empty()) f.kind = Formula::Kind::kTrue;
    return f;
  }
  if (h == "not") {
    if (e.items.size() != 2) ctx.fail(e.loc, "expected (not formula) with exactly one argument");
    f.kind = Formula::Kind::kNot;
    f.children.push_back(parseFormula(ctx, e.items[1]));
    return f;
  }
  if (h == "imply") {
    if (e.items.size() != 3) ctx.fail(e.loc, "expected (imply condition consequence)");
    f.kind = Formula::Kind::kImply;
    f.children.push_back(parseFormula(ctx, e.items[1]));
    f.children.push_back(parseFormula(ctx, e.items[2]));
    return f;
  }
  if (h == "exists" || h == "forall") {
    f.kind = h == "exists" ? Formula::Kind::kExists : Formula::Kind::kForall;
    f.vars = parseQuantifierVars(ctx, e);
    f.children.push_back(parseFormula(ctx, e.items[2]));
    return f;
  }
  if (isComparison(h) || (h == "=" && e.items.size() == 3 && (e.items[1].isList || e.items[2].isList)))
    ctx.unsupported(e.loc, "numeric conditions are not supported (numeric fluents beyond "
                           "total-cost are outside corvid's PDDL subset)");
  if (h == "preference") ctx.unsupported(e.loc, "preferences are not supported");
  if (!h.empty() && h[0] == ':') ctx.fail(head.loc, "expected a formula, found '" + h + "'");
  f.kind = Formula::Kind::kAtom;
  f.atom = parseAtom(ctx, e, "an atom");
  return f;
}

NumericExpr parseNumeric(const ParseContext& ctx, const SExpr& e) {
  NumericExpr x;
  x.loc = e.loc;
  if (e.isSymbol()) {
    if (!parseNumber(e.symbol, &x.value))
      ctx.fail(e.loc, "expected a number or a function term, found '" + e.symbol + "'");
    x.kind = NumericExpr::Kind::kNumber;
    return x;
  }
  if (e.items.empty()) ctx.fail(e.loc, "expected a number or a function term, found '()'");
  const SExpr& head = e.items[0];
  if (head.isSymbol() && (head.symbol == "+" || head.symbol == "-" || head.symbol == "*" ||
                          head.symbol == "/"))
    ctx.unsupported(e.loc, "arithmetic expressions are not supported (only a number or a "
                           "static function term may increase total-cost)");
  x.kind = NumericExpr::Kind::kFunction;
  x.function = parseAtom(ctx, e, "a function term");
  return x;
}

Effect parseEffect(const ParseContext& ctx, const SExpr& e) {
  ctx.expectList(e, "an effect");
  Effect f;
  f.loc = e.loc;
  if (e.items.empty()) return f;
  const SExpr& head = e.items[0];
  if (head.isList) ctx.fail(head.loc, "expected a predicate or effect keyword, found '(...)'");
  const std::string& h = head.symbol;
  if (h == "and") {
    for (std::size_t i = 1; i < e.items.size(); ++i)
      f.children.push_back(parseEffect(ctx, e.items[i]));
    return f;
  }
  if (h == "not") {
    if (e.items.size() != 2) ctx.fail(e.loc, "expected (not atom) with exactly one argument");
    f.kind = Effect::Kind::kDelete;
    f.atom = parseAtom(ctx, e.items[1], "an atom to delete");
    return f;
  }
  if (h == "forall") {
    f.kind = Effect::Kind::kForall;
    f.vars = parseQuantifierVars(ctx, e);
    f.children.push_back(parseEffect(ctx, e.items[2]));
    return f;
  }
  if (h == "when") {
    if (e.items.size() != 3) ctx.fail(e.loc, "expected (when condition effect)");
    f.kind = Effect::Kind::kWhen;
    f.condition = parseFormula(ctx, e.items[1]);
    f.children.push_back(parseEffect(ctx, e.items[2]));
    return f;
  }
  if (h == "increase") {
    if (e.items.size() != 3) ctx.fail(e.loc, "expected (increase (total-cost) value)");
    const SExpr& target = e.items[1];
    if (!target.isList || target.items.size() != 1 || !target.items[0].isSymbol("total-cost"))
      ctx.unsupported(target.loc, "only (increase (total-cost) ...) is supported (numeric "
                                  "fluents beyond total-cost are outside corvid's PDDL subset)");
    f.kind = Effect::Kind::kIncrease;
    f.atom.predicate = "total-cost";
    f.atom.loc = target.loc;
    f.value = parseNumeric(ctx, e.items[2]);
    return f;
  }
  if (h == "decrease" || h == "assign" || h == "scale-up" || h == "scale-down")
    ctx.unsupported(e.loc, "numeric effect '" + h + "' is not supported (numeric fluents "
                           "beyond total-cost are outside corvid's PDDL subset)");
  if (h == "exists" || h == "or" || h == "imply")
    ctx.fail(head.loc, "'" + h + "' is not allowed in an effect");
  if (!h.empty() && h[0] == ':') ctx.fail(head.loc, "expected an effect, found '" + h + "'");
  f.kind = Effect::Kind::kAdd;
  f.atom = parseAtom(ctx, e, "an atom");
  return f;
}

bool parseNumber(const std::string& s, double* value) {
  if (s.empty()) return false;
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end != begin + s.size() || errno != 0 || !std::isfinite(v)) return false;
  // strtod also accepts "inf", "nan" and hex; PDDL numbers are decimal.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
          c == 'e'))
      return false;
  *value = v;
  return true;
}

}  // namespace corvid::pddl::detail
