#pragma once
/// @file
/// The one table that declares every built-in search and heuristic with its options
/// (type, default, range or choices, help). The same declarations parse planner specs,
/// print `corvid plan --help`, and record every setting in PlanResult::settings.
///
/// Spec grammar:
///   spec      := name [ "(" [ argument { "," argument } ] ")" ]
///   argument  := [ option "=" ] value          (positional arguments fill options in order)
///   value     := spec | number | "true" | "false"
/// e.g. `astar(lmcut)`, `wastar(ff,w=3)`, `lazy-gbfs(ff(cost=one),preferred=true)`, `bfs`.

#include <string>
#include <utility>
#include <vector>

namespace corvid::planners {

struct OptionDeclaration {
  enum class Kind { kBool, kInt, kDouble, kChoice, kHeuristic };
  std::string name;
  Kind kind = Kind::kBool;
  std::string defaultValue;
  double lo = 0, hi = 0;             ///< for kInt / kDouble
  std::vector<std::string> choices;  ///< for kChoice
  std::string help;
};

struct ComponentDeclaration {
  std::string name;
  std::string summary;
  std::vector<OptionDeclaration> options;
};

const std::vector<ComponentDeclaration>& searchDeclarations();
const std::vector<ComponentDeclaration>& heuristicDeclarations();

/// A parsed, validated component with every option resolved (defaults filled in).
struct ComponentConfig {
  std::string name;
  /// option -> canonical value text, in declaration order; heuristic-valued options hold
  /// the nested component's canonical spec.
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<ComponentConfig> nested;    ///< heuristic-valued options, in declaration order
  std::vector<std::string> nestedOption;  ///< the option each `nested` entry belongs to

  const std::string& value(const std::string& option) const;
  const ComponentConfig& heuristic(const std::string& option) const;
  bool flag(const std::string& option) const { return value(option) == "true"; }
  double number(const std::string& option) const;
  /// `name(opt=value,...)` with every option.
  std::string canonical() const;
};

/// Parses and validates a search spec. Throws UsageError naming the offending part.
ComponentConfig parseSearchSpec(const std::string& spec);
/// Parses and validates a heuristic spec.
ComponentConfig parseHeuristicSpec(const std::string& spec);

/// The catalogue of searches and heuristics as printed by `corvid plan --help`.
std::string plannerCatalogueHelp();

/// The strongest satisficing configuration: what `corvid plan` runs without options.
const char* defaultPlannerSpec();

}  // namespace corvid::planners
