#pragma once
/// @file
/// Kinematic switches: re-parent a frame with a new joint (the seed's staFree, staOn,
/// dynFree, dynOn and the push joint), keeping its world pose.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/scene.hpp"

namespace corvid::geometry {

/// One switch. `frame` is re-parented under `parent` ("" or "world" = the world) with a new
/// joint of `type`. The new joint's generation is the frame's previous generation + 1.
///
/// How origin, post and the initial q are chosen (X_rel = frame pose in parent, at the
/// configuration the switch is applied at):
/// - default (no `origin` given), world pose kept exactly:
///   kFree: origin = post = identity, q = (X_rel.pos, X_rel.rot as w,x,y,z);
///   kPlanar: origin = translation (0, 0, X_rel.pos.z), q = (x, y, yaw of X_rel), post = the
///            remaining rotation Rz(yaw)^T * R_rel (identity when X_rel is upright);
///   kFixed, kRevolute, kPrismatic, kTransX: origin = X_rel, q = 0, post = identity.
/// - `origin` (and optionally `post`) given: they are used as they are, and q is the joint
///   value that brings the frame closest to its current pose (exact for kFree; for kPlanar
///   the x, y and yaw of origin^-1 * X_rel * post^-1; for 1-D joints the projection on the
///   axis). E.g. a placement with the height fixed by half heights: kPlanar with origin =
///   translation (0, 0, hSupport/2 + hObject/2) and post = identity.
struct KinematicSwitch {
  std::string frame;
  std::string parent;  ///< "" or "world" for the world
  JointType type = JointType::kFree;
  /// Axis for kRevolute / kPrismatic (unit, origin coordinates).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  std::optional<Pose> origin;
  std::optional<Pose> post;
  /// Limits of the new joint's q entries (size jointDim); unset = unlimited.
  std::optional<JointVector> lower, upper;
};

/// A configuration: the scene with some switches applied, and a q for it.
struct Configuration {
  Scene scene;
  Eigen::VectorXd q;
};

/// Applies `sw` to `scene` at configuration `q` (size scene.numQ()). Returns the new scene
/// and the q of the new layout: every joint that still exists keeps its values, the new
/// joint gets the values described above. The returned scene's q0() equals the returned q.
/// Throws std::invalid_argument for an unknown frame or parent, a parent that is the frame
/// or one of its descendants, or a wrong q size.
Configuration applySwitch(const Scene& scene, const Eigen::VectorXd& q, const KinematicSwitch& sw);

/// Applies the switches in order, starting at (scene, q).
Configuration applySwitches(const Scene& scene, const Eigen::VectorXd& q,
                            const std::vector<KinematicSwitch>& switches);

/// Copies into a q of layout `to` the entries of every joint of `to` that also exists in
/// `from` (same frame and generation); the entries of other joints come from `fill` (size
/// to.numQ(), e.g. to.q0()). Use it to initialise one slice from another.
Eigen::VectorXd transferQ(const Scene& from, const Eigen::VectorXd& qFrom, const Scene& to,
                          const Eigen::VectorXd& fill);

}  // namespace corvid::geometry
