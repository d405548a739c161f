#pragma once
/// @file
/// Plan files in the IPC format: one `(action arg ...)` per line, `;` comments, names
/// case-insensitive; the timed form `0.000: (action arg ...) [1.000]` is accepted too (the
/// time stamps and durations are ignored, steps keep file order).

#include <string>
#include <vector>

#include "common/diagnostics.hpp"

namespace corvid::validate {

/// One step as written in the plan file, lowercase, with the location of its '('.
struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  SourceLocation where;
  std::vector<SourceLocation> argWhere;  ///< per argument

  /// "(action a b)".
  std::string str() const;
};

/// Parses plan text; `file` is used in locations. Throws InputError for malformed text
/// (unbalanced parentheses, nested lists, stray words).
std::vector<PlanStep> parsePlan(const std::string& text, const std::string& file);

/// Reads and parses a plan file.
std::vector<PlanStep> parsePlanFile(const std::string& path);

}  // namespace corvid::validate
