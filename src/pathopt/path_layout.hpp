#pragma once
/// @file
/// Internal: the time-slice layout of one bound of one skeleton. Epoch e is the kinematic
/// configuration after the switches of steps 0..e-1 (epoch 0 = the loaded scene); every
/// slice has an epoch, a time and a block of decision variables (that epoch's q). Modes
/// say, per epoch, how each switched or object frame is held (stable, free, slide, push).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/kinematic_switch.hpp"
#include "geometry/scene.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::pathopt::internal {

enum class ModeKind { kNone, kStable, kFree, kSlide, kPush };

/// How one frame is held during one epoch.
struct FrameMode {
  ModeKind kind = ModeKind::kNone;
  int parent = -1;      ///< parent frame (support for slide/push), -1 = world
  int generation = 0;   ///< the frame's joint generation in this epoch
  int since = 0;        ///< epoch in which this joint was created (0 = loaded)
  int pusher = -1;      ///< push: the pushing frame
};

/// One constraint effect (touch, impulse, inside, above) with resolved frames.
struct ConstraintEffect {
  Predicate predicate;
  std::vector<int> frames;
  bool persistent = false;
  int step = 0;
};

/// Everything that depends on the skeleton but not on the level.
struct SkeletonModel {
  const geometry::Scene* base = nullptr;
  int numSteps = 0;
  std::vector<geometry::Scene> configs;  ///< per epoch 0..K
  std::vector<Eigen::VectorXd> configQ0;  ///< per epoch: q at the initial guess
  std::vector<std::vector<FrameMode>> modes;  ///< [epoch][frame]
  std::vector<std::vector<int>> switchedFrames;  ///< per step: frames it re-parents
  std::vector<std::vector<ConstraintEffect>> constraints;  ///< per step
  std::vector<int> robotFrames;  ///< frames carrying robot joints (generation 0, in every epoch)
  std::vector<int> robotQ;       ///< their q indices (identical in every epoch)
};

/// Builds the model; throws std::invalid_argument naming the step and frame when a
/// skeleton does not fit the scene.
SkeletonModel buildSkeletonModel(const geometry::Scene& scene, const Skeleton& skeleton);

/// The slice layout of one level.
struct SliceLayout {
  BoundLevel level = BoundLevel::kPose;
  int numSlices = 0;
  std::vector<int> epoch;      ///< per slice
  std::vector<double> time;    ///< per slice, seconds
  std::vector<int> varOffset;  ///< per slice: first decision variable
  std::vector<int> switchSlice;  ///< per step (-1 when the level has no slice for it)
  double dt = 0;               ///< P3 slice duration
  int numSliceVars = 0;        ///< sum of the slices' q sizes
  /// Epoch of the prefix slices -1, -2 (the initial configuration at rest): always 0.
  double prefixTime = 0;
};

SliceLayout buildSliceLayout(const SkeletonModel& model, BoundLevel level,
                             const PathOptions& options);

/// "stable:PARENT", "free", "slide:SUPPORT", "push:SUPPORT" or "".
std::string modeString(const geometry::Scene& scene, const FrameMode& m);

/// Height of the planar joint origin above the support's frame origin for an object
/// resting on it: half the support's and half the object's z extents.
double restingHeight(const geometry::Scene& scene, int support, int object);

}  // namespace corvid::pathopt::internal
