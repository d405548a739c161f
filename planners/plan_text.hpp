#pragma once
/// @file
/// The IPC plan-file text of a plan: one lowercase `(op args)` a line, then
/// `; cost = N (unit cost)` for tasks without action costs or `; cost = N (general cost)`.

#include <string>

#include "planners/task_planner.hpp"

namespace corvid::planners {

std::string planText(const task::GroundTask& task, const Plan& plan);

/// "6" for whole numbers, shortest round-trip decimal otherwise.
std::string formatPlanCost(double cost);

}  // namespace corvid::planners
