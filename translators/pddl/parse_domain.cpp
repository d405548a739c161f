#include "common/diagnostics.hpp"
#include "translators/pddl/parse_util.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/pddl/sexpr.hpp"

namespace corvid::pddl {

using detail::ParseContext;

namespace {

/// Finds the single `(define ...)` of a file and checks its header `(kind NAME)`.
const SExpr& findDefine(const ParseContext& ctx, const std::vector<SExpr>& top,
                        const std::string& kind) {
  if (top.empty()) ctx.fail(Loc{1, 1}, "expected (define (" + kind + " NAME) ...), found an empty file");
  const SExpr& d = top[0];
  if (!d.isListHead("define"))
    ctx.fail(d.loc, "expected (define (" + kind + " NAME) ...)");
  if (top.size() > 1)
    ctx.fail(top[1].loc, "unexpected text after the end of (define ...)");
  if (d.items.size() < 2 || !d.items[1].isListHead(kind.c_str()) || d.items[1].items.size() != 2)
    ctx.fail(d.items.size() < 2 ? d.loc : d.items[1].loc, "expected (" + kind + " NAME) after define");
  ctx.expectName(d.items[1].items[1], "a " + kind + " name");
  return d;
}

void parseRequirements(const ParseContext& ctx, const SExpr& s, std::vector<std::string>* out) {
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& r = s.items[i];
    if (!r.isSymbol() || r.symbol.size() < 2 || r.symbol[0] != ':')
      ctx.fail(r.loc, "expected a requirement like :strips");
    if (r.symbol == ":durative-actions" || r.symbol == ":numeric-fluents" ||
        r.symbol == ":fluents" || r.symbol == ":time" || r.symbol == ":timed-initial-literals" ||
        r.symbol == ":preferences" || r.symbol == ":constraints")
      ctx.unsupported(r.loc, "requirement " + r.symbol + " is not supported by corvid");
    out->push_back(r.symbol);
  }
}

Action parseAction(const ParseContext& ctx, const SExpr& s) {
  Action a;
  a.loc = s.loc;
  if (s.items.size() < 2) ctx.fail(s.loc, "expected (:action NAME ...)");
  a.name = ctx.expectName(s.items[1], "an action name");
  a.precondition.loc = s.loc;
  a.effect.loc = s.loc;
  bool seen[3] = {false, false, false};
  for (std::size_t i = 2; i < s.items.size(); i += 2) {
    const SExpr& key = s.items[i];
    if (!key.isSymbol() || key.symbol.empty() || key.symbol[0] != ':')
      ctx.fail(key.loc, "expected :parameters, :precondition or :effect in action " + a.name);
    if (i + 1 >= s.items.size()) ctx.fail(key.loc, "expected a value after " + key.symbol);
    const SExpr& value = s.items[i + 1];
    int slot = key.symbol == ":parameters" ? 0 : key.symbol == ":precondition" ? 1
             : key.symbol == ":effect"     ? 2 : -1;
    if (slot < 0) {
      if (key.symbol == ":duration" || key.symbol == ":condition")
        ctx.unsupported(key.loc, "durative actions are not supported");
      ctx.fail(key.loc, "unknown action field " + key.symbol +
                            " (expected :parameters, :precondition or :effect)");
    }
    if (seen[slot]) ctx.fail(key.loc, "duplicate " + key.symbol + " in action " + a.name);
    seen[slot] = true;
    if (slot == 0)
      a.params = detail::parseTypedList(ctx, ctx.expectList(value, "a parameter list"), 0, true);
    else if (slot == 1)
      a.precondition = detail::parseFormula(ctx, value);
    else
      a.effect = detail::parseEffect(ctx, value);
  }
  return a;
}

DerivedRule parseDerived(const ParseContext& ctx, const SExpr& s) {
  if (s.items.size() != 3) ctx.fail(s.loc, "expected (:derived (predicate ?x ...) formula)");
  DerivedRule r;
  r.loc = s.loc;
  const SExpr& head = ctx.expectList(s.items[1], "the derived predicate (name ?x ...)");
  if (head.items.empty()) ctx.fail(head.loc, "expected (name ?x ...), found '()'");
  r.predicate = ctx.expectName(head.items[0], "a predicate name");
  r.params = detail::parseTypedList(ctx, head, 1, true);
  r.body = detail::parseFormula(ctx, s.items[2]);
  return r;
}

}  // namespace

