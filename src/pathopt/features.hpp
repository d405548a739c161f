#pragma once
/// @file
/// Internal: the features of the path problem. Conventions: window slices are listed oldest
/// first; finite differences are backward (the acceleration "at" slice t uses t-2, t-1, t);
/// positions are world positions of frame origins; rotations are world quaternions and a
/// rotation difference is vec(qa^* qb) (half the rotation vector for small angles).

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "pathopt/path_term.hpp"

namespace corvid::pathopt::internal {

/// sqrt(w dt) * (q(t) - 2 q(t-1) + q(t-2)) / dt^2 over the robot joints (cost).
class ControlAcceleration : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  ControlAcceleration(PathContext& ctx, int t, double weight);
  /// The acceleration one slice after the last (t = numSlices), with the robot at rest from
  /// there on, as before the first: sqrt(w dt) (q(t-2) - q(t-1)) / dt^2, which prices the
  /// final velocity. Without it a path may end with its joints drifting at constant speed,
  /// at no cost but the homing term's, and Newton steps along such ramps grow without bound.
  static std::shared_ptr<ControlAcceleration> toRest(PathContext& ctx, int t, double weight);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  ControlAcceleration(PathContext& ctx, int t, double weight, std::vector<int> slices);
  double scale_, dt_;
  std::vector<double> coeff_;  // per window slice
};

/// sqrt(12 w / T^3) * (q(t) - q(t-1)) over the robot joints, T the time between the slices:
/// the least integral of w |qdd|^2 over a rest-to-rest move (cost, P1/P2).
class ControlGap : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  ControlGap(PathContext& ctx, int t, double weight);
  /// The plain difference q(t) - q(t-1) (group "static"): robot at rest across a P1/P2
  /// switch, whose two slices are an instant apart.
  static std::shared_ptr<ControlGap> hold(PathContext& ctx, int t);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  double scale_;
};

/// sqrt(w T) * (q(t) - q0) over the robot joints (cost).
class Homing : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  Homing(PathContext& ctx, int t, double weight, double duration);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  double scale_;
};

/// sqrt(w) * (x_i - x_i^init) for a list of decision variables (cost).
class Regularisation : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  Regularisation(PathContext& ctx, std::vector<int> vars, Eigen::VectorXd init, double weight);
  /// Diagonal: row i reads variable i only.
  std::vector<std::pair<int, int>> pattern() const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  Eigen::VectorXd init_;
  double scale_;
};

/// q entries `entries` of the joint (frame, generation) equal at t-1 and t (a static joint's
/// zero velocity; the joint must exist in both slices).
class JointHold : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  JointHold(PathContext& ctx, int t, int frame, std::vector<int> entries);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  std::vector<int> qa_, qb_;
};

/// |u|^2 - 1 for the quaternion entries of the free joint of `frame` at t.
class QuaternionNorm : public PathTerm {
 public:
  QuaternionNorm(PathContext& ctx, int t, int frame);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int q0_;
};

/// The pose of `child` relative to `parent` is the same at t-1 and t (6 rows: relative
/// position difference, relative rotation difference): a new static joint starts with zero
/// velocity.
class RelativePoseHold : public PathTerm {
 public:
  RelativePoseHold(PathContext& ctx, int t, int child, int parent);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int child_, parent_;
};

/// World position of `frame` equal at t-1 and t (3 rows; P1/P2 across a switch).
class PositionHold : public PathTerm {
 public:
  PositionHold(PathContext& ctx, int t, int frame);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_;
};

/// World rotation of `frame` equal at t-1 and t (3 rows; no spin in flight). With a free
/// axis u (unit, in the frame's own coordinates): only the two rows across u, so the frame
/// may turn about u between the slices (a struck object that starts to spin on its support
/// keeps its tilt).
class RotationHold : public PathTerm {
 public:
  RotationHold(PathContext& ctx, int t, int frame);
  RotationHold(PathContext& ctx, int t, int frame, const Eigen::Vector3d& freeAxis);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  void full(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
            Eigen::Ref<Eigen::MatrixXd> J) const;
  int frame_;
  bool projected_ = false;
  Eigen::Matrix<double, 3, 2> across_;  ///< orthonormal basis across the free axis
};

