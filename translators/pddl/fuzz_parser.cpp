// libFuzzer entry point for the PDDL front end (built with -DCORVID_FUZZ=ON, see
// scripts/fuzz-pddl.sh). The input is a domain, optionally followed by the line ";;;;" and a
// problem. Every stage must either succeed or raise InputError: any other exception, crash,
// leak or undefined behaviour is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/plan_file.hpp"
#include "translators/validate/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::string separator = "\n;;;;\n";
  std::size_t cut = text.find(separator);
  std::string domainText = text.substr(0, cut);
  try {
    corvid::pddl::Domain domain = corvid::pddl::parseDomain(domainText, "domain.pddl");
    if (cut == std::string::npos) return 0;
    std::string rest = text.substr(cut + separator.size());
    std::size_t cut2 = rest.find(separator);
    corvid::pddl::Problem problem = corvid::pddl::parseProblem(rest.substr(0, cut2), "problem.pddl");
    corvid::pddl::checkProblem(domain, problem);
    // Keep units fast: grounding is exponential in the arity, so only small tasks are ground.
    if (problem.objects.size() + domain.constants.size() <= 40) corvid::translators::groundTask(domain, problem);
    if (cut2 != std::string::npos) {
      auto steps = corvid::validate::parsePlan(rest.substr(cut2 + separator.size()), "plan.txt");
      corvid::validate::validatePlan(domain, problem, steps);
    }
  } catch (const corvid::InputError&) {
  }
  return 0;
}