Domain parseDomain(const std::string& text, const std::string& file) {
  ParseContext ctx{file};
  std::vector<SExpr> top = readSExprs(text, file);
  const SExpr& d = findDefine(ctx, top, "domain");
  Domain dom;
  dom.file = file;
  dom.loc = d.loc;
  dom.name = d.items[1].items[1].symbol;
  for (std::size_t i = 2; i < d.items.size(); ++i) {
    const SExpr& s = d.items[i];
    if (!s.isList || s.items.empty() || !s.items[0].isSymbol())
      ctx.fail(s.loc, "expected a section like (:predicates ...) in the domain");
    const std::string& k = s.items[0].symbol;
    if (k == ":requirements") {
      parseRequirements(ctx, s, &dom.requirements);
    } else if (k == ":types") {
      auto t = detail::parseTypedList(ctx, s, 1, false);
      dom.types.insert(dom.types.end(), t.begin(), t.end());
    } else if (k == ":constants") {
      auto c = detail::parseTypedList(ctx, s, 1, false);
      dom.constants.insert(dom.constants.end(), c.begin(), c.end());
    } else if (k == ":predicates") {
      for (std::size_t j = 1; j < s.items.size(); ++j) {
        const SExpr& p = ctx.expectList(s.items[j], "a predicate declaration (name ?x ...)");
        if (p.items.empty()) ctx.fail(p.loc, "expected (name ?x ...), found '()'");
        PredicateDecl decl;
        decl.loc = p.loc;
        decl.name = ctx.expectName(p.items[0], "a predicate name");
        decl.params = detail::parseTypedList(ctx, p, 1, true);
        dom.predicates.push_back(std::move(decl));
      }
    } else if (k == ":functions") {
      for (std::size_t j = 1; j < s.items.size(); ++j) {
        const SExpr& p = s.items[j];
        if (p.isSymbol("-")) {
          if (j + 1 >= s.items.size()) ctx.fail(p.loc, "expected a type after '-'");
          const SExpr& t = s.items[j + 1];
          if (!t.isSymbol("number"))
            ctx.unsupported(t.loc, "only functions of type number are supported");
          ++j;
          continue;
        }
        ctx.expectList(p, "a function declaration (name ?x ...)");
        if (p.items.empty()) ctx.fail(p.loc, "expected (name ?x ...), found '()'");
        FunctionDecl decl;
        decl.loc = p.loc;
        decl.name = ctx.expectName(p.items[0], "a function name");
        decl.params = detail::parseTypedList(ctx, p, 1, true);
        dom.functions.push_back(std::move(decl));
      }
    } else if (k == ":action") {
      dom.actions.push_back(parseAction(ctx, s));
    } else if (k == ":derived") {
      dom.derived.push_back(parseDerived(ctx, s));
    } else if (k == ":durative-action") {
      ctx.unsupported(s.loc, "durative actions are not supported");
    } else if (k == ":constraints") {
      ctx.unsupported(s.loc, "state-trajectory constraints are not supported");
    } else {
      ctx.fail(s.items[0].loc, "unknown domain section " + k +
                                   " (expected :requirements, :types, :constants, :predicates, "
                                   ":functions, :action or :derived)");
    }
  }
  checkDomain(dom);
  return dom;
}

Domain parseDomainFile(const std::string& path) { return parseDomain(readFile(path), path); }

}  // namespace corvid::pddl