/// World angular velocity change of `frame` over slices s0, s1, s2 (dt apart, rad/s):
/// (2 vec(R2 R1^-1) - 2 vec(R1 R0^-1)) / dt, and its derivative per slice (3 x numQ).
Eigen::Vector3d angularVelocityChange(const geometry::SceneState& s0, const geometry::SceneState& s1,
                                      const geometry::SceneState& s2, int frame, double dt,
                                      Eigen::MatrixXd J[3]);

/// Angular velocity change of `frame` across slice t (3 rows, rad/s, world axes):
/// (2 vec(R(t) R(t-1)^-1) - 2 vec(R(t-1) R(t-2)^-1)) / dt with rotations as unit quaternions.
/// With WorldAcceleration at zero, the switch rule of a whole pose: an object picked up from
/// rest does not start to turn with the hand at the grasp slice (the p1 hook turned 3 deg
/// there and its tip, 0.4 m away, went 1.3 cm into the table).
class AngularAcceleration : public PathTerm {
 public:
  AngularAcceleration(PathContext& ctx, int t, int frame);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_;
  double dt_;
};

/// Velocity change of `frame` across slice t minus `acceleration * dt` (3 rows, m/s):
/// (p(t) - 2 p(t-1) + p(t-2)) / dt - a dt. a = 0: the switch rule; a = g: free flight.
class WorldAcceleration : public PathTerm {
 public:
  WorldAcceleration(PathContext& ctx, int t, int frame, const Eigen::Vector3d& acceleration);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_;
  double dt_;
  Eigen::Vector3d target_;
};

/// P2: a body that stays in free flight across another body's switch flies on one parabola.
/// The ballistic arc through its keyframes a, b (before the switch) ends with the velocity
/// the arc through c, d (after it; b and c are the switch's one instant) starts with:
/// (p(b) - p(a)) / T1 - (p(d) - p(c)) / T2 + g (T1 + T2) / 2 = 0 (3 rows, m/s), T1, T2 the
/// slices' time gaps, g the gravity vector. Without it P2 let a barely struck ball fall
/// through the table in one phase and fly up onto the bucket in the next, and P3 started
/// with a kink of 10 m/s in its velocity.
class FlightContinuity : public PathTerm {
 public:
  FlightContinuity(PathContext& ctx, int d, int frame, const Eigen::Vector3d& gravity);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_;
  double c_[4];
  Eigen::Vector3d offset_;
};

/// P2 cost of a throw's swing (3 rows, sqrt(weight) m): the hand starts the phase before
/// the release at rest (a P2 keyframe) and reaches the flight's first velocity at the release
/// with constant acceleration, so the thrown frame covers half the release velocity times the
/// phase's duration: p(release) - p(start) - (T_h / 2) v0, with v0 = (p(next) - p(release)) /
/// T_f + g T_f / 2 from the ballistic arc to the flight's next keyframe (T_h, T_f the slices'
/// time gaps). Linear in the three positions of `frame`.
class ThrowSwing : public PathTerm {
 public:
  ThrowSwing(PathContext& ctx, int start, int release, int next, int frame, double gravity,
             double weight);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_;
  double c_[3];  ///< coefficients of p(start), p(release), p(next)
  Eigen::Vector3d offset_;
  double scale_;
};

