#pragma once
/// @file
/// The bound evaluator of real solves: each job is pathopt::solveBound on the scene; a P3
/// job is initialised from the node's P2 result; feasible P3 results become trajectories.

#include <vector>

#include "geometry/scene.hpp"
#include "lgp/bound_evaluator.hpp"
#include "lgp/lgp_task.hpp"
#include "pathopt/bound.hpp"
#include "pathopt/path_options.hpp"

namespace corvid::lgp {

class PathoptEvaluator : public BoundEvaluator {
 public:
  /// `scene` and `task` must outlive the evaluator. `options.seed` is replaced per job.
  /// `poseRestarts` >= 0 replaces options.restarts for P1 solves only (-1: as `options`).
  /// `traceLevels`: bit k - 1 set records the solver traces of level-k bounds in their
  /// outcomes (BoundOutcome::traces). `boundPaths`: every outcome carries its path as a
  /// trajectory (BoundOutcome::trajectory), feasible or not, at every level; P1 and P2 paths
  /// are their keyframes, with Trajectory::times. Only feasible P3 outcomes are solutions.
  PathoptEvaluator(const geometry::Scene& scene, const LgpTask& task,
                   const pathopt::PathOptions& options, int poseRestarts = -1,
                   unsigned traceLevels = 0, bool boundPaths = false);
  std::unique_ptr<BoundWorker> makeWorker() const override;

  /// The constructor's arguments, as every worker copies them.
  struct Settings {
    const geometry::Scene& scene;
    const LgpTask& task;
    pathopt::PathOptions options;
    int poseRestarts;
    unsigned traceLevels;
    bool boundPaths;
  };

 private:
  Settings settings_;
};

/// The trajectory file of a P3 result: every frame with geometry that is not a robot link
/// (objects, supports, tools) plus the grippers, their poses and modes per slice.
Trajectory makeTrajectory(const geometry::Scene& scene, const pathopt::Skeleton& skeleton,
                          const pathopt::BoundResult& result, const LgpTask& task,
                          double gravity);

}  // namespace corvid::lgp
