#include "translators/export/ground_writer.hpp"

#include <set>
#include <sstream>

namespace corvid::exporter {

GroundPddl writeGroundTask(const task::GroundTask& t) {
  std::set<task::FactId> negated;
  auto note = [&](const std::vector<task::Literal>& ls) {
    for (const auto& l : ls)
      if (l.negated) negated.insert(l.fact);
  };
  for (const auto& o : t.operators) {
    note(o.precondition);
    for (const auto& e : o.effects) note(e.condition);
  }
  for (const auto& a : t.axioms) note(a.body);
  note(t.goal);
  // A negated derived fact has no effects to maintain a complement: keep the `not`.
  bool keepNot = false;
  for (auto f : negated) keepNot = keepNot || t.facts[f].derived;

  auto lit = [&](const task::Literal& l) {
    std::string f = "f" + std::to_string(l.fact);
    if (!l.negated) return "(" + f + ")";
    if (t.facts[l.fact].derived) return "(not (" + f + "))";
    return "(n" + std::to_string(l.fact) + ")";
  };
  auto conj = [&](const std::vector<task::Literal>& ls) {
    std::string s = "(and";
    for (const auto& l : ls) s += " " + lit(l);
    return s + ")";
  };
  bool conditional = false;
  for (const auto& o : t.operators)
    for (const auto& e : o.effects) conditional = conditional || !e.condition.empty();

  std::ostringstream d;
  d << "(define (domain " << (t.domainName.empty() ? "ground" : t.domainName) << "-ground)\n"
    << "  (:requirements :strips";
  if (keepNot) d << " :negative-preconditions";
  if (conditional) d << " :conditional-effects";
  if (!t.axioms.empty()) d << " :derived-predicates";
  if (t.hasActionCosts) d << " :action-costs";
  d << ")\n  (:predicates";
  for (int f = 0; f < t.numFacts(); ++f) {
    d << " (f" << f << ")";
    if (negated.count(f) && !t.facts[f].derived) d << " (n" << f << ")";
  }
  d << ")\n";
  if (t.hasActionCosts) d << "  (:functions (total-cost) - number)\n";
  for (const auto& a : t.axioms) d << "  (:derived (f" << a.head << ") " << conj(a.body) << ")\n";
  for (const auto& o : t.operators) {
    d << "  (:action " << o.name << "\n    :parameters ()\n    :precondition " << conj(o.precondition)
      << "\n    :effect (and";
    std::set<task::FactId> added;
    for (const auto& e : o.effects)
      if (!e.del && e.condition.empty()) added.insert(e.fact);
    for (const auto& e : o.effects) {
      if (e.del && e.condition.empty() && added.count(e.fact)) continue;  // the add wins
      std::string f = std::to_string(e.fact);
      std::string eff = e.del ? "(not (f" + f + "))" : "(f" + f + ")";
      if (negated.count(e.fact)) eff += e.del ? " (n" + f + ")" : " (not (n" + f + "))";
      if (e.condition.empty())
        d << " " << eff;
      else
        d << " (when " << conj(e.condition) << " (and " << eff << "))";
    }
    if (t.hasActionCosts) {
      std::ostringstream c;
      c.precision(17);
      c << o.cost;
      d << " (increase (total-cost) " << c.str() << ")";
    }
    d << "))\n";
  }
  d << ")\n";

  std::ostringstream p;
  std::set<task::FactId> init(t.init.begin(), t.init.end());
  p << "(define (problem " << (t.problemName.empty() ? "ground" : t.problemName) << ")\n  (:domain "
    << (t.domainName.empty() ? "ground" : t.domainName) << "-ground)\n  (:init";
  for (auto f : t.init) p << " (f" << f << ")";
  for (auto f : negated)
    if (!t.facts[f].derived && !init.count(f)) p << " (n" << f << ")";
  if (t.hasActionCosts) p << " (= (total-cost) 0)";
  p << ")\n  (:goal " << conj(t.goal) << ")\n";
  if (t.hasActionCosts) p << "  (:metric minimize (total-cost))\n";
  p << ")\n";
  return {d.str(), p.str()};
}

}  // namespace corvid::exporter