/// Velocity change of `frame` across slice t in the plane of `support` (2 rows, m/s):
/// frictionless constant-velocity sliding. On the full path (P3) the velocities are
/// backward differences with step dt, (p(t) - 2 p(t-1) + p(t-2)) / dt; on keyframes (P2)
/// the slices' own time gaps T1 = time(t-1) - time(t-2), T2 = time(t) - time(t-1) give
/// (p(t) - p(t-1)) / T2 - (p(t-1) - p(t-2)) / T1: one slide keeps one velocity across them.
///
/// `centre`: the point of the frame whose velocity counts (frame coordinates): the centre of
/// mass of its body, which keeps a constant velocity while the body spins.
class PlanarAcceleration : public PathTerm {
 public:
  PlanarAcceleration(PathContext& ctx, int t, int frame, int support,
                     const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  /// sum_k c_k p(slice k) of the frame's world position, and the position Jacobian of each
  /// window slice.
  Eigen::Vector3d velocityChange(const Eigen::VectorXd& x, std::vector<Eigen::MatrixXd>& Jp) const;
  int frame_, support_;
  Eigen::Vector3d centre_;
  double c_[3];  ///< coefficients of p(t-2), p(t-1), p(t) in the velocity change (1/s)
};

/// Second difference of one q entry of `frame`'s joint over t-2..t, divided by dt (rad/s).
class JointAcceleration : public PathTerm {
 public:
  bool isLinear() const override { return true; }
  JointAcceleration(PathContext& ctx, int t, int frame, int entry);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int q_[3];
  double dt_;
};

/// sign * (signed distance(a, b) - offset) at t (1 row). touch: sign 1, offset 0, equality;
/// collision avoidance: sign -1, offset = margin, inequality (margin - d <= 0).
class Distance : public PathTerm {
 public:
  Distance(PathContext& ctx, int t, int a, int b, double sign, double offset, std::string group);
  bool hasCurvature() const override { return true; }
  /// With numeric curvature enabled: the full curvature by central differences (base class).
  /// Otherwise the curvature of |core_a - core_b| across the witness points, (I - n n^T) /
  /// rho, mapped by their Jacobians (second derivatives of the kinematics ignored).
  void addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                    Eigen::Ref<Eigen::MatrixXd> H) const override;
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int a_, b_;
  double sign_, offset_;
};

/// A vertex of a shape's core, in its frame's coordinates, kept clear of another frame's shape.
struct ClearanceVertex {
  int frame = -1;                                 ///< the frame whose core vertex this is
  int other = -1;                                 ///< the frame it must stay clear of
  Eigen::Vector3d local = Eigen::Vector3d::Zero(); ///< vertex in `frame`'s coordinates
};

/// Collision avoidance of two shapes whose cores both have corners (boxes, capsules), by
/// vertices: row i is offset - sd_i <= 0, sd_i the signed distance from the sphere of
/// `frame`'s radius at vertex i to `other`'s shape. A point's distance to a convex shape is
/// smooth outside it, where the distance of two boxes is not: face on face, or along parallel
/// edges, its witness points jump, and Ipopt cycles there (a box lifted off a table).
class VertexClearance : public PathTerm {
 public:
  VertexClearance(PathContext& ctx, int t, int a, int b, std::vector<ClearanceVertex> vertices,
                  double offset);
  /// The numeric curvature over the rows whose multipliers matter only (a corner far from
  /// the other shape carries a multiplier at the barrier's scale).
  void addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                    Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  std::vector<ClearanceVertex> vertices_;
  double offset_;
  mutable std::vector<char> skip_;  // rows left out while the curvature is differenced
};

/// The corners of a shape's core in its frame (boxes: up to 8, fewer when an extent of the
/// core is zero; capsules: the 2 segment ends); empty for every other shape.
std::vector<Eigen::Vector3d> coreCorners(const geometry::Shape& shape);

/// The point of frame `point` inside the box of `object` with margins (6 rows <= 0).
class Inside : public PathTerm {
 public:
  Inside(PathContext& ctx, int t, int point, int object, double margin);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int point_, object_;
  Eigen::Vector3d half_;
};

/// The centre of `object` inside the top of `support` in its x-y extents (4 rows <= 0).
class Above : public PathTerm {
 public:
  Above(PathContext& ctx, int t, int object, int support, double margin);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int object_, support_;
  Eigen::Vector2d half_;
};

/// P2's clearance between keyframes (PathOptions::sweptCollisions): from window slot 0 to
/// slot 1 (two keyframes of one phase) frame a moves by its own dynamics (a slide or a
/// flight) and b rests or does so too, each translating with its rotation of slot 0. Over
/// the part [tau0, tau1] of the interval, a's core sweeps, relative to b, the segment
/// between its interpolated positions (plus `sag` upwards for a flight's arc, the same at
/// both ends of a chord of it): the row is margin - distance(swept a, b) <= 0, exact in its
/// Jacobian through the witness's place u on the segment.
class SweptClearance : public PathTerm {
 public:
  /// sag[k]: the arc's height above the chord through the keyframes at tau_k, for a and b.
  SweptClearance(PathContext& ctx, int s, int a, int b, double tau0, double tau1,
                 const Eigen::Vector2d& sagA, const Eigen::Vector2d& sagB, double margin);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int a_, b_;
  double tau0_, tau1_, margin_;
  Eigen::Vector2d sagA_, sagB_;
};

