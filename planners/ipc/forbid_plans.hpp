#pragma once
/// @file
/// Forbid-plan reformulation (in the style of Katz, Sohrabi, Udrea and Winterer, "A Novel
/// Iterative Approach to Top-k Planning", ICAPS 2018), on the grounded task: a new task whose
/// plans are exactly the plans of the original that are none of the given forbidden plans
/// and start with none of the given forbidden prefixes.
///
/// The forbidden sequences form a trie. The new task tracks, while a plan still follows the
/// trie, the node it is at (`at_v`, with complements), and otherwise a `diverged` fact. Each
/// original operator o becomes
/// - o/free: applicable once diverged, unchanged otherwise;
/// - o/diverge: while following, at no node that has an o-edge: now diverged;
/// - o/follow(v): at node v with an o-edge to child c that is not a forbidden prefix: moves
///   to c.
/// A goal fact `ok` is false exactly while the plan sits at the end of a forbidden plan, so
/// a plan that extends or stops short of a forbidden plan stays allowed. Plan costs and
/// lengths are unchanged (no auxiliary steps). Size: 2 |O| + (trie edges) operators.

#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::external {

struct ForbidResult {
  task::GroundTask task;                 ///< operators named "oN" (N = index), no arguments
  std::vector<task::OperatorId> origin;  ///< original operator of each new operator
};

/// Builds the reformulated task. `plans` are forbidden as whole sequences, `prefixes` as
/// prefixes (every plan starting with one is forbidden).
ForbidResult forbidPlans(const task::GroundTask& original,
                         const std::vector<std::vector<task::OperatorId>>& plans,
                         const std::vector<std::vector<task::OperatorId>>& prefixes);

}  // namespace corvid::external
