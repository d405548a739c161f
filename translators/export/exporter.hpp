#pragma once
/// @file
/// The export of a lifted task to plain PDDL for IPC planners: `corvid export`, the external
/// planner adapter and the skeleton streams all go through exportTask().
///
/// Plain export keeps the task as it is, minus the geometric predicates of the physical
/// LGP domain (see symbolic_part.hpp), with requirements reduced to what is used. The
/// `compat` export additionally compiles away what weak planners lack (see compat.hpp).

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "translators/export/compat.hpp"
#include "translators/pddl/ast.hpp"

namespace corvid::exporter {

struct ExportOptions {
  bool keepGeometric = false;  ///< keep touch, impulse, staFree, ... (normally dropped)
  bool compat = false;         ///< compile away what weak planners lack
  bool stripsProfile = false;  ///< compat for the npm `strips` planner (implies compat)
  bool keepCosts = false;      ///< compat only: keep action costs instead of dropping them
  int maxVariantsPerAction = 1024;
};

struct ExportedTask {
  std::string domainText;
  std::string problemText;
  pddl::Domain domain;    ///< the exported lifted domain
  pddl::Problem problem;  ///< the exported lifted problem
  std::set<std::string> droppedPredicates;
  std::optional<CompatTask> compat;  ///< how compat names map back
  std::vector<std::string> warnings;

  /// Maps an exported plan step to the original action and arguments; false for auxiliary
  /// compilation steps, which are dropped from mapped plans.
  bool mapStepBack(const std::string& name, const std::vector<std::string>& args,
                   std::string* origName, std::vector<std::string>* origArgs) const;
};

/// Exports a checked domain/problem pair. Throws InputError (kUnsupported) when the compat
/// compilation cannot handle a construct.
ExportedTask exportTask(const pddl::Domain& domain, const pddl::Problem& problem,
                        const ExportOptions& options);

/// Parses the files, then exports.
ExportedTask exportFiles(const std::string& domainPath, const std::string& problemPath,
                         const ExportOptions& options);

}  // namespace corvid::exporter
