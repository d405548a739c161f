#pragma once
/// @file
/// A grounded task as PDDL that the npm `strips` planner reads, for skeleton streams over it
/// (its grammar takes no parameterless action, so the propositional writer of
/// translators/export/ground_writer.hpp does not do).
///
/// Fact i becomes the nullary predicate `fI`, its complement `nI` where a precondition or the
/// goal reads it negated (kept in step by every effect on fact i and listed in `:init` when
/// fact i is initially false). Operator j keeps its name (callers give PDDL-safe names of
/// lowercase letters and digits, e.g. "o12") and gets one typed parameter `?x - object` bound
/// to the single object `t` through a static `(tok ?x)` that opens its precondition and its
/// effect, so that no `not` ever opens an `and`. Action costs are dropped (the planner
/// minimises length). Plans `(o12 t)` map back to `o12` through the returned task's compat
/// table.

#include <optional>
#include <string>

#include "translators/export/exporter.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::external {

/// The strips text of `task`, or nullopt with `*why` set when the task has what the planner
/// cannot take: conditional effects or derived facts.
std::optional<exporter::ExportedTask> writeStripsGroundTask(const task::GroundTask& task,
                                                            std::string* why);

}  // namespace corvid::external
