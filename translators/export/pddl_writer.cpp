#include "translators/export/pddl_writer.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace corvid::exporter {
namespace {

using pddl::Effect;
using pddl::Formula;

struct Usage {
  bool typing = false, negative = false, disjunctive = false, equality = false;
  bool existential = false, universal = false, conditional = false, derived = false;
  bool costs = false;
};

void scanFormula(const Formula& f, Usage& u) {
  switch (f.kind) {
    case Formula::Kind::kTrue: break;
    case Formula::Kind::kAtom:
      if (f.atom.predicate == "=") u.equality = true;
      break;
    case Formula::Kind::kNot: u.negative = true; break;
    case Formula::Kind::kAnd: break;
    case Formula::Kind::kOr:
    case Formula::Kind::kImply: u.disjunctive = true; break;
    case Formula::Kind::kExists: u.existential = true; break;
    case Formula::Kind::kForall: u.universal = true; break;
  }
  for (const auto& v : f.vars)
    if (!v.types.empty()) u.typing = true;
  for (const auto& c : f.children) scanFormula(c, u);
}

void scanEffect(const Effect& e, Usage& u) {
  switch (e.kind) {
    case Effect::Kind::kForall:
    case Effect::Kind::kWhen: u.conditional = true; break;
    case Effect::Kind::kIncrease: u.costs = true; break;
    default: break;
  }
  if (e.kind == Effect::Kind::kWhen) scanFormula(e.condition, u);
  for (const auto& v : e.vars)
    if (!v.types.empty()) u.typing = true;
  for (const auto& c : e.children) scanEffect(c, u);
}

bool anyTyped(const std::vector<pddl::TypedName>& names) {
  for (const auto& n : names)
    if (!n.types.empty()) return true;
  return false;
}

std::string number(double v) {
  std::ostringstream s;
  if (std::floor(v) == v && std::fabs(v) < 1e15)
    s << static_cast<long long>(v);
  else {
    s.precision(17);
    s << v;
  }
  return s.str();
}

std::string typeSuffix(const std::vector<std::string>& types) {
  if (types.empty()) return "";
  if (types.size() == 1) return " - " + types[0];
  std::string s = " - (either";
  for (const auto& t : types) s += " " + t;
  return s + ")";
}

/// `a b - t c - u`, grouping consecutive names of the same type.
std::string typedList(const std::vector<pddl::TypedName>& names, bool typed, bool group = true) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += " ";
    s += names[i].name;
    bool last = !group || i + 1 == names.size() || names[i + 1].types != names[i].types;
    if (typed && last) s += typeSuffix(names[i].types);
  }
  return s;
}

std::string numeric(const pddl::NumericExpr& e) {
  if (e.kind == pddl::NumericExpr::Kind::kNumber) return number(e.value);
  return writeAtom(e.function);
}

void indentEffect(const Effect& e, std::ostringstream& out) { out << writeEffect(e); }

}  // namespace

std::vector<std::string> usedRequirements(const pddl::Domain& d, const pddl::Problem* p) {
  Usage u;
  u.typing = !d.types.empty() || anyTyped(d.constants);
  for (const auto& pr : d.predicates) u.typing = u.typing || anyTyped(pr.params);
  for (const auto& a : d.actions) {
    u.typing = u.typing || anyTyped(a.params);
    scanFormula(a.precondition, u);
    scanEffect(a.effect, u);
  }
  for (const auto& r : d.derived) {
    u.derived = true;
    u.typing = u.typing || anyTyped(r.params);
    scanFormula(r.body, u);
  }
  if (!d.functions.empty()) u.costs = true;
  if (p) {
    u.typing = u.typing || anyTyped(p->objects);
    scanFormula(p->goal, u);
    if (p->hasMetric || !p->initValues.empty()) u.costs = true;
  }
  std::vector<std::string> r;
  if (u.typing) r.push_back(":typing");
  if (u.negative) r.push_back(":negative-preconditions");
  if (u.disjunctive) r.push_back(":disjunctive-preconditions");
  if (u.equality) r.push_back(":equality");
  if (u.existential) r.push_back(":existential-preconditions");
  if (u.universal) r.push_back(":universal-preconditions");
  if (u.conditional) r.push_back(":conditional-effects");
  if (u.derived) r.push_back(":derived-predicates");
  if (u.costs) r.push_back(":action-costs");
  if (r.empty()) r.push_back(":strips");
  return r;
}

std::string writeAtom(const pddl::Atom& a) {
  std::string s = "(" + a.predicate;
  for (const auto& t : a.args) s += " " + t.name;
  return s + ")";
}

