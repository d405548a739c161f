#pragma once
/// @file
/// Evaluating one given skeleton instead of searching (`corvid solve --skeleton`, tests):
/// P1, then P2, then P3 as long as the previous level is feasible.

#include <string>
#include <vector>

#include "lgp/bound_evaluator.hpp"
#include "lgp/lgp_task.hpp"
#include "lgp/mbts.hpp"

namespace corvid::lgp {

/// Parses "(grasp gripperR stick) (push stickTip redBall table)" (case-insensitive) into the
/// task's ground operators. Throws InputError naming the step when it is not a ground
/// operator of the task or not applicable in the state the previous steps reach.
std::vector<task::OperatorId> parseSkeleton(const LgpTask& task, const std::string& text);

/// Evaluates P1-P3 of `ops`. The result has one record per level solved and, when P3 is
/// feasible, one solution. `reachesGoal` (optional) tells whether the skeleton reaches the
/// symbolic goal; `outcomes` (optional) receives every level's outcome, in order.
SearchResult evaluateSkeleton(const LgpTask& task, const BoundEvaluator& evaluator,
                              const std::vector<task::OperatorId>& ops, std::uint64_t seed,
                              double timeLimit, bool* reachesGoal = nullptr,
                              std::vector<BoundOutcome>* outcomes = nullptr);

}  // namespace corvid::lgp
