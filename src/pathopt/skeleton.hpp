#pragma once
/// @file
/// The contract between the logic level (src/lgp, which proposes skeletons) and the path
/// optimisation (src/pathopt, which decides their feasibility and cost): a skeleton is a
/// sequence of actions, each with the mode effects its PDDL effects imply (seed, Tables I-II).
/// Action k occupies phase k; its switch happens at the end of phase k (time k+1 in phase
/// units, phase 0 starting at the initial configuration).

#include <string>
#include <vector>

namespace corvid::pathopt {

/// The geometric predicates of the seed's Table I.
enum class Predicate {
  kTouch,    ///< (touch X Y): signed distance of X and Y is 0
  kImpulse,  ///< (impulse X Y): Moore-Wilhelms impulse exchange between X and Y
  kStaFree,  ///< (staFree X Y): stable 7D joint from X to Y (grasp)
  kStaOn,    ///< (staOn X Y): stable x-y-phi joint from X (support) to Y (resting)
  kDynFree,  ///< (dynFree X): dynamic free joint from world to X (flight under gravity)
  kDynOn,    ///< (dynOn X Y): dynamic x-y-phi joint from X (support) to Y (sliding)
  kInside,   ///< (inside X Y): point X inside object Y
  kAbove,    ///< (above X Y): X's centre above Y's support area
  kPush,     ///< (push X Y Z): X pushes Y along a straight line on Z
};

const char* predicateName(Predicate p);

/// One effect record. `persistent` effects hold from the switch until another switch on
/// the same object replaces them (switches) or for the whole following phase (constraints
/// such as the `above` of a hitSlide); one-slice effects hold only at the switch slice.
struct ModeEffect {
  Predicate predicate;
  std::vector<std::string> frames;  ///< scene frame names, in the predicate's argument order
  bool persistent = false;
};

struct SkeletonStep {
  std::string action;               ///< PDDL action name, e.g. "grasp"
  std::vector<std::string> args;    ///< PDDL arguments (scene frame names)
  std::vector<ModeEffect> effects;  ///< the geometric effects, in PDDL order
};

struct Skeleton {
  std::vector<SkeletonStep> steps;
};

/// The three bounds of Sec. V.
enum class BoundLevel {
  kPose = 1,      ///< P1: final configuration under the effective kinematics
  kSequence = 2,  ///< P2: two slices per action, just before and just after the switch
  kPath = 3,      ///< P3: the full path
};

}  // namespace corvid::pathopt