std::string writeFormula(const Formula& f) {
  auto vars = [&] { return "(" + typedList(f.vars, true) + ")"; };
  switch (f.kind) {
    case Formula::Kind::kTrue: return "(and)";
    case Formula::Kind::kAtom: return writeAtom(f.atom);
    case Formula::Kind::kNot: return "(not " + writeFormula(f.children.at(0)) + ")";
    case Formula::Kind::kAnd:
    case Formula::Kind::kOr: {
      std::string s = f.kind == Formula::Kind::kAnd ? "(and" : "(or";
      for (const auto& c : f.children) s += " " + writeFormula(c);
      return s + ")";
    }
    case Formula::Kind::kImply:
      return "(imply " + writeFormula(f.children.at(0)) + " " + writeFormula(f.children.at(1)) +
             ")";
    case Formula::Kind::kExists: return "(exists " + vars() + " " + writeFormula(f.children.at(0)) + ")";
    case Formula::Kind::kForall: return "(forall " + vars() + " " + writeFormula(f.children.at(0)) + ")";
  }
  return "(and)";
}

std::string writeEffect(const Effect& e) {
  switch (e.kind) {
    case Effect::Kind::kAnd: {
      if (e.children.size() == 1) return writeEffect(e.children[0]);
      std::string s = "(and";
      for (const auto& c : e.children) s += " " + writeEffect(c);
      return s + ")";
    }
    case Effect::Kind::kAdd: return writeAtom(e.atom);
    case Effect::Kind::kDelete: return "(not " + writeAtom(e.atom) + ")";
    case Effect::Kind::kForall:
      return "(forall (" + typedList(e.vars, true) + ") " + writeEffect(e.children.at(0)) + ")";
    case Effect::Kind::kWhen:
      return "(when " + writeFormula(e.condition) + " " + writeEffect(e.children.at(0)) + ")";
    case Effect::Kind::kIncrease:
      return "(increase " + writeAtom(e.atom) + " " + numeric(e.value) + ")";
  }
  return "(and)";
}

std::string writeDomain(const pddl::Domain& d, const std::vector<std::string>& requirements,
                        const WriteStyle& style) {
  const bool g = style.groupTypedLists;
  std::vector<std::string> req = requirements.empty() ? usedRequirements(d) : requirements;
  bool typed = std::find(req.begin(), req.end(), ":typing") != req.end();
  std::ostringstream out;
  out << "(define (domain " << d.name << ")\n  (:requirements";
  for (const auto& r : req) out << " " << r;
  out << ")\n";
  if (!d.types.empty()) out << "  (:types " << typedList(d.types, true, g) << ")\n";
  if (!d.constants.empty()) out << "  (:constants " << typedList(d.constants, typed, g) << ")\n";
  out << "  (:predicates";
  for (const auto& p : d.predicates) {
    out << "\n    (" << p.name;
    if (!p.params.empty()) out << " " << typedList(p.params, typed, g);
    out << ")";
  }
  out << ")\n";
  if (!d.functions.empty()) {
    out << "  (:functions";
    for (const auto& f : d.functions) {
      out << " (" << f.name;
      if (!f.params.empty()) out << " " << typedList(f.params, typed, g);
      out << ")";
    }
    out << " - number)\n";
  }
  for (const auto& r : d.derived) {
    out << "  (:derived (" << r.predicate;
    if (!r.params.empty()) out << " " << typedList(r.params, typed, g);
    out << ")\n    " << writeFormula(r.body) << ")\n";
  }
  for (const auto& a : d.actions) {
    out << "  (:action " << a.name << "\n    :parameters (" << typedList(a.params, typed, g) << ")\n";
    if (a.precondition.kind != Formula::Kind::kTrue)
      out << "    :precondition " << writeFormula(a.precondition) << "\n";
    out << "    :effect ";
    indentEffect(a.effect, out);
    out << ")\n";
  }
  out << ")\n";
  return out.str();
}

std::string writeProblem(const pddl::Problem& p, const std::vector<std::string>& requirements,
                         const WriteStyle& style) {
  const bool g = style.groupTypedLists;
  std::ostringstream out;
  out << "(define (problem " << p.name << ")\n  (:domain " << p.domainName << ")\n";
  if (!requirements.empty()) {
    out << "  (:requirements";
    for (const auto& r : requirements) out << " " << r;
    out << ")\n";
  }
  if (!p.objects.empty()) out << "  (:objects " << typedList(p.objects, true, g) << ")\n";
  out << "  (:init";
  for (const auto& a : p.init) out << "\n    " << writeAtom(a);
  for (const auto& v : p.initValues)
    out << "\n    (= " << writeAtom(v.function) << " " << number(v.value) << ")";
  out << ")\n  (:goal " << writeFormula(p.goal) << ")\n";
  if (p.hasMetric) out << "  (:metric minimize " << numeric(p.metric) << ")\n";
  out << ")\n";
  return out.str();
}

}  // namespace corvid::exporter
