#pragma once
/// @file
/// The nonlinear program of one bound of one skeleton (seed Sec. IV-V): decision variables
/// (the configuration of every slice in its epoch's layout, plus impulse magnitudes), the
/// terms of every predicate, costs, limits and collision avoidance, and the initial guess.
/// solveBound() (bound.hpp) is the usual entry point; this class is exposed for tests and
/// tools that inspect or check the program.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.hpp"
#include "geometry/scene.hpp"
#include "geometry/scene_state.hpp"
#include "optim/problem.hpp"
#include "pathopt/bound.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::pathopt {

/// A temporary pull of a frame's world position towards a point at one slice, and start
/// values for some variables: one contact side of solveBound's guided restarts.
struct ContactSeed {
  struct Guide {
    int frame = -1;
    int slice = -1;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< world point, or offset from relativeTo
    Eigen::Vector3d local = Eigen::Vector3d::Zero();   ///< guided point in frame's coordinates
    int relativeTo = -1;  ///< frame whose origin the target is relative to (-1: world)
  };
  std::vector<Guide> guides;
  std::vector<std::pair<int, double>> values;  ///< (variable, start value)
};

/// Where a long pusher that comes over an object from behind meets it with its end
/// (PathProblem::contactSeed's end-on sides of a push towards the robot). In the vertical
/// plane through the push direction d, coordinates (along d, up) in metres from the object's
/// centre: the lower edge of the pusher's end core touches the object's back-top rounded edge
/// where the contact normal rises `normalAngle` above -d, and the pusher's axis rises `tilt`
/// above d, just enough (5 degrees more) for its lower face to clear that edge. The normal
/// lies 15 degrees inside `cone` (PathOptions::pushNormalCone) and at most 50 degrees up.
struct EndOnContact {
  double normalAngle = 0;  ///< rad above the horizontal
  double tilt = 0;         ///< rad above the horizontal
  Eigen::Vector2d end = Eigen::Vector2d::Zero();   ///< centre of the pusher's outer end face
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< unit, from that end to the pusher's centre
};
/// `along` and `up`: the object's half extents along d and along the vertical (outer, m);
/// `objectRadius` its rounding; `pusher` the pusher's shape and `axis` its long axis (0-2).
EndOnContact endOnContact(double along, double up, double objectRadius,
                          const geometry::Shape& pusher, int axis, double cone);

class PathProblem {
 public:
  /// Builds the program. For kPath, `coarse` and `coarseX` (a P2 problem of the same
  /// skeleton and its solution) give the initial guess by interpolation; otherwise every
  /// slice starts at its epoch's configuration at the scene's q0. Throws
  /// std::invalid_argument when the skeleton does not fit the scene (message names the step
  /// and frame) or the options are invalid. The scene must outlive the problem.
  /// Collision pairs are those near at the initial guess and, when `collisionsAlsoAt` is
  /// given (a point of this program, e.g. a solution far from the guess), also those near
  /// there; the pointer is used during construction only.
  PathProblem(const geometry::Scene& scene, const Skeleton& skeleton, BoundLevel level,
              const PathOptions& options, const PathProblem* coarse = nullptr,
              const Eigen::VectorXd* coarseX = nullptr,
              const Eigen::VectorXd* collisionsAlsoAt = nullptr);
  ~PathProblem();
  PathProblem(const PathProblem&) = delete;
  PathProblem& operator=(const PathProblem&) = delete;

  BoundLevel level() const;
  const optim::Problem& problem() const;
  const Eigen::VectorXd& initialGuess() const;
  int numSlices() const;
  /// Seconds per slice for P3 (0 for P1/P2, whose slices are irregular).
  double dt() const;
  /// Time of slice t in seconds.
  double sliceTime(int t) const;
  /// Per skeleton step, the slice of its switch (-1 when this level has none).
  const std::vector<int>& switchSlices() const;
  /// Whether some impulse of the skeleton is given by a striker the robot holds (the hits
  /// PathOptions::hitWindUp swings).
  bool hasHeldStrikes() const;
  /// Group of term i of problem() (e.g. "control", "touch", "impulse", "collision").
  const std::string& termGroup(int i) const;
  /// Violation of the terms that depend on no variable (evaluated once at build time).
  double constantViolation() const;
  /// World poses and modes of every frame at every slice, for the decision vector x.
  std::vector<SliceState> sliceStates(const Eigen::VectorXd& x) const;
  /// The P3 initial guess interpolated from a P2 problem of the same skeleton and its x, or
  /// from a P3 problem of it at another slice count (piecewise linear between its slices,
  /// ballistic between them for flights, impulses copied).
  Eigen::VectorXd interpolateFrom(const PathProblem& coarse, const Eigen::VectorXd& coarseX) const;
  /// Index of the first variable of slice t, and the number of q entries of that slice.
  int sliceVariable(int t) const;
  int sliceSize(int t) const;
  /// Indices of the robot joint variables of every slice.
  std::vector<int> robotVariables() const;
  /// The push-direction angle variable of skeleton step j (-1 when j pushes nothing).
  int pushAngleVariable(int j) const;

  /// Contact side k of n (see PathOptions::contactSides): for every impulse exchange held at
  /// this level and every push, the striker or pusher pulled to the side of the object
  /// opposite the k-th horizontal direction d, and a push's angle set to d. Empty when the
  /// skeleton has neither at this level.
  ///
  /// `endOn`: a long pusher (half length over 15 cm, a stick) meets its object with one end
  /// instead: that end 1 cm behind the object, the pusher lying along the horizontal
  /// direction to the robot; when the object lies between that end and the robot, the
  /// pusher comes over it, its end on the object's back-top edge (endOnContact), at the
  /// push's start and (relative to the object) at its end, and the gripper that grasped the
  /// pusher earlier is pulled to its other end (5 cm in) at that grasp. Empty when no push
  /// has a long pusher.
  ContactSeed contactSeed(int k, int n, bool endOn = false) const;
  /// Adds the guides of `seed` as costs of weight `weight` (m^-2): for a guided first solve
  /// only; the variables and the other terms stay as they are.
  void addGuides(const ContactSeed& seed, double weight);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

namespace internal {

/// Largest change of one joint in one step of reachPose, radians.
constexpr double kReachMaxStep = 0.1;

/// Damped least-squares steps (at most maxSteps) of the robot joints `robotQ` of q until frame f
/// of `state` reaches `target` (position, and rotation in radians weighted by rotationWeight
/// against metres), within the joint limits [lo, hi]: how the initial guesses of P3 move the
/// robot onto a wind-up, a follow-through or a push. Each step is scaled so that no joint
/// moves more than kReachMaxStep: near a singular configuration the full step of a 7-joint
/// arm is long and lands on another branch of the inverse kinematics, far from the slice
/// before (docs/pathopt.md, "Session 15").
void reachPose(geometry::SceneState& state, int f, const geometry::Pose& target,
               const std::vector<int>& robotQ, const Eigen::VectorXd& lo,
               const Eigen::VectorXd& hi, Eigen::VectorXd& q, double rotationWeight = 1.0,
               int maxSteps = 50);

}  // namespace internal

}  // namespace corvid::pathopt