/// Moore-Wilhelms impulse exchange between striker X and struck Y (seed eqs. 3, 6).
/// R = m_Y dv_Y; R + lambda c = 0 with c the contact normal (from Y to X) at the contact slice
/// and lambda >= 0 an extra variable; m_X dv_X + R = 0 when the striker is dynamic. With Y
/// sliding on a support, both are projected onto the support's plane.
///
/// The velocity changes are linear in the world positions of a window of slices:
/// dv = sum_k c_k p(slice_k) + constant. On the full path (P3) the window is t-2, t-1, t with
/// c = (1, -2, 1) / dt; on the keyframes of P2 it spans the keyframes around the switch, with
/// the free-flight velocities of a ballistic arc between keyframes (constant = -g T / 2).
struct ImpulseWindow {
  std::vector<int> slices;
  int contact = 0;  ///< index into slices of the slice where the normal is taken
  std::vector<double> cy, cx;  ///< coefficients of Y's and X's world positions per slice
  Eigen::Vector3d constY = Eigen::Vector3d::Zero(), constX = Eigen::Vector3d::Zero();
  /// The full-path window at switch slice t: backward differences with step dt.
  static ImpulseWindow path(int t, double dt);
};

/// Momentum exchange of an impulse: the struck body's change m_Y dv_Y + lambda n = 0 (and,
/// for a flying or sliding striker, m_X dv_X + m_Y dv_Y = 0), in the slide plane when Y
/// slides. The velocities are those of the bodies' centres of mass (setCentres; the frame
/// origins by default), which differ from a frame's origin once a body spins.
class Impulse : public PathTerm {
 public:
  Impulse(PathContext& ctx, ImpulseWindow window, int striker, int struck, int lambdaVar,
          double massX, double massY, bool momentum, int slideSupport);
  /// The centres of mass of the striker's and the struck body, in the frames' coordinates.
  void setCentres(const Eigen::Vector3d& centreX, const Eigen::Vector3d& centreY) {
    cx_ = centreX;
    cy_ = centreY;
  }
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  ImpulseWindow w_;
  int x_, y_, support_;
  double mx_, my_;
  bool momentum_;
  Eigen::Vector3d cx_ = Eigen::Vector3d::Zero(), cy_ = Eigen::Vector3d::Zero();
};

/// The contact point of an impulse whose moment turns a body: c = o_Y + u t + v n, o_Y the
/// struck body's centre of mass (`centreStruck`, in the struck frame's coordinates), n the
/// contact normal (struck to striker), t = (z x n) / |z x n| its tangent in the plane of
/// `plane` (the support the bodies spin on), (u, v) two decision variables. A point of the
/// line of action of the impulse: where in a flat contact (a tip's face on a shaft's side)
/// the impulse acts is the optimiser's choice, within the contact patch (ContactPatch).
///
/// When one of the two frames is a ball (its core is a point) the line of action passes
/// through its centre: `through` names it, c is its origin and there are no variables.
struct ContactPatchVars {
  int striker = -1, struck = -1, plane = -1, uVar = -1, vVar = -1, through = -1;
  Eigen::Vector3d centreStruck = Eigen::Vector3d::Zero();
};

/// The contact point at a state with its derivatives: Jc (3 x numQ), Juv (by u and v);
/// the normal, the plane's normal and their Jacobians.
struct PatchPoint {
  Eigen::Vector3d c, n, z, t;
  Eigen::MatrixXd Jc, Jn, Jz;
  Eigen::Matrix<double, 3, 2> Juv;
};
PatchPoint patchPoint(const geometry::SceneState& s, const ContactPatchVars& p, double u, double v);

/// The moment arm about the plane's normal of the impulse's line through c for a body with
/// centre of mass o (`centre`, coordinates of `frame`): m = ((c - o) x n) . z, with dm/dq
/// (1 x numQ) and dm/d(u, v).
double momentArm(const geometry::SceneState& s, const PatchPoint& c, int frame,
                 const Eigen::Vector3d& centre, Eigen::MatrixXd& Jq, Eigen::RowVector2d& Juv);

