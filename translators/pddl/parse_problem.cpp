#include "common/diagnostics.hpp"
#include "translators/pddl/parse_util.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/pddl/sexpr.hpp"

namespace corvid::pddl {

using detail::ParseContext;

namespace {

void parseInit(const ParseContext& ctx, const SExpr& s, Problem* p) {
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const SExpr& e = ctx.expectList(s.items[i], "an initial fact");
    if (e.isListHead("=")) {
      if (e.items.size() != 3 || !e.items[1].isList || e.items[2].isList)
        ctx.fail(e.loc, "expected (= (function args) number) in :init");
      FunctionValue v;
      v.loc = e.loc;
      v.function = detail::parseAtom(ctx, e.items[1], "a function term");
      if (!detail::parseNumber(e.items[2].symbol, &v.value))
        ctx.fail(e.items[2].loc, "expected a number, found '" + e.items[2].symbol + "'");
      p->initValues.push_back(std::move(v));
      continue;
    }
    if (e.isListHead("not"))
      ctx.fail(e.loc, "negative literals are not allowed in :init (facts not listed are false)");
    if (e.isListHead("at") && e.items.size() == 3 && !e.items[1].isList) {
      double t = 0;
      if (detail::parseNumber(e.items[1].symbol, &t))
        ctx.unsupported(e.loc, "timed initial literals are not supported");
    }
    p->init.push_back(detail::parseAtom(ctx, e, "an initial fact"));
  }
}

void parseMetric(const ParseContext& ctx, const SExpr& s, Problem* p) {
  if (s.items.size() != 3 || !s.items[1].isSymbol())
    ctx.fail(s.loc, "expected (:metric minimize (total-cost))");
  if (s.items[1].symbol != "minimize")
    ctx.unsupported(s.items[1].loc, "only (:metric minimize (total-cost)) is supported");
  const SExpr& e = s.items[2];
  if (!e.isList || e.items.size() != 1 || !e.items[0].isSymbol("total-cost"))
    ctx.unsupported(e.loc, "only (:metric minimize (total-cost)) is supported (numeric "
                           "fluents beyond total-cost are outside corvid's PDDL subset)");
  p->hasMetric = true;
  p->metric.kind = NumericExpr::Kind::kFunction;
  p->metric.function.predicate = "total-cost";
  p->metric.function.loc = e.loc;
  p->metric.loc = e.loc;
}

}  // namespace

Problem parseProblem(const std::string& text, const std::string& file) {
  ParseContext ctx{file};
  std::vector<SExpr> top = readSExprs(text, file);
  if (top.empty()) ctx.fail(Loc{1, 1}, "expected (define (problem NAME) ...), found an empty file");
  const SExpr& d = top[0];
  if (!d.isListHead("define")) ctx.fail(d.loc, "expected (define (problem NAME) ...)");
  if (top.size() > 1) ctx.fail(top[1].loc, "unexpected text after the end of (define ...)");
  if (d.items.size() < 2 || !d.items[1].isListHead("problem") || d.items[1].items.size() != 2)
    ctx.fail(d.items.size() < 2 ? d.loc : d.items[1].loc, "expected (problem NAME) after define");
  Problem p;
  p.file = file;
  p.loc = d.loc;
  p.name = ctx.expectName(d.items[1].items[1], "a problem name");
  p.goal.loc = d.loc;
  bool haveDomain = false, haveGoal = false;
  for (std::size_t i = 2; i < d.items.size(); ++i) {
    const SExpr& s = d.items[i];
    if (!s.isList || s.items.empty() || !s.items[0].isSymbol())
      ctx.fail(s.loc, "expected a section like (:init ...) in the problem");
    const std::string& k = s.items[0].symbol;
    if (k == ":domain") {
      if (s.items.size() != 2) ctx.fail(s.loc, "expected (:domain NAME)");
      p.domainName = ctx.expectName(s.items[1], "a domain name");
      p.domainNameLoc = s.items[1].loc;
      haveDomain = true;
    } else if (k == ":requirements") {
      for (std::size_t j = 1; j < s.items.size(); ++j)
        if (s.items[j].isSymbol()) p.requirements.push_back(s.items[j].symbol);
    } else if (k == ":objects") {
      auto o = detail::parseTypedList(ctx, s, 1, false);
      p.objects.insert(p.objects.end(), o.begin(), o.end());
    } else if (k == ":init") {
      parseInit(ctx, s, &p);
    } else if (k == ":goal") {
      if (haveGoal) ctx.fail(s.loc, "duplicate :goal section");
      if (s.items.size() != 2) ctx.fail(s.loc, "expected (:goal formula) with one formula");
      p.goal = detail::parseFormula(ctx, s.items[1]);
      haveGoal = true;
    } else if (k == ":metric") {
      parseMetric(ctx, s, &p);
    } else if (k == ":length") {
      // IPC-1 problems carry a (:length ...) hint for plan length; it has no meaning here.
    } else if (k == ":constraints") {
      ctx.unsupported(s.loc, "state-trajectory constraints are not supported");
    } else {
      ctx.fail(s.items[0].loc, "unknown problem section " + k +
                                   " (expected :domain, :objects, :init, :goal or :metric)");
    }
  }
  if (!haveDomain) ctx.fail(d.loc, "the problem lacks its (:domain NAME) section");
  if (!haveGoal) ctx.fail(d.loc, "the problem lacks its (:goal ...) section");
  return p;
}

Problem parseProblemFile(const std::string& path, const Domain& domain) {
  Problem p = parseProblem(readFile(path), path);
  checkProblem(domain, p);
  return p;
}

}  // namespace corvid::pddl
