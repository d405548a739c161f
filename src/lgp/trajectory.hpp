#pragma once
/// @file
/// A solved path as users receive it (`trajectory.json`, format "corvid-trajectory/1"):
/// time step, gravity, every frame's shape and world pose per slice, each movable object's
/// mode per slice, the skeleton with the slice of each switch, cost, violation and goal.
/// Self-contained: `corvid verify` re-checks the physics from this alone.

#include <array>
#include <string>
#include <vector>

#include "pathopt/skeleton.hpp"

namespace corvid::lgp {

/// World pose [x, y, z, qw, qx, qy, qz], metres, unit quaternion.
using Pose = std::array<double, 7>;

struct TrajectoryFrame {
  std::string name;
  std::string shape;          ///< sphere | capsule | ssBox | cylinder | mesh
  std::vector<double> size;   ///< as in the scene: full extents for ssBox
  double radius = 0;          ///< sphere-swept radius, metres
  double mass = 0;            ///< kg; 0 for frames without mass
  std::vector<double> color;  ///< RGB(A) in [0, 1]
  std::string role;           ///< "gripper", "robot" (a link's shape), "object" (movable) or "fixed"
  std::vector<Pose> poses;    ///< one per slice
  /// One per slice for movable objects: "stable:PARENT", "free", "slide:SUPPORT",
  /// "push:SUPPORT"; empty for other frames.
  std::vector<std::string> modes;
};

struct TrajectorySwitch {
  std::string action;
  std::vector<std::string> args;
  int slice = 0;                             ///< slice at which the switch happens
  std::vector<pathopt::ModeEffect> effects;  ///< what the action imposes at/after it
};

/// A goal literal and the frames it names, e.g. held [redBall], on [blueBall, bucket].
struct TrajectoryGoal {
  std::string literal;
  std::string predicate;
  std::vector<std::string> frames;
  bool negated = false;
};

struct Trajectory {
  double dt = 0.1;                                 ///< seconds per slice
  /// Optional ("times"): the time of each slice, seconds since the start, for paths whose
  /// slices are not evenly spaced (the keyframes of a P1 or P2 bound); empty: slice k is at
  /// k * dt.
  std::vector<double> times;
  std::array<double, 3> gravity{{0.0, 0.0, -9.81}};  ///< m/s^2
  int slices = 0;
  std::vector<TrajectorySwitch> skeleton;
  std::vector<TrajectoryFrame> frames;
  double cost = 0;
  double eqViolation = 0;    ///< sum of |h|
  double ineqViolation = 0;  ///< sum of max(0, g)
  std::vector<TrajectoryGoal> goal;

  const TrajectoryFrame* find(const std::string& name) const;
};

/// The JSON text of `t` (format "corvid-trajectory/1").
std::string trajectoryToJson(const Trajectory& t);
/// Parses trajectory JSON; throws InputError naming `file` and what is wrong.
Trajectory parseTrajectory(const std::string& text, const std::string& file);

}  // namespace corvid::lgp
