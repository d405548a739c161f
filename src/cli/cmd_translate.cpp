#include <iostream>
#include <sstream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "translators/load.hpp"

namespace {

std::string literalText(const corvid::task::GroundTask& t, const corvid::task::Literal& l) {
  std::string s = t.facts[l.fact].str();
  return l.negated ? "(not " + s + ")" : s;
}

/// Writes the grounded task in a readable form, for debugging the front end.
std::string dump(const corvid::task::GroundTask& t) {
  std::ostringstream out;
  out << "; domain " << t.domainName << ", problem " << t.problemName << "\n; " << t.numFacts()
      << " facts, " << t.numOperators() << " operators, " << t.axioms.size() << " axioms"
      << (t.hasActionCosts ? ", action costs" : ", unit costs")
      << (t.goalRelaxedReachable ? "" : ", goal relaxed-unreachable") << "\n";
  out << "facts:\n";
  for (int f = 0; f < t.numFacts(); ++f)
    out << "  " << f << " " << t.facts[f].str() << (t.facts[f].derived ? " derived" : "") << "\n";
  out << "init:";
  for (auto f : t.init) out << " " << t.facts[f].str();
  out << "\ngoal:";
  for (const auto& l : t.goal) out << " " << literalText(t, l);
  out << "\noperators:\n";
  for (const auto& o : t.operators) {
    out << "  " << o.str() << " cost " << o.cost << "\n    pre:";
    for (const auto& l : o.precondition) out << " " << literalText(t, l);
    out << "\n";
    for (const auto& e : o.effects) {
      out << "    eff:";
      if (!e.condition.empty()) {
        out << " when";
        for (const auto& l : e.condition) out << " " << literalText(t, l);
        out << " ->";
      }
      out << (e.del ? " del " : " add ") << t.facts[e.fact].str() << "\n";
    }
  }
  out << "axioms:\n";
  for (const auto& a : t.axioms) {
    out << "  [" << a.stratum << "] " << t.facts[a.head].str() << " <-";
    for (const auto& l : a.body) out << " " << literalText(t, l);
    out << "\n";
  }
  return out.str();
}

int run(int argc, char** argv) {
  std::string domain, problem, output;
  bool summary = false;
  corvid::ArgParser args("corvid translate",
                         "Parses, normalises and grounds a PDDL task and prints the grounded "
                         "task (facts, operators, axioms), for inspecting the front end.");
  args.positional("DOMAIN", &domain, "PDDL domain file");
  args.positional("PROBLEM", &problem, "PDDL problem file");
  args.option("output", &output, "write the dump to this file instead of stdout");
  args.flag("summary", &summary, "print only the counts");
  if (!args.parse(argc, argv)) return 0;
  corvid::task::GroundTask task = corvid::translators::loadTask(domain, problem);
  std::string text = dump(task);
  if (summary) text = text.substr(0, text.find("facts:\n"));
  if (output.empty())
    std::cout << text;
  else
    corvid::writeFileAtomic(output, text);
  return 0;
}

}  // namespace

CORVID_COMMAND(translate, "parse and ground a PDDL task, print the grounded task", run);
