#include "translators/export/symbolic_part.hpp"

#include <algorithm>

namespace corvid::exporter {
namespace {

using pddl::Effect;
using pddl::Formula;

Formula makeFalse() {
  Formula f;
  f.kind = Formula::Kind::kOr;
  return f;
}

Formula dropIn(const Formula& f, const std::set<std::string>& preds) {
  if (f.kind == Formula::Kind::kAtom && preds.count(f.atom.predicate)) return Formula{};
  Formula g = f;
  for (auto& c : g.children) c = dropIn(c, preds);
  return g;
}

Effect dropIn(const Effect& e, const std::set<std::string>& preds) {
  if ((e.kind == Effect::Kind::kAdd || e.kind == Effect::Kind::kDelete) &&
      preds.count(e.atom.predicate))
    return Effect{};
  Effect g = e;
  for (auto& c : g.children) c = dropIn(c, preds);
  if (g.kind == Effect::Kind::kWhen) g.condition = dropIn(g.condition, preds);
  return g;
}

void collectRead(const Formula& f, std::set<std::string>& out) {
  if (f.kind == Formula::Kind::kAtom) out.insert(f.atom.predicate);
  for (const auto& c : f.children) collectRead(c, out);
}

void collectRead(const Effect& e, std::set<std::string>& out) {
  if (e.kind == Effect::Kind::kWhen) collectRead(e.condition, out);
  for (const auto& c : e.children) collectRead(c, out);
}

}  // namespace

const std::set<std::string>& geometricPredicates() {
  static const std::set<std::string> names = {"touch", "impulse", "stafree", "staon",  "dynfree",
                                              "dynon", "inside",  "above",   "push"};
  return names;
}

std::set<std::string> readPredicates(const pddl::Domain& domain, const pddl::Problem* problem) {
  std::set<std::string> out;
  for (const auto& a : domain.actions) {
    collectRead(a.precondition, out);
    collectRead(a.effect, out);
  }
  for (const auto& r : domain.derived) collectRead(r.body, out);
  if (problem) collectRead(problem->goal, out);
  return out;
}

std::set<std::string> geometricPredicatesOf(const pddl::Domain& domain,
                                            const pddl::Problem* problem) {
  const std::set<std::string> read = readPredicates(domain, problem);
  std::set<std::string> out;
  const std::string during = "-during";
  for (const auto& p : domain.predicates) {
    std::string base = p.name;
    if (base.size() > during.size() &&
        base.compare(base.size() - during.size(), during.size(), during) == 0)
      base = base.substr(0, base.size() - during.size());
    if (geometricPredicates().count(base) && !read.count(p.name)) out.insert(p.name);
  }
  return out;
}

bool isTrue(const Formula& f) {
  return f.kind == Formula::Kind::kTrue || (f.kind == Formula::Kind::kAnd && f.children.empty());
}

bool isFalse(const Formula& f) { return f.kind == Formula::Kind::kOr && f.children.empty(); }

Formula simplify(Formula f) {
  for (auto& c : f.children) c = simplify(c);
  switch (f.kind) {
    case Formula::Kind::kAnd: {
      std::vector<Formula> kids;
      for (auto& c : f.children) {
        if (isTrue(c)) continue;
        if (isFalse(c)) return makeFalse();
        if (c.kind == Formula::Kind::kAnd)
          for (auto& g : c.children) kids.push_back(g);
        else
          kids.push_back(c);
      }
      if (kids.empty()) return Formula{};
      if (kids.size() == 1) return kids[0];
      f.children = std::move(kids);
      return f;
    }
    case Formula::Kind::kOr: {
      std::vector<Formula> kids;
      for (auto& c : f.children) {
        if (isFalse(c)) continue;
        if (isTrue(c)) return Formula{};
        if (c.kind == Formula::Kind::kOr && !c.children.empty())
          for (auto& g : c.children) kids.push_back(g);
        else
          kids.push_back(c);
      }
      if (kids.size() == 1) return kids[0];
      f.children = std::move(kids);
      return f;
    }
    case Formula::Kind::kNot:
      if (isTrue(f.children[0])) return makeFalse();
      if (isFalse(f.children[0])) return Formula{};
      return f;
    case Formula::Kind::kImply:
      if (isTrue(f.children[0])) return f.children[1];
      if (isFalse(f.children[0]) || isTrue(f.children[1])) return Formula{};
      return f;
    case Formula::Kind::kExists:
    case Formula::Kind::kForall:
      if (isTrue(f.children[0]) || isFalse(f.children[0])) return f.children[0];
      return f;
    default: return f;
  }
}

Effect simplify(Effect e) {
  for (auto& c : e.children) c = simplify(c);
  auto empty = [](const Effect& x) { return x.kind == Effect::Kind::kAnd && x.children.empty(); };
  switch (e.kind) {
    case Effect::Kind::kAnd: {
      std::vector<Effect> kids;
      for (auto& c : e.children) {
        if (empty(c)) continue;
        if (c.kind == Effect::Kind::kAnd)
          for (auto& g : c.children) kids.push_back(g);
        else
          kids.push_back(c);
      }
      e.children = std::move(kids);
      return e;
    }
    case Effect::Kind::kForall:
      if (empty(e.children[0])) return Effect{};
      return e;
    case Effect::Kind::kWhen:
      e.condition = simplify(e.condition);
      if (empty(e.children[0]) || isFalse(e.condition)) return Effect{};
      if (isTrue(e.condition)) return e.children[0];
      return e;
    default: return e;
  }
}

void dropPredicates(pddl::Domain& domain, pddl::Problem& problem,
                    const std::set<std::string>& preds) {
  if (preds.empty()) return;
  auto& ps = domain.predicates;
  ps.erase(std::remove_if(ps.begin(), ps.end(),
                          [&](const pddl::PredicateDecl& p) { return preds.count(p.name) > 0; }),
           ps.end());
  auto& rules = domain.derived;
  rules.erase(std::remove_if(rules.begin(), rules.end(),
                             [&](const pddl::DerivedRule& r) { return preds.count(r.predicate) > 0; }),
              rules.end());
  for (auto& r : rules) r.body = simplify(dropIn(r.body, preds));
  for (auto& a : domain.actions) {
    a.precondition = simplify(dropIn(a.precondition, preds));
    a.effect = simplify(dropIn(a.effect, preds));
  }
  auto& init = problem.init;
  init.erase(std::remove_if(init.begin(), init.end(),
                            [&](const pddl::Atom& a) { return preds.count(a.predicate) > 0; }),
             init.end());
  problem.goal = simplify(dropIn(problem.goal, preds));
}

}  // namespace corvid::exporter
