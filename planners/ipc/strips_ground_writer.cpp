#include "planners/ipc/strips_ground_writer.hpp"

#include <set>
#include <sstream>

namespace corvid::external {

std::optional<exporter::ExportedTask> writeStripsGroundTask(const task::GroundTask& t,
                                                            std::string* why) {
  if (!t.axioms.empty()) {
    *why = "the strips planner takes no derived predicates; the task has " +
           std::to_string(t.axioms.size()) + " axioms";
    return std::nullopt;
  }
  std::set<task::FactId> negated;
  for (const auto& o : t.operators) {
    for (const auto& e : o.effects) {
      if (!e.condition.empty()) {
        *why = "the strips planner takes no conditional effects; operator " + o.str() + " has one";
        return std::nullopt;
      }
    }
    for (const auto& l : o.precondition)
      if (l.negated) negated.insert(l.fact);
  }
  for (const auto& l : t.goal)
    if (l.negated) negated.insert(l.fact);

  auto lit = [](const task::Literal& l) {
    return std::string(l.negated ? "(n" : "(f") + std::to_string(l.fact) + ")";
  };
  std::ostringstream d;
  d << "(define (domain corvidground)\n  (:requirements :strips :typing)\n  (:predicates (tok ?x - "
       "object)";
  for (int f = 0; f < t.numFacts(); ++f) {
    d << " (f" << f << ")";
    if (negated.count(f)) d << " (n" << f << ")";
  }
  d << ")\n";
  exporter::CompatTask names;
  names.stripsProfile = true;
  for (const auto& o : t.operators) {
    d << "  (:action " << o.name
      << "\n    :parameters (?x - object)\n    :precondition (and (tok ?x)";
    for (const auto& l : o.precondition) d << " " << lit(l);
    d << ")\n    :effect (and (tok ?x)";
    std::set<task::FactId> added;
    for (const auto& e : o.effects)
      if (!e.del) added.insert(e.fact);
    for (const auto& e : o.effects) {
      if (e.del && added.count(e.fact)) continue;  // PDDL: the add wins
      const std::string f = std::to_string(e.fact);
      if (e.del) {
        if (negated.count(e.fact)) d << " (n" << f << ")";
        d << " (not (f" << f << "))";
      } else {
        d << " (f" << f << ")";
        if (negated.count(e.fact)) d << " (not (n" << f << "))";
      }
    }
    d << "))\n";
    exporter::ActionOrigin origin;
    origin.action = o.name;
    origin.numParams = 0;
    names.actions[o.name] = origin;
  }
  d << ")\n";

  std::ostringstream p;
  std::set<task::FactId> init(t.init.begin(), t.init.end());
  p << "(define (problem corvidproblem)\n  (:domain corvidground)\n  (:objects t - object)\n"
    << "  (:init (tok t)";
  for (auto f : t.init) p << " (f" << f << ")";
  for (auto f : negated)
    if (!init.count(f)) p << " (n" << f << ")";
  p << ")\n  (:goal (and";
  for (const auto& l : t.goal) p << " " << lit(l);
  p << "))\n)\n";

  exporter::ExportedTask out;
  out.domainText = d.str();
  out.problemText = p.str();
  out.compat = std::move(names);
  return out;
}

}  // namespace corvid::external
