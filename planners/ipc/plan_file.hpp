#pragma once
/// @file
/// Lenient reading of the plan files external planners write.
///
/// Accepted, one step a line: `(action arg ...)`, optionally preceded by a step number or a
/// start time (`0:`, `0.000:`, `12.5 :`) and followed by a duration (`[1.000]`); names in any
/// case (lowered); `;` comments and blank lines anywhere; several steps on one line. A
/// trailing `; cost = N (unit cost)` comment is read as the declared cost. Anything else is
/// a malformed plan and raises InputError naming file, line and column.

#include <optional>
#include <string>
#include <vector>

namespace corvid::external {

struct PlanStepText {
  std::string name;               ///< lowercase action name
  std::vector<std::string> args;  ///< lowercase object names
  int line = 0;                   ///< 1-based line in the plan file

  /// "(name a b)".
  std::string str() const;
};

struct PlanText {
  std::vector<PlanStepText> steps;
  std::optional<double> declaredCost;  ///< from a `; cost = N` comment, when present
};

/// Parses plan text; `file` names the source in error messages.
PlanText parsePlanText(const std::string& text, const std::string& file);

/// Writes the IPC plan form: one `(name args)` a line, then `; cost = C (unit cost)` or
/// `(general cost)`.
std::string formatPlanText(const std::vector<PlanStepText>& steps, double cost, bool unitCost);

}  // namespace corvid::external
