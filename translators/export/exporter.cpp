#include "translators/export/exporter.hpp"

#include "translators/export/pddl_writer.hpp"
#include "translators/export/symbolic_part.hpp"
#include "translators/pddl/parser.hpp"

namespace corvid::exporter {

bool ExportedTask::mapStepBack(const std::string& name, const std::vector<std::string>& args,
                               std::string* origName, std::vector<std::string>* origArgs) const {
  if (compat) return compat->mapStepBack(name, args, origName, origArgs);
  *origName = name;
  *origArgs = args;
  return true;
}

ExportedTask exportTask(const pddl::Domain& domain, const pddl::Problem& problem,
                        const ExportOptions& options) {
  ExportedTask out;
  pddl::Domain d = domain;
  pddl::Problem p = problem;
  if (!options.keepGeometric) {
    out.droppedPredicates = geometricPredicatesOf(d, &p);
    dropPredicates(d, p, out.droppedPredicates);
  }
  if (options.compat || options.stripsProfile) {
    CompatOptions co;
    co.stripsProfile = options.stripsProfile;
    co.keepCosts = options.keepCosts;
    co.maxVariantsPerAction = options.maxVariantsPerAction;
    CompatTask t = compileCompat(d, p, co);
    out.domainText = writeCompatDomain(t);
    out.problemText = writeCompatProblem(t);
    out.domain = t.domain;
    out.problem = t.problem;
    out.warnings = t.warnings;
    out.compat = std::move(t);
    return out;
  }
  out.domainText = writeDomain(d, usedRequirements(d, &p));
  out.problemText = writeProblem(p);
  out.domain = std::move(d);
  out.problem = std::move(p);
  return out;
}

ExportedTask exportFiles(const std::string& domainPath, const std::string& problemPath,
                         const ExportOptions& options) {
  pddl::Domain d = pddl::parseDomainFile(domainPath);
  pddl::Problem p = pddl::parseProblemFile(problemPath, d);
  return exportTask(d, p, options);
}

}  // namespace corvid::exporter
