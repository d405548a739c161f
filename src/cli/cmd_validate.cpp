#include <iostream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/exit_codes.hpp"
#include "translators/validate/validator.hpp"

namespace {

int run(int argc, char** argv) {
  std::string domain, problem, plan;
  corvid::ArgParser args("corvid validate",
                         "Replays a plan on a PDDL task and checks every precondition and the "
                         "goal, like VAL. Prints \"Plan valid, cost N\" or the first failing "
                         "step with its unsatisfied precondition, or the unsatisfied goal.\n"
                         "Exit 0 when valid, 1 when invalid, 3/4 for malformed or unsupported "
                         "input files.");
  args.positional("DOMAIN", &domain, "PDDL domain file");
  args.positional("PROBLEM", &problem, "PDDL problem file");
  args.positional("PLAN", &plan, "plan file in the IPC format, one (action args) per line");
  if (!args.parse(argc, argv)) return 0;
  corvid::validate::ValidationResult r = corvid::validate::validatePlanFiles(domain, problem, plan);
  std::cout << r.message << "\n";
  return corvid::toInt(r.valid ? corvid::ExitCode::kSuccess : corvid::ExitCode::kPlanInvalid);
}

}  // namespace

CORVID_COMMAND(validate, "replay a plan on a PDDL task and check it (like VAL)", run);
