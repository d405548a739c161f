#pragma once
/// @file
/// Collision-free initialisation of P3 with OMPL (PathOptions::omplInit): between two
/// consecutive P2 keyframes of one epoch, the robot's motion is planned with RRTConnect in
/// joint space, in that epoch's configuration (held objects attached, other objects where
/// the keyframe has them), then shortcut and resampled onto the P3 slices with the timing
/// of the linear interpolation it replaces. Segments whose straight line is already free
/// keep the straight line. Deterministic for a fixed PathOptions::seed.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/scene.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::pathopt {

/// What happened to one joint-space segment.
enum class SegmentPlan {
  kStraight,  ///< the straight line is collision-free: kept
  kPlanned,   ///< RRTConnect found a free path: it replaces the straight line
  kFailed,    ///< no free path within the time limit (or an endpoint collides): straight line kept
};

const char* segmentPlanName(SegmentPlan p);

/// A robot motion query in one configuration: the robot's q entries move, every other q
/// entry stays at `base`.
struct JointPathQuery {
  const geometry::Scene* config = nullptr;  ///< the epoch's kinematic configuration
  Eigen::VectorXd base;                     ///< full q of that configuration (config->numQ())
  std::vector<int> robotQ;                  ///< indices of the moving entries in q
  Eigen::VectorXd start, goal;              ///< robot q (robotQ.size()), radians or metres
  /// Pairs must keep a signed distance above this (m); a pair that penetrates at the start
  /// or the goal (a grasp, an object resting on its support) may do so along the path down
  /// to its deeper endpoint's distance, but not deeper.
  double margin = 0.0;
  /// Joint-space distance between collision checks along a motion, in radians (or metres).
  double resolution = 0.02;
  double timeLimit = 1.0;  ///< seconds for RRTConnect
  unsigned seed = 0;
};

/// Plans one segment. `path` receives the way points from start to goal (start and goal
/// included; two points for kStraight and kFailed).
SegmentPlan planJointPath(const JointPathQuery& query, std::vector<Eigen::VectorXd>& path);

/// Whether the robot q `robot` is free of collisions for `query` (the rule of `margin`).
bool jointStateValid(const JointPathQuery& query, const Eigen::VectorXd& robot);

/// Per-call summary of omplInitialGuess.
struct OmplInitReport {
  int segments = 0;  ///< segments with motion between two keyframes
  int planned = 0;   ///< segments replaced by a planned path
  int failed = 0;    ///< segments left straight because planning failed
  double seconds = 0;
  std::string summary() const;
};

/// The P3 initial guess `x0` (built by linear interpolation of the P2 solution `coarseX` of
/// the same skeleton and options) with the robot's joints replaced, segment by segment, by
/// collision-free paths. Throws std::invalid_argument when the sizes do not match the
/// skeleton's P2 and P3 layouts.
Eigen::VectorXd omplInitialGuess(const geometry::Scene& scene, const Skeleton& skeleton,
                                 const PathOptions& options, const Eigen::VectorXd& coarseX,
                                 const Eigen::VectorXd& x0, OmplInitReport* report = nullptr);

}  // namespace corvid::pathopt
