#pragma once
/// @file
/// The LGP task: the symbolic part of a physical PDDL task (a GroundTask whose operators no
/// longer touch geometric facts) plus, for every ground operator, the skeleton step its
/// geometric effects imply (seed, Tables I-II). Built by translateLgpTask from the lifted
/// AST, the grounding and the scene's frame names; usable without a scene in tests.

#include <string>
#include <vector>

#include "pathopt/skeleton.hpp"
#include "translators/pddl/ast.hpp"
#include "translators/task/ground_task.hpp"

namespace corvid::lgp {

struct LgpTask {
  /// Symbolic part: geometric facts removed from init, effects and goal.
  task::GroundTask symbolic;
  /// Per operator of `symbolic`: the action (domain spelling), arguments as scene frame
  /// names and the mode effects in PDDL order.
  std::vector<pathopt::SkeletonStep> steps;
  /// Per operator: the scene frames whose geometry the action changes or depends on (its
  /// arguments and the rigid parts joined to them by partOf, without
  /// TranslateOptions::robotFrames). Infeasibility of an action is generalised within the
  /// subtree where none of these frames was touched since.
  std::vector<std::vector<std::string>> relatedFrames;
  /// Per operator: symbolic cost (action cost with :action-costs, else `stepCost`).
  std::vector<double> stepCost;
  /// The goal as PDDL literals, scene spelling, e.g. "(held redBall)".
  std::vector<std::string> goalText;
  /// The goal literals with their predicate and scene frames, for trajectory checks.
  struct GoalLiteral {
    std::string predicate;
    std::vector<std::string> frames;
    bool negated = false;
  };
  std::vector<GoalLiteral> goal;
};

struct TranslateOptions {
  double stepCost = 0.1;  ///< symbolic cost of one action without :action-costs (original)
  /// Scene frame names; PDDL objects map to them case-insensitively. Empty: no scene check,
  /// frames keep the PDDL spelling recovered from the files.
  std::vector<std::string> sceneFrames;
  /// Scene frames that are the robot's own (its grippers): they are left out of
  /// LgpTask::relatedFrames. The robot's reach does not change when a gripper grasps and
  /// lets go of something else, so a P1 failure of "grasp gripperR redBall" holds in the
  /// subtree where redBall is untouched, whatever gripperR did meanwhile.
  std::vector<std::string> robotFrames;
};

/// Checks the domain's use of geometric predicates (arity of declarations and uses, none in
/// preconditions, conditions, derived rules or the goal, none deleted, none under forall or
/// when) and throws InputError with file:line:col on misuse.
void checkGeometricUse(const pddl::Domain& domain);

/// Builds the LGP task. Throws InputError (file:line:col) on misuse of geometric predicates
/// and for PDDL objects or constants that have no scene frame.
LgpTask translateLgpTask(const pddl::Domain& domain, const pddl::Problem& problem,
                         const task::GroundTask& ground, const TranslateOptions& options);

}  // namespace corvid::lgp
