#include <filesystem>
#include <iostream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"
#include "planners/ipc/external_planner.hpp"
#include "translators/export/exporter.hpp"

namespace {

int run(int argc, char** argv) {
  std::string domain, problem, out;
  corvid::exporter::ExportOptions o;
  corvid::ArgParser args(
      "corvid export",
      "Writes the symbolic part of a task as plain PDDL for any IPC planner: OUT/domain.pddl "
      "and OUT/problem.pddl. The geometric predicates of the physical LGP domain are dropped "
      "and the requirements reduced to what the result uses; --compat also compiles away "
      "negative preconditions, conditional effects, disjunctions, quantifiers, equality, "
      "`either` types and action costs (see docs/external.md).");
  args.positional("DOMAIN", &domain, "PDDL domain file");
  args.positional("PROBLEM", &problem, "PDDL problem file");
  args.option("out", &out, "output folder (created when missing)");
  args.flag("compat", &o.compat, "compile away what weak planners lack");
  args.flag("strips", &o.stripsProfile,
            "compat for the npm `strips` planner: also lowercase names without hyphens");
  args.flag("keep-costs", &o.keepCosts, "with --compat: keep action costs (default: dropped)");
  args.flag("keep-geometric", &o.keepGeometric, "keep the geometric predicates");
  args.option("max-variants", &o.maxVariantsPerAction,
              "with --compat: most action copies for conditional effects", 1, 1000000);
  if (!args.parse(argc, argv)) return 0;
  if (out.empty()) throw corvid::UsageError("--out DIR is required");
  auto t = corvid::exporter::exportFiles(domain, problem, o);
  std::filesystem::create_directories(out);
  corvid::writeFileAtomic(out + "/domain.pddl", t.domainText);
  corvid::writeFileAtomic(out + "/problem.pddl", t.problemText);
  for (const auto& w : t.warnings) std::cerr << "corvid export: warning: " << w << "\n";
  if (!t.droppedPredicates.empty()) {
    std::cerr << "corvid export: dropped geometric predicates:";
    for (const auto& p : t.droppedPredicates) std::cerr << " " << p;
    std::cerr << "\n";
  }
  std::cout << "wrote " << out << "/domain.pddl and " << out << "/problem.pddl\n";
  return corvid::toInt(corvid::ExitCode::kSuccess);
}

// The CLI is the one place that knows every planner family: the external adapter registers
// its `external:` prefix here, before main() dispatches (static registration inside a static
// library would be dropped by the linker).
struct RegisterExternal {
  RegisterExternal() { corvid::external::registerExternalPlanners(); }
} registerExternal;

}  // namespace

CORVID_COMMAND(export, "write the symbolic part of a task as plain PDDL (--compat for weak planners)", run);
