#pragma once
/// @file
/// Solving one bound of a skeleton: the entry point of the LGP search.
///
///   BoundResult r = solveBound(scene, skeleton, BoundLevel::kPath, options);
///   if (r.feasible) ... r.cost, r.slices (world poses and modes per slice) ...
///
/// The scene is the immutable model of issue 3 (robot, objects, supports, masses); every
/// object that a skeleton step names must be a frame of it. The function is thread-safe for
/// distinct calls (each solve builds its own states); it never throws for solver failures
/// (status says what happened) and reports malformed skeletons with status kInvalid.

#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.hpp"
#include "geometry/scene.hpp"
#include "optim/solver.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::pathopt {

/// Why a bound solve ended.
enum class BoundStatus {
  kConverged,         ///< Ipopt converged (feasible tells whether the point is feasible)
  kInfeasible,        ///< Ipopt detected local infeasibility
  kIterationLimit,
  kTimeLimit,
  kNumericalFailure,
  kInvalid,           ///< the skeleton or options do not fit the scene; nothing solved
};

const char* boundStatusName(BoundStatus s);

/// The state of the world at one time slice.
struct SliceState {
  double time = 0;  ///< seconds since the start
  /// World pose of every scene frame, indexed like scene.frames().
  std::vector<geometry::Pose> poses;
  /// Mode of every frame that a skeleton switch moves or that is a scene object, indexed
  /// like scene.frames(); empty string for frames without a mode (robot links, scenery).
  /// Values: "stable:PARENT", "free", "slide:SUPPORT", "push:SUPPORT".
  std::vector<std::string> modes;
};

/// Per-term-kind totals, for reports.
struct TermTotals {
  double cost = 0;        ///< sum of squared scaled residuals
  double equality = 0;    ///< sum |h|
  double inequality = 0;  ///< sum max(0, g)
};

struct BoundResult {
  BoundLevel level = BoundLevel::kPose;
  BoundStatus status = BoundStatus::kInvalid;
  bool feasible = false;  ///< total violation < options.feasibilityTolerance
  double cost = 0;
  double equalityViolation = 0;    ///< sum |h|
  double inequalityViolation = 0;  ///< sum max(0, g)
  int iterations = 0;
  double seconds = 0;  ///< wall time, including the P2 initialisation of a P3 solve
  std::string message;  ///< solver message or what is invalid

  /// P2/P3: the state per slice (P1: its two slices). `dt` is the P3 slice duration (for
  /// P1/P2 the times of the slices are irregular, see SliceState::time).
  std::vector<SliceState> slices;
  double dt = 0;
  /// Slice index of each skeleton step's switch (size = skeleton.steps.size(); for P1 only
  /// the last step's entry is meaningful, the others are -1).
  std::vector<int> switchSlices;
  /// Totals per named term group (e.g. "control", "touch", "impulse", "collision").
  std::vector<std::pair<std::string, TermTotals>> terms;
  /// The constraint terms violated most at the end of the solve (name such as
  /// "touch:stickTip-redBall@12", summed violation), worst first, at most five: what a
  /// puzzle author looks at when a skeleton they expected to work is infeasible.
  std::vector<std::pair<std::string, double>> worstTerms;
  /// Every start the solve made, in order, one line each (which start, feasible or not,
  /// violation, iterations, worst rows): the plain start, contact sides (the guided solve and
  /// the solve from its point), restarts, the curvature retry; for P3 those of the path
  /// solve (not of the P2 that started it).
  std::vector<std::string> attempts;

  /// Decision variables and the slice layout behind them, so a P3 solve can be initialised
  /// from this P2 result (opaque to callers).
  std::shared_ptr<const void> internal;

  std::string briefReport() const;
};

/// Builds and solves the bound `level` of `skeleton` over `scene`. For kPath without
/// `initialisation`, a P2 solve runs first and initialises P3; pass a P2 result of the same
/// skeleton and options as `initialisation` to reuse it.
BoundResult solveBound(const geometry::Scene& scene, const Skeleton& skeleton, BoundLevel level,
                       const PathOptions& options, const BoundResult* initialisation = nullptr);

}  // namespace corvid::pathopt
