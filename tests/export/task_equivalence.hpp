#pragma once
// Comparisons of grounded tasks for the export round trip: exact (canonical strings) for the
// plain export, behavioural (same applicable actions and successors on every state reached
// by a bounded breadth-first exploration) for the compat export.

#include <set>
#include <string>
#include <vector>

#include "translators/export/exporter.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::testing {

/// Empty when equal; otherwise the first difference.
std::string compareExactly(const task::GroundTask& a, const task::GroundTask& b,
                           const std::set<std::string>& ignoredPredicates = {});

/// Empty when the exported (compiled) task behaves like the original on every state of a
/// breadth-first exploration of at most `maxStates` original states.
std::string compareBehaviour(const task::GroundTask& original, const task::GroundTask& exported,
                             const exporter::ExportedTask& map, bool compareCosts,
                             int maxStates, int* statesChecked,
                             const std::set<std::string>& ignoredPredicates = {});

}  // namespace corvid::testing
