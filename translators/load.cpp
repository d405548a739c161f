#include "translators/load.hpp"

#include "translators/ground/grounder.hpp"
#include "translators/ground/normal_task.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/pddl/universe.hpp"

namespace corvid::translators {

task::GroundTask groundTask(const pddl::Domain& domain, const pddl::Problem& problem) {
  pddl::Universe universe(domain, &problem);
  ground::NormalTask normal = ground::normalize(domain, problem, universe);
  return ground::groundTask(normal, domain, problem, universe);
}

task::GroundTask loadTask(const std::string& domainPath, const std::string& problemPath) {
  pddl::Domain domain = pddl::parseDomainFile(domainPath);
  pddl::Problem problem = pddl::parseProblemFile(problemPath, domain);
  return groundTask(domain, problem);
}

}  // namespace corvid::translators
