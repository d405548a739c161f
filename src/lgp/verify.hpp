#pragma once
/// @file
/// Physics checks of a trajectory file, from the file alone (`corvid verify`): free flight
/// follows gravity, stable relations stay rigid, slides stay planar at constant velocity,
/// pushes stay on a straight line, impulse exchanges conserve momentum and gain no energy
/// (the contact closes before and separates no faster after), objects do not
/// interpenetrate, and the goal holds at the last slice.

#include <cmath>
#include <string>
#include <vector>

#include "lgp/trajectory.hpp"

namespace corvid::lgp {

struct VerifyTolerances {
  double acceleration = 0.5;   ///< m/s^2, free flight and sliding vs. the law
  double rigidPosition = 2e-3; ///< m, drift of a stable relative position between slices
  double rigidAngle = 2e-2;    ///< rad, drift of a stable relative rotation between slices
  double planar = 2e-3;        ///< m, height change over a slide or push on its support
  double line = 1e-2;          ///< m, distance of a pushed object from its straight line
  /// rad, angle between a push's contact normal (from the object to the pusher) and the
  /// backward push direction: pi/3 (PathOptions::pushNormalCone's default) plus 0.05. A
  /// pusher on the object's top presses it into the table and moves nothing.
  double pushAngle = M_PI / 3 + 0.05;
  double momentum = 5e-2;      ///< kg m/s, momentum balance of an impulse exchange
  /// m/s, excess of the normal separation speed after an exchange over the closing speed
  /// before it (restitution above 1; an impulse without closing speed)
  double restitution = 2e-2;
  double penetration = 1e-2;   ///< m, deepest tolerated interpenetration
  /// Velocity change of an object across a switch between two stable relations (a grasp,
  /// a handover, a place): m/s for its position, rad/s for its rotation (the seed's switch
  /// rule: zero acceleration at the switch slice).
  double switchVelocity = 5e-2;
  double switchAngularVelocity = 1e-1;
  double goal = 1e-2;          ///< m, contact gap / support margin of an `on` goal
  /// m, distance from the contact of the line of action that an exchange's spin changes
  /// imply (the impulse's moment about the centre of mass of a body spinning on a support);
  /// exchanges whose bodies do not change their spin (translational slides, which ignore the
  /// moment) are not checked
  double impulseMoment = 5e-3;
  /// m/s, disagreement of a second spinning body's spin change with that line (at its
  /// radius of gyration)
  double strikerSpin = 5e-2;
};

struct CheckResult {
  std::string name;     ///< e.g. "free flight"
  std::string unit;     ///< unit of `worst`
  double worst = 0;     ///< worst residual found (0 when nothing to check)
  double tolerance = 0;
  int count = 0;        ///< number of instances checked
  std::string where;    ///< where the worst residual occurs, e.g. "redBall at slice 41"
  bool ok() const { return worst <= tolerance; }
};

/// Runs every check. Goal literals other than `held X` and `on X Y` are reported as
/// unchecked (count 0).
std::vector<CheckResult> verifyTrajectory(const Trajectory& t, const VerifyTolerances& tol);

/// Signed distance of two sphere-swept shapes of a trajectory frame at the given poses
/// (negative when penetrating; a lower bound on the depth when the convex cores overlap).
/// Mesh frames are not supported (returns +infinity).
double frameSignedDistance(const TrajectoryFrame& a, const Pose& pa, const TrajectoryFrame& b,
                           const Pose& pb);

}  // namespace corvid::lgp
