#pragma once
/// @file
/// Entry points of the PDDL front end: from files (or parsed ASTs) to the grounded task that
/// every task planner consumes (translators/task/ground_task.hpp).
///
/// Lower-level steps, for callers that need the lifted task too (the plan validator, the
/// PDDL exporter, the LGP translator): pddl::parseDomainFile / pddl::parseProblemFile
/// (translators/pddl/parser.hpp), then groundTask().

#include <string>

#include "translators/pddl/ast.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::translators {

/// Parses, checks, normalises and grounds a domain/problem pair.
/// Throws corvid::InputError (file:line:col; code kInputError or kUnsupported).
task::GroundTask loadTask(const std::string& domainPath, const std::string& problemPath);

/// Normalises and grounds a checked domain/problem pair (see pddl::checkProblem).
/// Throws corvid::InputError for missing cost values or non-stratifiable axioms.
task::GroundTask groundTask(const pddl::Domain& domain, const pddl::Problem& problem);

}  // namespace corvid::translators