/// The contact point within both bodies, inflated by `tolerance` (2 rows <= 0, m): signed
/// distance(c, striker) - tolerance and signed distance(c, struck) - tolerance. Two touching
/// bodies meet in their contact patch: a flat contact lets c move along it, a rounded one
/// about sqrt(2 r tolerance) off the touching point.
class ContactPatch : public PathTerm {
 public:
  ContactPatch(PathContext& ctx, int t, const ContactPatchVars& vars, double tolerance);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  ContactPatchVars p_;
  double tolerance_;
};

/// How an impulse's moment enters a spinning body's Spin row: the contact (its point's
/// variables and the frames), the force on the body `forceSign` * lambda n (-1 for the
/// struck body, +1 for the striker's), the window slice of the contact, the body's centre
/// of mass (coordinates of the spinning frame) and its inverse moment of inertia about z.
struct SpinContact {
  ContactPatchVars patch;
  int lambdaVar = -1, slice = 0;
  double forceSign = -1, inverseInertia = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

/// Spin of a body on a support about the support's normal z (1 row, rad/s): the change of
/// its angular velocity w . z across a window, less the change the moment of an impulse
/// makes (Euler's equation integrated over the exchange, seed eq. 4 restricted to the plane),
///   (w_after - w_before) - forceSign lambda ((c - o) x n) . z / I_z,
/// c the contact point, o the centre of mass. Path form (P3): slices t-2, t-1, t and
/// w . z = 2 z . vec(R(k) R(k-1)^-1) / dt from world rotations, so the window may span the
/// switch that starts the slide. Keyframe form (P2): w from the planar joint's angle phi,
/// sum_k coefficients[k] phi(slice k) (the slices' own time gaps), every slice in one planar
/// joint. Without a contact, a frictionless slide spins at a constant rate. The row is
/// scaled by `radius` (m), the body's radius of gyration about z, so that it reads as the
/// velocity change of a point that far from the axis (m/s, like the slide's own rows): a
/// small ball's spin, which a tiny moment arm changes by radians per second, is then no
/// stiffer than its slide.
class Spin : public PathTerm {
 public:
  Spin(PathContext& ctx, std::vector<int> slices, int frame, int support,
       std::vector<double> phiCoefficients, std::optional<SpinContact> contact, double radius);
  bool isLinear() const override { return !phi_.empty() && !contact_; }
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_, support_;
  std::vector<double> phi_;
  std::vector<int> phiQ_;
  std::optional<SpinContact> contact_;
  double dt_, radius_;
};

/// The flying striker's velocity change along the normal z of the plane the struck object
/// slides on: z . (m_X dv_X - lambda n) = 0 (kg m/s). Impulse balances momentum only in that
/// plane when the struck object slides (the support takes the rest of its impulse); the
/// striker has no support, so without this row its rebound across the plane was free
/// (RSS'18 p5: a thrown box gained 5 m/s upwards from a 0.17 kg m/s impulse).
class StrikerRebound : public PathTerm {
 public:
  StrikerRebound(PathContext& ctx, ImpulseWindow window, int striker, int struck, int lambdaVar,
                 double massX, int slideSupport);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  ImpulseWindow w_;
  int x_, y_, support_;
  double mx_;
};

/// Bodies that spin on their support (inverse moments of inertia about its normal, 0 for
/// none; the striker body's centre of mass in the striker frame's coordinates, the struck
/// one's in the patch): their spin change adds lambda m^2 / I_z to the contact's normal
/// velocity change, m the moment arm of the contact point.
struct ApproachSpin {
  ContactPatchVars patch;
  double inverseInertiaX = 0, inverseInertiaY = 0;
  Eigen::Vector3d centreX = Eigen::Vector3d::Zero();
};

/// Newton's restitution bound on an impulse exchange (P3, exchange at slice t over the
/// window t-2, t-1, t), coefficient at most 1: with n the contact normal at t (from the
/// struck object Y to the striker X), c the point of X's body that is at Y's origin at t
/// (l = R_X(t)^T (p_Y(t) - o_X(t)), carried rigidly to t-1 and t-2), the closing speed
/// before the exchange v = -[(c(t-1) - c(t-2)) - (p_Y(t-1) - p_Y(t-2))] . n / dt and the
/// exchanged impulse lambda (kg m/s),
///   lambda (|P_Y n|^2 / m_Y + |P_X n|^2 / m_X) - 2 v <= 0   (m/s),
/// P the projection onto the plane an object slides on (identity in flight), 1/m_X = 0 for
/// a striker the robot moves. The left term is the change of the normal relative velocity
/// that the impulse makes, so the bound says the contact separates after the exchange no
/// faster than it closed before it (no energy gained), and there is no impulse unless the
/// contact closes. The exchange rows alone let a striker pass through a struck object
/// within one slice and push it from the far side (RSS'18 p6's sliding hook), or graze
/// the top of a ball at zero closing speed while a large impulse along a nearly vertical
/// normal kicks it sideways (p5's held box).
class ImpulseApproach : public PathTerm {
 public:
  /// inverseMass*: 1/m of the bodies (0 for a striker the robot moves); support*: the
  /// frame whose x-y plane the object slides on after the exchange, -1 in flight.
  ImpulseApproach(PathContext& ctx, int t, int striker, int struck, int lambdaVar,
                  double inverseMassX, int supportX, double inverseMassY, int supportY,
                  const ApproachSpin& spin = ApproachSpin());
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int x_, y_;
  double dt_, invMx_, invMy_;
  int supX_, supY_;
  ContactPatchVars patch_;
  double invIx_, invIy_;
  Eigen::Vector3d centreX_;
};

/// The direction of a straight-line push: the unit vector at angle theta (an extra decision
/// variable of the push step, radians) in the x-y plane of the support, and its normal in
/// that plane. Evaluated with the support's rotation at one slice (a support may move).
struct PushDirection {
  Eigen::Vector3d along, across;
  Eigen::MatrixXd Jalong, Jacross;  ///< 3 x numQ of the slice: through the support's rotation
  Eigen::Vector3d dAlong, dAcross;  ///< derivatives by theta
};
PushDirection pushDirection(const geometry::SceneState& s, int support, double theta);

/// Straight-line push of Y by X at t along the push direction d (angle variable
/// `angleVar` on `support`): the contact normal c (from Y to X) has no component across d
/// (equality) and points against d within `cone` radians of -d (inequality
/// c . d + cos(cone) <= 0). `inequality` selects which of the two rows this term holds.
class PushNormal : public PathTerm {
 public:
  PushNormal(PathContext& ctx, int t, int pusher, int object, int support, int angleVar,
             bool inequality, double cone = M_PI / 2);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int x_, y_, support_;
  bool inequality_;
  double offset_;  ///< cos(cone) on the inequality row
};

/// Motion of Y from t-1 to t along the push direction only: displacement across it
/// (equality) or backward along it (inequality -dp . d <= 0).
class PushLine : public PathTerm {
 public:
  PushLine(PathContext& ctx, int t, int object, int support, int angleVar, bool inequality);
  bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                         Eigen::Ref<Eigen::MatrixXd> H) const override;
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int y_, support_;
  bool inequality_;
};

/// sqrt(w) * (p_frame(t, local) - p_relativeTo(t) - target) (3 rows, cost): pulls the
/// point `local` of a frame towards a world point (relativeTo = -1), or towards an offset
/// (world axes) from another frame's origin. Only the guided restarts of solveBound use
/// it, as a temporary aid to reach a basin (e.g. a striker on the far side of its target);
/// no bound's own program contains it.
class PositionGuide : public PathTerm {
 public:
  PositionGuide(PathContext& ctx, int t, int frame, const Eigen::Vector3d& target, double weight,
                const Eigen::Vector3d& local = Eigen::Vector3d::Zero(), int relativeTo = -1);
 protected:
  void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
               Eigen::Ref<Eigen::MatrixXd> J) const override;
 private:
  int frame_, relativeTo_;
  Eigen::Vector3d target_, local_;
  double scale_;
};

}  // namespace corvid::pathopt::internal
