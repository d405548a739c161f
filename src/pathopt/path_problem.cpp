#include "pathopt/path_problem.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <stdexcept>

#include "collision/broad_phase.hpp"
#include "collision/signed_distance.hpp"
#include "geometry/inertia.hpp"
#include "pathopt/features.hpp"
#include "pathopt/path_layout.hpp"
#include "pathopt/path_term.hpp"

namespace corvid::pathopt {

using internal::ConstraintEffect;
using internal::FrameMode;
using internal::ModeKind;
using internal::PathContext;
using internal::PathTerm;
using optim::TermKind;

struct PathProblem::Impl {
  const geometry::Scene* scene = nullptr;
  PathOptions options;
  internal::SkeletonModel model;
  internal::SliceLayout layout;
  std::unique_ptr<PathContext> ctx;
  optim::Problem problem;
  Eigen::VectorXd x0;
  std::vector<std::string> groups;
  double constantViolation = 0;
  std::vector<int> lambdaVars;
  std::vector<std::pair<int, int>> patchVars;  ///< per impulse: its contact point's (u, v), or -1
  std::vector<int> pushAngleVars;  ///< per step: its push-direction variable, or -1
  std::vector<std::vector<int>> restingOn;  ///< per frame: frames it touches in the loaded scene

  void add(const std::shared_ptr<PathTerm>& term, TermKind kind, bool countIfConstant = true) {
    if (term->isConstant()) {
      if (!countIfConstant || kind == TermKind::kCost) return;
      Eigen::VectorXd v(term->dimension());
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(term->dimension(), term->variables().size());
      term->evaluate(x0, v, J);
      for (int i = 0; i < v.size(); ++i)
        constantViolation += kind == TermKind::kEquality ? std::abs(v[i]) : std::max(0.0, v[i]);
      return;
    }
    if (kind != TermKind::kCost && options.numericCurvature && !term->isLinear())
      term->enableNumericCurvature(true);
    term->setAnalyticCurvature(options.analyticCurvature);
    problem.addTerm(term, kind);
    groups.push_back(term->group());
  }

  const FrameMode& mode(int t, int f) const { return model.modes[ctx->epoch(t)][f]; }
  int switchSliceOfEpoch(int e) const { return e <= 0 ? -1 : layout.switchSlice[e - 1]; }
  /// P1/P2: slice t is the second slice of a switch, the same instant as t-1.
  bool instantAfter(int t) const {
    return !isP3() && t > 0 &&
           std::count(layout.switchSlice.begin(), layout.switchSlice.end(), t) > 0;
  }
  bool jointIn(int t, int f, int gen) const {
    return t >= 0 && ctx->config(t).findBlock(f, gen) >= 0;
  }
  bool isP3() const { return layout.level == BoundLevel::kPath; }

  /// True when an impulse at slice t involves frame f or a part rigidly joined to it (a
  /// sliding hook whose tip strikes: the hook's velocity changes there).
  bool impulseAt(int t, int f) const {
    if (t < 0) return false;
    const auto& cfg = model.configs[layout.epoch[t]];
    for (int j = 0; j < model.numSteps; ++j) {
      if (layout.switchSlice[j] != t) continue;
      for (const auto& c : model.constraints[j])
        if (c.predicate == Predicate::kImpulse)
          for (int k = 0; k < 2; ++k)
            if (c.frames[k] == f || cfg.bodyRoot(c.frames[k]) == f) return true;
    }
    return false;
  }

  /// A body's mass distribution for its spin on `support`: its centre of mass in f's
  /// coordinates, its inverse moment of inertia about the support's normal through it, and
  /// that normal in f's coordinates (the spin axis; constant while the body slides).
  struct SpinBody {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitZ();
    double inverseInertia = 0, gyration = 1;  ///< 1/I_z, sqrt(I_z / m) (m)
    double reach = 0;  ///< radius about the centre of mass of a ball holding the body's shapes
  };
  SpinBody spinBody(int t, int f, int support) const {
    const auto& cfg = ctx->config(t);
    const auto& st = ctx->state(t, x0);
    const int root = cfg.bodyRoot(f);
    std::vector<geometry::MassPart> parts;
    for (int g = 0; g < cfg.numFrames(); ++g)
      if (cfg.bodyRoot(g) == root && cfg.frame(g).mass > 0)
        parts.push_back({cfg.frame(g).mass, st.position(g), st.rotation(g),
                         geometry::shapeInertia(cfg.frame(g).shape.type, cfg.frame(g).shape.size,
                                                cfg.frame(g).mass)});
    SpinBody b;
    if (parts.empty()) return b;
    const geometry::BodyInertia I = geometry::combineParts(parts);
    for (int g = 0; g < cfg.numFrames(); ++g)
      if (cfg.bodyRoot(g) == root && cfg.frame(g).shape.hasGeometry())
        b.reach = std::max(b.reach, (st.position(g) - I.centre).norm() + 0.5 * cfg.frame(g).shape.size.norm());
    const Eigen::Vector3d z = st.rotation(support).col(2);
    b.centre = st.rotation(f).transpose() * (I.centre - st.position(f));
    b.axis = st.rotation(f).transpose() * z;
    const double Iz = z.dot(I.inertia * z);
    b.inverseInertia = Iz > 1e-12 ? 1.0 / Iz : 0.0;
    if (Iz > 1e-12) b.gyration = std::sqrt(Iz / I.mass);
    return b;
  }

  double bodyMass(int t, int f) const {
    const auto& s = ctx->config(t);
    const int root = s.bodyRoot(f);
    double m = 0;
    for (int g = 0; g < s.numFrames(); ++g)
      if (s.bodyRoot(g) == root) m += s.frame(g).mass;
    if (!(m > 0))
      throw std::invalid_argument("impulse exchange needs a positive mass on the body of '" +
                                  s.frame(f).name + "'");
    return m;
  }

  /// Angle in the x-y plane of `support` of the direction from `object` to the robot's
  /// first link, in the loaded scene.
  double towardsRobot(int object, int support) const;

  void build(const PathProblem* coarse, const Eigen::VectorXd* coarseX, const PathProblem& self);
  void addVariables();
  void addCosts();
  void addModeTerms();
  void addEffectTerms();
  void addCollisionTerms();
  /// Also choose collision pairs at this point (PathProblem's collisionsAlsoAt), or null.
  const Eigen::VectorXd* collisionsAlsoAt = nullptr;
  void addCollisionPair(int t, const geometry::SceneState& st, int a, int b);
  void addSweptCollisions();
  std::vector<int> effectSlices(const ConstraintEffect& c) const;
  std::optional<internal::ImpulseWindow> impulseWindow(const ConstraintEffect& c) const;
  /// With PathOptions::slideSpin, the support on which a body of impulse c spins in P3 (the
  /// struck object's slide after it, or a sliding striker's before it); -1 when neither
  /// slides, at P1/P2 and without the option (translational slides ignore the moment).
  int spinPlane(const ConstraintEffect& c) const {
    const int s = layout.switchSlice[c.step];
    if (s < 1 || !isP3() || !options.slideSpin) return -1;
    const FrameMode& my = mode(s, c.frames[1]);
    if (my.kind == ModeKind::kSlide) return my.parent;
    const FrameMode& mx = mode(s - 1, model.configs[layout.epoch[s - 1]].bodyRoot(c.frames[0]));
    return mx.kind == ModeKind::kSlide ? mx.parent : -1;
  }
  /// The frame of impulse c whose core is a point (a ball), -1 for none.
  int ballOf(const ConstraintEffect& c) const {
    for (int f : {c.frames[1], c.frames[0]}) {
      const geometry::Shape& sh = scene->frame(f).shape;
      if (sh.hasGeometry() && sh.type != geometry::ShapeType::kConvexMesh &&
          sh.coreHalfExtents().norm() < 1e-9)
        return f;
    }
    return -1;
  }
  /// The contact patch of impulse number i (constraint c), with its struck body's centre.
  internal::ContactPatchVars patchOf(int i, const ConstraintEffect& c) const {
    internal::ContactPatchVars p;
    p.through = ballOf(c);
    p.striker = c.frames[0];
    p.struck = c.frames[1];
    p.plane = spinPlane(c);
    p.uVar = patchVars[i].first;
    p.vVar = patchVars[i].second;
    const int s = layout.switchSlice[c.step];
    p.centreStruck = spinBody(s, p.struck, p.plane).centre;
    return p;
  }
  /// Puts each impulse's contact point variables (u, v) where x's witness points are at its
  /// contact slice.
  void seedContactPoints(Eigen::VectorXd& x) const;
  bool projectableToP1(const ConstraintEffect& c) const;
  /// contactSeed's end-on guides of a push of `object` by `pusher` in step j: the push angle,
  /// or NaN when the pusher is not long.
  double pushEndOn(int pusher, int object, int j, const Eigen::Vector3d& base, double offset,
                   ContactSeed& seed) const;
  /// P3 initialisation: along every push, the robot joints that keep the pusher's pose
  /// relative to the pushed object interpolated between the push's P2 keyframes.
  void keepPushContacts(const Impl& coarse, const Eigen::VectorXd& coarseX, Eigen::VectorXd& x) const;
  /// P3 initialisation: before every throw, the robot joints that swing the thrown object
  /// from rest to its release point at the velocity its flight starts with.
  void windUpThrows(Eigen::VectorXd& x) const;
  /// P3 initialisation: before every impulse a robot-held striker gives, the robot joints
  /// that swing the striker from rest to the contact at a velocity that lets the exchange
  /// give the struck object its velocity (PathOptions::hitWindUp).
  void windUpHits(Eigen::VectorXd& x) const;
  /// Whether the striker `a` of an impulse at step j's switch is held, just before it, by
  /// something the robot moves (its body's parent then).
  int heldStrikerParent(int j, int a) const;
  /// The wind-ups' common step: over slices from..to-1 of `epoch`, the robot joints (damped
  /// least squares, slice after slice) that put the point `local` of `frame` (in its frame)
  /// at point(time), the frame keeping its rotation on the interpolated start.
  void followPoint(Eigen::VectorXd& x, int frame, const Eigen::Vector3d& local, int from, int to,
                   int epoch, const std::function<Eigen::Vector3d(double)>& point) const;
  /// A throw: `release` is the first slice after the switch that frees `frame` from a
  /// robot-moved parent, `start` the first slice of the phase that ends there.
  struct ThrowRelease {
    int release, start, frame;
  };
  std::vector<ThrowRelease> throwReleases() const;
  void addThrowSwings();
};

void PathProblem::Impl::addVariables() {
  const Eigen::VectorXd base = model.configQ0[0];
  x0.resize(layout.numSliceVars);
  std::set<int> robotQ(model.robotQ.begin(), model.robotQ.end());
  for (int t = 0; t < layout.numSlices; ++t) {
    const auto& s = ctx->config(t);
    const auto names = s.qNames();
    const Eigen::VectorXd lo = s.qLower(), hi = s.qUpper();
    for (int i = 0; i < s.numQ(); ++i) {
      const bool limited = options.jointLimits || !robotQ.count(i);
      problem.addVariable(names[i] + "@" + std::to_string(t),
                          limited ? lo[i] : optim::Problem::kInfinity * -1,
                          limited ? hi[i] : optim::Problem::kInfinity);
    }
    x0.segment(layout.varOffset[t], s.numQ()) = model.configQ0[layout.epoch[t]];
  }
  for (int j = 0; j < model.numSteps; ++j)
    for (const auto& c : model.constraints[j])
      if (c.predicate == Predicate::kImpulse) {
        if (!impulseWindow(c)) {
          lambdaVars.push_back(-1);
          patchVars.push_back({-1, -1});
          continue;
        }
        lambdaVars.push_back(problem.addVariable("impulse" + std::to_string(j), 0.0));
        x0.conservativeResize(x0.size() + 1);
        x0[x0.size() - 1] = 0.0;
        // The impulse's point of action, where its moment spins a body (seeded by
        // seedContactPoints once the slices have their values).
        std::pair<int, int> patch{-1, -1};
        // Within the struck body's reach of its centre of mass. P3 only: P2 leaves the spin
        // a hit starts free (a relaxation; the exchange with this variable in P2's few
        // keyframe rows made its solves stall).
        if (spinPlane(c) >= 0 && ballOf(c) < 0) {
          const int plane = spinPlane(c);
          const double reach = spinBody(layout.switchSlice[j], c.frames[1], plane).reach;
          patch.first = problem.addVariable("contact" + std::to_string(j) + "u", -reach, reach);
          patch.second = problem.addVariable("contact" + std::to_string(j) + "v", -reach, reach);
          x0.conservativeResize(x0.size() + 2);
          x0.tail(2).setZero();
        }
        patchVars.push_back(patch);
      }
  // A push goes along a direction of its own choosing in the support's plane: one angle per
  // push step, held over the push. It starts pointing from the object towards the robot
  // (tools mostly bring things within reach); the contact-side restarts try the others.
  pushAngleVars.assign(model.numSteps, -1);
  for (int j = 0; j < model.numSteps; ++j)
    for (int f = 0; f < scene->numFrames(); ++f) {
      const FrameMode& m = model.modes[j + 1][f];
      if (m.kind != ModeKind::kPush || m.since != j + 1) continue;
      pushAngleVars[j] = problem.addVariable("pushAngle" + std::to_string(j));
      x0.conservativeResize(x0.size() + 1);
      x0[x0.size() - 1] = towardsRobot(f, m.parent);
    }
}

double PathProblem::Impl::towardsRobot(int object, int support) const {
  geometry::SceneState s0(*scene);
  const Eigen::Vector3d base = model.robotFrames.empty() ? Eigen::Vector3d::Zero()
                                                         : s0.position(model.robotFrames.front());
  const Eigen::Vector3d d = s0.rotation(support).transpose() * (base - s0.position(object));
  return std::atan2(d.y(), d.x());
}

std::optional<internal::ImpulseWindow> PathProblem::Impl::impulseWindow(
    const ConstraintEffect& c) const {
  const int s = layout.switchSlice[c.step];
  if (s < 0 || layout.level == BoundLevel::kPose) return std::nullopt;
  if (isP3()) return internal::ImpulseWindow::path(s, layout.dt);
  // P2: the struck object's velocity just after the hit from its keyframes at the hit and
  // before the next switch, when it rested before and flies or slides in between (a
  // ballistic arc or a constant-velocity slide between them): the exchange's direction,
  // which decides on which side the striker must meet it, is then checked already at P2.
  const int y = c.frames[1];
  if (s < 1 || s + 1 >= layout.numSlices || layout.epoch[s + 1] != layout.epoch[s]) return std::nullopt;
  const ModeKind before = mode(s - 1, y).kind, after = mode(s, y).kind;
  if (before != ModeKind::kStable || (after != ModeKind::kFree && after != ModeKind::kSlide))
    return std::nullopt;
  const double T = layout.time[s + 1] - layout.time[s];
  internal::ImpulseWindow w;
  w.slices = {s, s + 1};
  w.contact = 0;
  w.cy = {-1.0 / T, 1.0 / T};
  w.cx = {0.0, 0.0};
  if (after == ModeKind::kFree) w.constY = Eigen::Vector3d(0, 0, 0.5 * options.gravity * T);
  // A flying striker (a thrown stick): its velocities just before and just after the hit
  // from the ballistic arcs through its keyframes, so that P2's exchange conserves momentum
  // too. Without them P2 let the striker fly back the way it came.
  const int x = model.configs[layout.epoch[s - 1]].bodyRoot(c.frames[0]);
  const FrameMode& xb = mode(s - 1, x);
  const FrameMode& xa = mode(s, x);
  if (s >= 2 && xb.kind == ModeKind::kFree && xa.kind == ModeKind::kFree &&
      jointIn(s - 2, x, xb.generation) && jointIn(s - 1, x, xb.generation) &&
      jointIn(s + 1, x, xa.generation) && !impulseAt(s - 1, x)) {
    const double T1 = layout.time[s - 1] - layout.time[s - 2];
    w.slices = {s - 2, s - 1, s, s + 1};
    w.contact = 2;
    w.cy = {0.0, 0.0, -1.0 / T, 1.0 / T};
    w.cx = {1.0 / T1, -1.0 / T1, -1.0 / T, 1.0 / T};
    w.constX = Eigen::Vector3d(0, 0, 0.5 * options.gravity * (T1 + T));
  }
  return w;
}

void PathProblem::Impl::seedContactPoints(Eigen::VectorXd& x) const {
  int i = 0;
  for (int j = 0; j < model.numSteps; ++j)
    for (const auto& c : model.constraints[j]) {
      if (c.predicate != Predicate::kImpulse) continue;
      const int k = i++;
      if (patchVars[k].first < 0) continue;
      const internal::ContactPatchVars p = patchOf(k, c);
      const auto& st = ctx->state(layout.switchSlice[j], x);
      const collision::DistanceResult r = collision::frameDistance(st, p.striker, p.struck);
      const internal::PatchPoint at = internal::patchPoint(st, p, 0.0, 0.0);
      const Eigen::Vector3d d = 0.5 * (r.pointA + r.pointB) - at.c;
      const double reach = spinBody(layout.switchSlice[j], p.struck, p.plane).reach;
      x[p.uVar] = std::clamp(d.dot(at.t), -reach, reach);
      if (p.vVar >= 0) x[p.vVar] = std::clamp(d.dot(at.n), -reach, reach);
    }
}

void PathProblem::Impl::addCosts() {
  for (int t = 0; t < layout.numSlices; ++t) {
    const double duration = ctx->time(t) - (t == 0 ? 0.0 : ctx->time(t - 1));
    if (isP3()) {
      add(std::make_shared<internal::ControlAcceleration>(*ctx, t, options.accelerationWeight),
          TermKind::kCost);
    } else if (std::count(layout.switchSlice.begin(), layout.switchSlice.end(), t) && t > 0) {
      // Just before and just after a switch: one instant, the robot does not move (a cost
      // of 12 |dq|^2 / gap^3 would make the program needlessly stiff).
      add(internal::ControlGap::hold(*ctx, t), TermKind::kEquality);
    } else {
      add(std::make_shared<internal::ControlGap>(*ctx, t, options.accelerationWeight),
          TermKind::kCost);
    }
    if (options.homingWeight > 0)
      add(std::make_shared<internal::Homing>(*ctx, t, options.homingWeight, duration),
          TermKind::kCost);
  }
  if (isP3() && options.pathToRest)
    add(internal::ControlAcceleration::toRest(*ctx, layout.numSlices, options.accelerationWeight),
        TermKind::kCost);
}

void PathProblem::Impl::addModeTerms() {
  const Eigen::Vector3d g(0, 0, -options.gravity);
  const int nf = scene->numFrames();
  for (int t = 0; t < layout.numSlices; ++t) {
    for (int f = 0; f < nf; ++f) {
      const FrameMode& m = mode(t, f);
      if (m.kind == ModeKind::kNone) continue;
      const auto& cfg = ctx->config(t);
      if (cfg.qStart(f) < 0) continue;  // resting as loaded: no degrees of freedom
      const bool created = m.since > 0 && switchSliceOfEpoch(m.since) == t;
      const bool held = !created && jointIn(t - 1, f, m.generation);
      const auto type = cfg.frame(f).joint.type;
      const bool impulse = impulseAt(t, f);
      // A free joint seen for the first time in this level (P1's first slice) needs its
      // quaternion scale fixed; later slices inherit it through the holds.
      if (!created && !held && type == geometry::JointType::kFree)
        add(std::make_shared<internal::QuaternionNorm>(*ctx, t, f), TermKind::kEquality);
      switch (m.kind) {
        case ModeKind::kStable:
        case ModeKind::kPush: {
          if (created) {
            add(std::make_shared<internal::RelativePoseHold>(*ctx, t, f, m.parent), TermKind::kEquality);
            if (type == geometry::JointType::kFree)
              add(std::make_shared<internal::QuaternionNorm>(*ctx, t, f), TermKind::kEquality);
          } else if (held) {
            std::vector<int> entries;
            if (m.kind == ModeKind::kPush) {
              entries = {2};
            } else {
              for (int i = 0; i < cfg.frame(f).joint.dim(); ++i) entries.push_back(i);
            }
            add(std::make_shared<internal::JointHold>(*ctx, t, f, entries), TermKind::kEquality);
          }
          if (m.kind == ModeKind::kPush) {
            add(std::make_shared<internal::Distance>(*ctx, t, m.pusher, f, 1.0, 0.0, "push"),
                TermKind::kEquality);
            const int angle = pushAngleVars[m.since - 1];
            add(std::make_shared<internal::PushNormal>(*ctx, t, m.pusher, f, m.parent, angle, false),
                TermKind::kEquality);
            add(std::make_shared<internal::PushNormal>(*ctx, t, m.pusher, f, m.parent, angle, true,
                                                       options.pushNormalCone),
                TermKind::kInequality);
            if (!created && t >= 1) {
              add(std::make_shared<internal::PushLine>(*ctx, t, f, m.parent, angle, false),
                  TermKind::kEquality);
              add(std::make_shared<internal::PushLine>(*ctx, t, f, m.parent, angle, true),
                  TermKind::kInequality);
            }
          }
          break;
        }
        case ModeKind::kFree: {
          if (created) {
            add(std::make_shared<internal::RotationHold>(*ctx, t, f), TermKind::kEquality);
            add(std::make_shared<internal::QuaternionNorm>(*ctx, t, f), TermKind::kEquality);
            if (!isP3())
              add(std::make_shared<internal::PositionHold>(*ctx, t, f), TermKind::kEquality);
          } else if (held) {
            // P2: the two slices of a switch are one instant, so a body flying through it
            // keeps its position too (P2's flight rows link keyframes a phase apart, not
            // these two; without this a thrown striker jumped a metre onto its target within
            // the switch, RSS'18 p3).
            std::vector<int> entries{3, 4, 5, 6};
            if (instantAfter(t)) entries = {0, 1, 2, 3, 4, 5, 6};
            add(std::make_shared<internal::JointHold>(*ctx, t, f, entries), TermKind::kEquality);
            if (isP3() && !impulse)
              add(std::make_shared<internal::WorldAcceleration>(*ctx, t, f, g), TermKind::kEquality);
            // P2: a flight through another body's switch is one parabola across the
            // keyframes of the two phases (an impulse on this body may change it there).
            if (!isP3() && instantAfter(t - 1) && jointIn(t - 3, f, m.generation) &&
                mode(t - 3, f).kind == ModeKind::kFree && !impulseAt(t - 1, f))
              add(std::make_shared<internal::FlightContinuity>(*ctx, t, f, g), TermKind::kEquality);
          }
          break;
        }
        case ModeKind::kSlide: {
          if (!options.slideSpin) {
            // Translational slides (the default): the object keeps its orientation, as in a
            // flight (the impulse's moment is not modelled). A free yaw let P2 turn a struck
            // hook by 90 degrees about its origin with a zero impulse, and P3 spin it in one
            // slice.
            if (created) {
              add(std::make_shared<internal::RotationHold>(*ctx, t, f), TermKind::kEquality);
              if (!isP3())
                add(std::make_shared<internal::PositionHold>(*ctx, t, f), TermKind::kEquality);
            } else if (held) {
              // P3: constant velocity slice by slice. P2: one velocity over the slide's
              // keyframes after the one that started it, except across an impulse (a
              // sliding striker or a second hit changes it there; P2 does not model that).
              const bool keyframes = !isP3() && jointIn(t - 2, f, m.generation) &&
                                     !impulseAt(t - 1, f);
              const bool constantVelocity = (isP3() || keyframes) && !impulse;
              // Where no velocity row links them, the two slices of a P2 switch (one
              // instant) keep the slider in place, as for a flight.
              std::vector<int> entries{2};
              if (!constantVelocity && instantAfter(t))
                for (int i = 0; i < cfg.frame(f).joint.dim(); ++i)
                  if (i != 2) entries.push_back(i);
              add(std::make_shared<internal::JointHold>(*ctx, t, f, entries), TermKind::kEquality);
              if (constantVelocity)
                add(std::make_shared<internal::PlanarAcceleration>(*ctx, t, f, m.parent),
                    TermKind::kEquality);
            }
            break;
          }
          // PathOptions::slideSpin. A slide is a rigid body's frictionless motion on its
          // support: its centre of mass
          // keeps its velocity in the support's plane and the body its spin about the
          // support's normal (Spin), except where an impulse changes them (the exchange
          // rows of addEffectTerms, with the impulse's moment about the centre of mass).
          const SpinBody body = spinBody(t, f, m.parent);
          if (created) {
            if (isP3()) {
              // The body keeps its tilt across the switch and may start to spin there.
              add(std::make_shared<internal::RotationHold>(*ctx, t, f, body.axis),
                  TermKind::kEquality);
              if (!impulse && t >= 2)
                add(std::make_shared<internal::Spin>(*ctx, std::vector<int>{t - 2, t - 1, t}, f,
                                                     m.parent, std::vector<double>{}, std::nullopt,
                                                     body.gyration),
                    TermKind::kEquality);
            } else {
              // P2: the two slices of the switch are one instant.
              add(std::make_shared<internal::RotationHold>(*ctx, t, f), TermKind::kEquality);
              add(std::make_shared<internal::PositionHold>(*ctx, t, f), TermKind::kEquality);
            }
          } else if (held) {
            // P3: constant velocity and spin slice by slice. P2: one velocity and one spin
            // over the slide's keyframes after the one that started it, except across an
            // impulse (a sliding striker or a second hit changes them there; P2 does not
            // model that).
            const bool keyframes = !isP3() && jointIn(t - 2, f, m.generation) &&
                                   !impulseAt(t - 1, f);
            const bool constantVelocity = (isP3() || keyframes) && !impulse;
            if (constantVelocity) {
              add(std::make_shared<internal::PlanarAcceleration>(*ctx, t, f, m.parent, body.centre),
                  TermKind::kEquality);
              // Within one planar joint the spin is the joint angle's rate: a linear row
              // (the slices' own gaps at P2, dt at P3); across the switch that started the
              // slide, world rotations.
              std::vector<double> phi;
              if (jointIn(t - 2, f, m.generation)) {
                const double T1 = ctx->time(t - 1) - ctx->time(t - 2), T2 = ctx->time(t) - ctx->time(t - 1);
                phi = {1.0 / T1, -1.0 / T1 - 1.0 / T2, 1.0 / T2};
              }
              add(std::make_shared<internal::Spin>(*ctx, std::vector<int>{t - 2, t - 1, t}, f,
                                                   m.parent, phi, std::nullopt, body.gyration),
                  TermKind::kEquality);
            } else if (instantAfter(t)) {
              // Where no velocity row links them, the two slices of a P2 switch (one
              // instant) keep the slider in place, as for a flight.
              std::vector<int> entries;
              for (int i = 0; i < cfg.frame(f).joint.dim(); ++i) entries.push_back(i);
              add(std::make_shared<internal::JointHold>(*ctx, t, f, entries), TermKind::kEquality);
            }
          }
          break;
        }
        case ModeKind::kNone: break;
      }
    }
  }
  if (!isP3()) return;
  // Switch rule (seed IV-B): zero acceleration of the switching object at its switch slice,
  // except when it takes part in an impulse exchange there.
  for (int j = 0; j < model.numSteps; ++j) {
    const int s = layout.switchSlice[j];
    for (int f : model.switchedFrames[j]) {
      // A moving object that comes to rest (a landing on a support or a catch) exchanges an
      // impulse with what stops it, so it is exempt like the partners of an impulse.
      const ModeKind before = model.modes[j][f].kind, after = model.modes[j + 1][f].kind;
      // A pushed object put down on another support (push-to-pad's sit) is stopped there
      // too; and its joint height changes with the support (the pad's top is 0.5 mm above
      // the table), a vertical step that the zero-acceleration row would read as 0.02 m/s.
      const int onto = model.modes[j + 1][f].parent;
      const bool pushedOnto = before == ModeKind::kPush && after == ModeKind::kStable &&
                              onto >= 0 && onto != model.modes[j][f].parent &&
                              scene->frame(onto).hasRole(geometry::kRoleSupport);
      const bool landing = ((before == ModeKind::kFree || before == ModeKind::kSlide) &&
                            after == ModeKind::kStable) || pushedOnto;
      if (!impulseAt(s, f) && !landing) {
        add(std::make_shared<internal::WorldAcceleration>(*ctx, s, f, Eigen::Vector3d::Zero()),
            TermKind::kEquality);
        // Its angular part where the object is then held fixed to its new parent (a grasp,
        // a handover, a place). A flight has no spin (RotationHold), so matching the angular
        // velocity at a release would forbid the hand to turn as it throws: that release
        // keeps the jump to zero spin, the model's simplification.
        if (options.angularSwitchRule && after == ModeKind::kStable)
          add(std::make_shared<internal::AngularAcceleration>(*ctx, s, f), TermKind::kEquality);
      }
    }
  }
}

std::vector<int> PathProblem::Impl::effectSlices(const ConstraintEffect& c) const {
  const int s = layout.switchSlice[c.step];
  if (s < 0) return {};
  if (!c.persistent) return {s};
  std::vector<int> out;
  for (int t = s; t < layout.numSlices && layout.epoch[t] == c.step + 1; ++t) out.push_back(t);
  return out;
}

bool PathProblem::Impl::projectableToP1(const ConstraintEffect& c) const {
  if (c.predicate == Predicate::kImpulse) return false;
  const int K = model.numSteps;
  const auto& finalCfg = model.configs[K];
  for (int f : c.frames) {
    const ModeKind k = model.modes[c.step + 1][f].kind;
    if (k == ModeKind::kFree || k == ModeKind::kSlide || k == ModeKind::kPush) return false;
    for (int j = c.step + 1; j < K; ++j)
      for (int moved : model.switchedFrames[j])
        if (finalCfg.isAncestor(moved, f) || model.configs[c.step + 1].isAncestor(moved, f))
          return false;
  }
  return true;
}

void PathProblem::Impl::addEffectTerms() {
  const int K = model.numSteps;
  for (int j = 0; j < K; ++j) {
    for (const ConstraintEffect& c : model.constraints[j]) {
      std::vector<int> slices;
      if (layout.level == BoundLevel::kPose && j < K - 1) {
        if (projectableToP1(c)) slices = {1};
      } else {
        slices = effectSlices(c);
      }
      for (int t : slices) {
        const int a = c.frames[0], b = c.frames[1];
        switch (c.predicate) {
          case Predicate::kTouch:
            add(std::make_shared<internal::Distance>(*ctx, t, a, b, 1.0, 0.0, "touch"), TermKind::kEquality);
            break;
          case Predicate::kInside:
            add(std::make_shared<internal::Inside>(*ctx, t, a, b, options.insideMargin), TermKind::kInequality);
            break;
          case Predicate::kAbove:
            add(std::make_shared<internal::Above>(*ctx, t, a, b, options.aboveMargin), TermKind::kInequality);
            break;
          case Predicate::kImpulse: {
            int lambda = -1, impulseIndex = -1;
            int count = 0;
            for (int jj = 0; jj <= j; ++jj)
              for (const auto& cc : model.constraints[jj])
                if (cc.predicate == Predicate::kImpulse) {
                  if (&cc == &c) lambda = lambdaVars[count], impulseIndex = count;
                  ++count;
                }
            auto window = impulseWindow(c);
            if (!window || lambda < 0) break;
            const int before = t - 1;
            const FrameMode& mx = mode(before, model.configs[ctx->epoch(before)].bodyRoot(a));
            const FrameMode& mxa = mode(before, a);
            // P2 knows the striker's velocity only for a flight (impulseWindow).
            const bool flying = std::any_of(window->cx.begin(), window->cx.end(),
                                            [](double v) { return v != 0.0; });
            const bool dynamic = isP3() ? (mx.kind == ModeKind::kFree || mx.kind == ModeKind::kSlide ||
                                           mxa.kind == ModeKind::kFree || mxa.kind == ModeKind::kSlide)
                                        : flying;
            const FrameMode& my = mode(t, b);
            const int support = my.kind == ModeKind::kSlide ? my.parent : -1;
            // The bodies' centres of mass (their velocities are the ones momentum balances)
            // and, for one that spins on a support, the moment of the impulse about it.
            const int rootX = model.configs[ctx->epoch(before)].bodyRoot(a);
            const int supportX = dynamic && mx.kind == ModeKind::kSlide ? mx.parent : -1;
            const int plane = spinPlane(c);
            const SpinBody bodyY = plane >= 0 ? spinBody(t, b, plane) : SpinBody();
            const SpinBody bodyX = plane >= 0 ? spinBody(before, a, plane) : SpinBody();
            auto impulse = std::make_shared<internal::Impulse>(*ctx, *window, a, b, lambda,
                                                               dynamic ? bodyMass(t, a) : 0.0,
                                                               bodyMass(t, b), dynamic, support);
            if (options.slideSpin) impulse->setCentres(bodyX.centre, bodyY.centre);
            add(impulse, TermKind::kEquality);
            internal::ContactPatchVars patch;
            if (plane >= 0) {
              patch = patchOf(impulseIndex, c);
              if (patch.uVar >= 0)
                add(std::make_shared<internal::ContactPatch>(*ctx, window->slices[window->contact],
                                                             patch, options.contactPatchTolerance),
                    TermKind::kInequality);
            }
            auto spinRow = [&](int frame, int sup, double forceSign, const SpinBody& body) {
              internal::SpinContact contact;
              contact.patch = patch;
              contact.lambdaVar = lambda;
              contact.forceSign = forceSign;
              contact.inverseInertia = body.inverseInertia;
              contact.centre = body.centre;
              contact.slice = 2;
              add(std::make_shared<internal::Spin>(*ctx, window->slices, frame, sup,
                                                   std::vector<double>{}, contact, body.gyration),
                  TermKind::kEquality);
            };
            if (plane >= 0 && support >= 0) spinRow(b, support, -1.0, bodyY);
            if (plane >= 0 && supportX >= 0) spinRow(rootX, supportX, 1.0, spinBody(before, rootX, supportX));
            // P3 only, as the bounds below it are relaxations: the rebound of a flying striker
            // off a sliding object, and the restitution bound (P3 has every striker's
            // velocity before the exchange, P2 only a flight's).
            if (isP3()) {
              if (dynamic && support >= 0 && mx.kind != ModeKind::kSlide && mxa.kind != ModeKind::kSlide)
                add(std::make_shared<internal::StrikerRebound>(*ctx, *window, a, b, lambda,
                                                               bodyMass(t, a), support),
                    TermKind::kEquality);
              const int ts = window->slices[window->contact];
              internal::ApproachSpin spin;
              spin.patch = patch;
              spin.inverseInertiaX = supportX >= 0 ? bodyX.inverseInertia : 0.0;
              spin.inverseInertiaY = support >= 0 ? bodyY.inverseInertia : 0.0;
              spin.centreX = bodyX.centre;
              add(std::make_shared<internal::ImpulseApproach>(
                      *ctx, ts, a, b, lambda, dynamic ? 1.0 / bodyMass(t, a) : 0.0, supportX,
                      1.0 / bodyMass(t, b), support, spin),
                  TermKind::kInequality);
            }
            break;
          }
          default: break;
        }
      }
    }
  }
}

void PathProblem::Impl::addCollisionTerms() {
  if (!options.collisionAvoidance) return;
  restingOn.assign(scene->numFrames(), {});
  {
    geometry::SceneState s0(*scene);
    collision::BroadPhase bp(*scene);
    bp.update(s0);
    for (auto [a, b] : bp.candidatePairs(1e-3)) {
      if (collision::frameDistance(s0, a, b).distance > 1e-3) continue;
      restingOn[a].push_back(b);
      restingOn[b].push_back(a);
    }
  }
  const int K = model.numSteps;
  for (int t = 0; t < layout.numSlices; ++t) {
    const auto& cfg = ctx->config(t);
    const auto& st = ctx->state(t, x0);
    collision::BroadPhase bp(cfg);
    bp.update(st);
    // Pairs meant to touch around t: the frames of the current and the upcoming action.
    std::set<std::pair<int, int>> touching;
    auto mark = [&](int a, int b) {
      const int ra = cfg.bodyRoot(a), rb = cfg.bodyRoot(b);
      touching.insert({std::min(ra, rb), std::max(ra, rb)});
    };
    // An object brought onto a support at a switch (a place's `above`, a sit's `inside`,
    // its new parent): the object's body against that one frame of the support's body,
    // where the frame has a shape (a gripper's frame has none: the hand's body takes what
    // it grasps). A stick placed on p3's ledge must stay out of the wall the ledge belongs
    // to (it sat 2 cm inside it one slice before the place, caught by corvid verify). While
    // an object rests or slides, its support's whole body stays exempt: p4's bucket and
    // push-to-pad's pad are plates sunk into the table, flush with its top, that a ball may
    // slide across.
    std::set<std::pair<int, int>> onFrame;  // (body root, support frame)
    auto markOn = [&](int f, int support) {
      if (scene->frame(support).shape.hasGeometry())
        onFrame.insert({cfg.bodyRoot(f), support});
      else
        mark(f, support);
    };
    // Frames of an action touch at its switch: exempt from one slice before to one after it
    // in P3 (the slices whose velocities the contact changes), at the two slices of the
    // switch in P1/P2. A wider window let a striker pass through its target before the hit
    // (RSS'18 p1: 3 cm two slices earlier, caught by corvid verify). A switched object also
    // leaves (or reaches) whatever it rested on, at the switch only: a ball lifted off the
    // table must not sink into it one slice later.
    const int window = isP3() ? 1 : 0;
    for (int j = 0; j < K; ++j) {
      const int s = layout.switchSlice[j];
      if (s < 0 || t < s - 1 - window || t > s + window) continue;
      for (const auto& c : model.constraints[j]) {
        if (c.predicate == Predicate::kAbove || c.predicate == Predicate::kInside)
          markOn(c.frames[0], c.frames[1]);
        else
          mark(c.frames[0], c.frames[1]);
      }
      // What held a switched object (the gripper of a place or a throw) stays exempt one
      // slice longer in P3. While held, the object may overlap the robot (a grasp only puts
      // the gripper point inside it); at 12.5 ms per slice (40 per phase) a hand at rest
      // could not leave a placed box in one slice: three of five nearby postures of the
      // grasp-place benchmark ended at the iteration limit (docs/pathopt.md, "Session 12").
      if (t < s - 1 || t > s + window) continue;
      for (int f : model.switchedFrames[j]) {
        const FrameMode& m = model.modes[j + 1][f];
        const FrameMode& before = model.modes[j][f];
        if (t > s) {
          if (before.parent >= 0) mark(f, before.parent);
          continue;
        }
        if (m.parent >= 0) markOn(f, m.parent);
        if (m.pusher >= 0) mark(f, m.pusher);
        if (before.parent >= 0) mark(f, before.parent);
        // What it rested on in the scene only while it still rests there as loaded: a stick
        // picked up from the table and thrown later must not pass through the table then.
        if (before.since == 0)
          for (int g : restingOn[f]) mark(f, g);
      }
    }
    for (int f = 0; f < cfg.numFrames(); ++f) {
      const FrameMode& m = mode(t, f);
      if (m.kind == ModeKind::kNone) continue;
      if (m.parent >= 0) mark(f, m.parent);
      if (m.pusher >= 0) mark(f, m.pusher);
    }
    // The broad phase's boxes overlap within the candidate distance for pairs whose shapes
    // are much farther apart (two links of the idle arm, 0.25-0.34 m apart): only pairs
    // whose distance is below it get a row (on the grasp-place benchmark at 20 slices per
    // phase, 474 of 1360 rows; docs/pathopt.md, "Session 12").
    const double near = options.collisionCandidateDistance;
    auto wanted = [&](const geometry::SceneState& at, int a, int b) {
      const int ra = cfg.bodyRoot(a), rb = cfg.bodyRoot(b);
      if (touching.count({std::min(ra, rb), std::max(ra, rb)})) return false;
      if (onFrame.count({ra, b}) || onFrame.count({rb, a})) return false;
      if (cfg.dofsOf(a).empty() && cfg.dofsOf(b).empty()) return false;
      return collision::frameDistance(at, a, b).distance < near;
    };
    std::set<std::pair<int, int>> pairs;
    for (auto [a, b] : bp.candidatePairs(near))
      if (wanted(st, a, b)) pairs.insert({a, b});
    if (collisionsAlsoAt && isP3()) {
      // (P2's recheck at its solution adds the swept rows only: its keyframes' pairs near
      // the solution, a wrist 5 mm into the table, are P3's to repair.)
      // A solution that left the guess's neighbourhood (a struck ball sliding elsewhere)
      // meets pairs the guess did not have near.
      const auto& at = ctx->state(t, *collisionsAlsoAt);
      collision::BroadPhase other(cfg);
      other.update(at);
      for (auto [a, b] : other.candidatePairs(near))
        if (!pairs.count({a, b}) && wanted(at, a, b)) pairs.insert({a, b});
    }
    const auto& st0 = ctx->state(t, x0);
    for (auto [a, b] : pairs) addCollisionPair(t, st0, a, b);
  }
}

void PathProblem::Impl::addSweptCollisions() {
  // P2's keyframes of a phase are its two ends; a body that slides or flies between them
  // (a struck ball, a thrown stick) was checked only there and could pass through whatever
  // lies on its way (RSS'18 p6: the ball slid through the long hook's shaft, and P3 could
  // not undo that). Its motion between them is a straight slide or a ballistic arc (four
  // chords), swept against every other body that is not the robot's.
  // The rows are chosen at a solution (collisionsAlsoAt: solveBound's recheck of a feasible
  // P2), those whose swept distance there is below collisionCandidateDistance: rows far
  // from active would still move the interior point's iterates.
  if (layout.level != BoundLevel::kSequence || !options.collisionAvoidance ||
      !options.sweptCollisions || !collisionsAlsoAt)
    return;
  const std::set<int> robot(model.robotQ.begin(), model.robotQ.end());
  const int K = model.numSteps;
  for (int j = 0; j < K; ++j) {
    const int s = layout.switchSlice[j];
    if (s < 0 || s + 1 >= layout.numSlices || layout.epoch[s + 1] != layout.epoch[s]) continue;
    const auto& cfg = ctx->config(s);
    auto robotMoved = [&](int f) {
      for (int d : cfg.dofsOf(f))
        if (robot.count(d)) return true;
      return false;
    };
    // 0: at rest (held by nothing the robot moves), 1: slides, 2: flies; -1: other.
    auto motion = [&](int f) {
      if (robotMoved(f)) return -1;
      const int root = cfg.bodyRoot(f);
      const FrameMode& m0 = mode(s, root);
      const FrameMode& m1 = mode(s + 1, root);
      if (m0.kind != m1.kind || m0.generation != m1.generation) return -1;
      if (m0.kind == ModeKind::kStable) return 0;
      if (m0.kind == ModeKind::kSlide) return 1;
      if (m0.kind == ModeKind::kFree) return 2;
      return -1;
    };
    // Pairs meant to touch in this phase or at its ends: the frames of this action and of
    // the next, and each frame and its parent before, during and after the phase (a slide's
    // support, what a struck object rested on, where it lands next).
    std::set<std::pair<int, int>> exempt;
    auto mark = [&](int a, int b) {
      const int ra = cfg.bodyRoot(a), rb = cfg.bodyRoot(b);
      exempt.insert({std::min(ra, rb), std::max(ra, rb)});
    };
    for (int k = j; k <= j + 1 && k < K; ++k)
      for (const auto& c : model.constraints[k])
        for (size_t i = 1; i < c.frames.size(); ++i) mark(c.frames[0], c.frames[i]);
    for (int k = j; k <= j + 2 && k <= K; ++k)
      for (int f = 0; f < cfg.numFrames(); ++f)
        if (model.modes[k][f].parent >= 0) mark(f, model.modes[k][f].parent);
    const double T = layout.time[s + 1] - layout.time[s];
    for (int a = 0; a < cfg.numFrames(); ++a) {
      const int ma = motion(a);
      if (ma < 1 || !cfg.frame(a).shape.hasGeometry()) continue;
      for (int b = 0; b < cfg.numFrames(); ++b) {
        if (b == a || !cfg.frame(b).shape.hasGeometry() || !cfg.collisionPairActive(a, b)) continue;
        const int mb = motion(b);
        if (mb < 0 || (mb >= 1 && b < a)) continue;  // a moving pair once
        const int ra = cfg.bodyRoot(a), rb = cfg.bodyRoot(b);
        if (exempt.count({std::min(ra, rb), std::max(ra, rb)})) continue;
        // Both fly: their arcs sag alike, the relative motion is straight.
        const bool arc = (ma == 2) != (mb == 2);
        const int chords = arc ? 4 : 1;
        auto sag = [&](bool flies, double tau) {
          return flies ? 0.5 * options.gravity * tau * (1 - tau) * T * T : 0.0;
        };
        for (int k = 0; k < chords; ++k) {
          const double t0 = double(k) / chords, t1 = double(k + 1) / chords;
          auto row = std::make_shared<internal::SweptClearance>(
              *ctx, s, a, b, t0, t1, Eigen::Vector2d(sag(ma == 2, t0), sag(ma == 2, t1)),
              Eigen::Vector2d(sag(mb == 2, t0), sag(mb == 2, t1)),
              options.collisionMargin - options.sweptCollisionSlack);
          Eigen::VectorXd v(1);
          Eigen::MatrixXd J(1, row->variables().size());
          row->evaluate(*collisionsAlsoAt, v, J);
          if (options.collisionMargin - v[0] < options.collisionCandidateDistance)
            add(row, TermKind::kInequality, false);
        }
      }
    }
  }
}

void PathProblem::Impl::addCollisionPair(int t, const geometry::SceneState& st, int a, int b) {
  std::vector<internal::ClearanceVertex> corners;
  if (options.collisionVertexRows && isP3()) {
    const auto& cfg = ctx->config(t);
    const auto ca = internal::coreCorners(cfg.frame(a).shape);
    const auto cb = internal::coreCorners(cfg.frame(b).shape);
    if (!ca.empty() && !cb.empty()) {
      // Only corners near the other shape at the initial guess get a row (each row adds to
      // the KKT system); a corner that comes closer during the solve meets the relaxed
      // distance row.
      auto keep = [&](int f, int g, const std::vector<Eigen::Vector3d>& local) {
        const geometry::Pose X = st.pose(f);
        const auto sphere = geometry::Shape::sphere(cfg.frame(f).shape.radius);
        for (const auto& c : local) {
          const geometry::Pose at(X.pos + X.rot * c, Eigen::Quaterniond::Identity());
          if (collision::shapeDistance(sphere, at, cfg.frame(g).shape, st.pose(g)).distance <
              options.collisionCornerDistance)
            corners.push_back({f, g, c});
        }
      };
      keep(a, b, ca);
      keep(b, a, cb);
      if (!corners.empty())
        add(std::make_shared<internal::VertexClearance>(*ctx, t, a, b, std::move(corners),
                                                        options.collisionMargin),
            TermKind::kInequality, false);
      add(std::make_shared<internal::Distance>(*ctx, t, a, b, -1.0,
                                               options.collisionMargin - options.collisionVertexSlack,
                                               "collision"),
          TermKind::kInequality, false);
      return;
    }
  }
  add(std::make_shared<internal::Distance>(*ctx, t, a, b, -1.0, options.collisionMargin,
                                           "collision"),
      TermKind::kInequality, false);
}

void PathProblem::Impl::build(const PathProblem* coarse, const Eigen::VectorXd* coarseX,
                              const PathProblem& self) {
  ctx = std::make_unique<PathContext>(model, layout);
  addVariables();
  if (coarse && coarseX) {
    const Eigen::VectorXd xi = self.interpolateFrom(*coarse, *coarseX);
    x0.head(xi.size()) = xi;
  }
  seedContactPoints(x0);
  addCosts();
  if (options.regularisationWeight > 0) {
    std::set<int> robot(model.robotQ.begin(), model.robotQ.end());
    auto regularise = [&](const std::vector<int>& vars) {
      if (vars.empty()) return;
      Eigen::VectorXd init(vars.size());
      for (size_t i = 0; i < vars.size(); ++i) init[i] = x0[vars[i]];
      add(std::make_shared<internal::Regularisation>(*ctx, vars, init, options.regularisationWeight),
          TermKind::kCost);
    };
    for (int t = 0; t < layout.numSlices; ++t) {
      std::vector<int> vars;
      for (int i = 0; i < ctx->numQ(t); ++i)
        if (!robot.count(i)) vars.push_back(layout.varOffset[t] + i);
      regularise(vars);
    }
    std::vector<int> lambdas;
    for (int v : lambdaVars)
      if (v >= 0) lambdas.push_back(v);
    // The contact points too: where no impulse acts yet (lambda = 0) nothing else depends
    // on them, and a variable in no term leaves the Newton system singular.
    for (const auto& [u, v] : patchVars)
      for (int i : {u, v})
        if (i >= 0) lambdas.push_back(i);
    regularise(lambdas);
  }
  addModeTerms();
  addThrowSwings();
  addEffectTerms();
  addCollisionTerms();
  addSweptCollisions();
}

PathProblem::PathProblem(const geometry::Scene& scene, const Skeleton& skeleton, BoundLevel level,
                         const PathOptions& options, const PathProblem* coarse,
                         const Eigen::VectorXd* coarseX, const Eigen::VectorXd* collisionsAlsoAt)
    : impl_(std::make_unique<Impl>()) {
  impl_->collisionsAlsoAt = collisionsAlsoAt;
  const std::string invalid = options.validate();
  if (!invalid.empty()) throw std::invalid_argument(invalid);
  if (skeleton.steps.empty()) throw std::invalid_argument("empty skeleton");
  impl_->scene = &scene;
  impl_->options = options;
  impl_->model = internal::buildSkeletonModel(scene, skeleton);
  impl_->layout = internal::buildSliceLayout(impl_->model, level, options);
  impl_->build(coarse, coarseX, *this);
  impl_->collisionsAlsoAt = nullptr;
}

PathProblem::~PathProblem() = default;

BoundLevel PathProblem::level() const { return impl_->layout.level; }
const optim::Problem& PathProblem::problem() const { return impl_->problem; }
const Eigen::VectorXd& PathProblem::initialGuess() const { return impl_->x0; }
int PathProblem::numSlices() const { return impl_->layout.numSlices; }
double PathProblem::dt() const { return impl_->layout.dt; }
double PathProblem::sliceTime(int t) const { return impl_->layout.time.at(t); }
const std::vector<int>& PathProblem::switchSlices() const { return impl_->layout.switchSlice; }
const std::string& PathProblem::termGroup(int i) const { return impl_->groups.at(i); }
double PathProblem::constantViolation() const { return impl_->constantViolation; }
int PathProblem::sliceVariable(int t) const { return impl_->layout.varOffset.at(t); }
int PathProblem::sliceSize(int t) const { return impl_->ctx->numQ(t); }

std::vector<int> PathProblem::robotVariables() const {
  std::vector<int> out;
  for (int t = 0; t < impl_->layout.numSlices; ++t)
    for (int i : impl_->model.robotQ) out.push_back(impl_->layout.varOffset[t] + i);
  return out;
}

int PathProblem::pushAngleVariable(int j) const { return impl_->pushAngleVars.at(j); }

EndOnContact endOnContact(double along, double up, double objectRadius,
                          const geometry::Shape& pusher, int axis, double cone) {
  const double deg = M_PI / 180.0;
  EndOnContact c;
  // Measured on RSS'18 p3 (docs/stick-puzzles.md): 15 degrees inside the cone gave the P2
  // point from which P3 came nearest to feasible; 5 degrees of tilt keep the face clear.
  c.normalAngle = std::clamp(std::min(cone, M_PI / 2) - 15.0 * deg, 0.0, 50.0 * deg);
  c.tilt = M_PI / 2 - c.normalAngle + 5.0 * deg;
  const Eigen::Vector3d core = pusher.coreHalfExtents();
  double thick = 0;
  for (int i = 0; i < 3; ++i)
    if (i != axis) thick = std::max(thick, core[i]);
  const Eigen::Vector2d corner(-(along - objectRadius), up - objectRadius);
  const Eigen::Vector2d normal(-std::cos(c.normalAngle), std::sin(c.normalAngle));
  c.axis = Eigen::Vector2d(std::cos(c.tilt), std::sin(c.tilt));
  const Eigen::Vector2d lift(-c.axis.y(), c.axis.x());
  // 2 mm off the surface: a guide target, not a contact.
  const Eigen::Vector2d edge = corner + (objectRadius + pusher.radius + 0.002) * normal;
  c.end = edge + thick * lift - pusher.radius * c.axis;
  return c;
}

ContactSeed PathProblem::contactSeed(int k, int n, bool endOn) const {
  const Impl& I = *impl_;
  ContactSeed seed;
  if (n <= 0) return seed;
  geometry::SceneState s0(*I.scene);
  const Eigen::Vector3d base = I.model.robotFrames.empty()
                                   ? Eigen::Vector3d::Zero()
                                   : s0.position(I.model.robotFrames.front());
  // k = 0, 1, 2, ...: 0, +1, -1, +2, -2, ... steps of 2 pi / n around the robot direction.
  const int m = (k + 1) / 2;
  const double offset = (k % 2 == 1 ? 1.0 : -1.0) * m * 2.0 * M_PI / n;
  auto extent = [&](int f) {
    const auto& sh = I.scene->frame(f).shape;
    return 0.5 * sh.size.minCoeff();
  };
  auto pull = [&](int striker, int object, int slice, bool struck = false) {
    const Eigen::Vector3d p = s0.position(object);
    Eigen::Vector3d toRobot = base - p;
    toRobot.z() = 0;
    const double phi = std::atan2(toRobot.y(), toRobot.x()) + offset;
    const Eigen::Vector3d d(std::cos(phi), std::sin(phi), 0);
    // A struck object: its half extent along d (its box's support distance), not its
    // largest, so a long stick lying across d is struck 1 cm behind its side, not 0.4 m
    // behind its centre.
    const Eigen::Vector3d dl = s0.rotation(object).transpose() * d;
    const auto& size = I.scene->frame(object).shape.size;
    const double along = struck ? 0.5 * size.cwiseProduct(dl.cwiseAbs()).sum() : 0.5 * size.maxCoeff();
    const Eigen::Vector3d target = p - (along + extent(striker) + 0.01) * d;
    for (int t : {slice - 1, slice})
      if (t >= 0) seed.guides.push_back({striker, t, target});
    return phi;
  };
  for (int j = 0; j < I.model.numSteps; ++j) {
    const int s = I.layout.switchSlice[j];
    if (s < 0) continue;
    for (const auto& c : I.model.constraints[j])
      if (c.predicate == Predicate::kImpulse && I.impulseWindow(c))
        pull(c.frames[0], c.frames[1], s, true);
    if (I.pushAngleVars[j] < 0) continue;
    for (int f = 0; f < I.scene->numFrames(); ++f) {
      const FrameMode& fm = I.model.modes[j + 1][f];
      if (fm.kind != ModeKind::kPush || fm.since != j + 1) continue;
      double phi = 0;
      if (endOn) {
        phi = I.pushEndOn(fm.pusher, f, j, base, offset, seed);
        if (std::isnan(phi)) continue;
      } else {
        phi = pull(fm.pusher, f, s);
      }
      const Eigen::Vector3d d = s0.rotation(fm.parent).transpose() *
                                Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
      seed.values.emplace_back(I.pushAngleVars[j], std::atan2(d.y(), d.x()));
    }
  }
  if (endOn) {
    bool any = false;
    for (const auto& g : seed.guides) any = any || g.relativeTo >= 0;
    if (!any) return ContactSeed();
  }
  return seed;
}

double PathProblem::Impl::pushEndOn(int pusher, int object, int j, const Eigen::Vector3d& base,
                                    double offset, ContactSeed& seed) const {
  const geometry::Shape& sh = scene->frame(pusher).shape;
  int axis = 0;
  sh.size.maxCoeff(&axis);
  const double half = 0.5 * sh.size[axis];
  if (half <= 0.15) return std::nan("");
  geometry::SceneState s0(*scene);
  const Eigen::Vector3d p = s0.position(object);
  Eigen::Vector3d toRobot = base - p;
  toRobot.z() = 0;
  // Sides go round the direction to where the object must end up when a later step puts it
  // above a support (push-to-pad), else round the direction to the robot.
  Eigen::Vector3d ref = toRobot;
  for (int k = j + 1; k < model.numSteps && ref == toRobot; ++k)
    for (const auto& c : model.constraints[k])
      if (c.predicate == Predicate::kAbove && c.frames[0] == object) {
        ref = s0.position(c.frames[1]) - p;
        ref.z() = 0;
        break;
      }
  const double phi = std::atan2(ref.y(), ref.x()) + offset;
  const Eigen::Vector3d d(std::cos(phi), std::sin(phi), 0);
  const Eigen::Vector3d dl = s0.rotation(object).transpose() * d;
  // The half extent of the object's outer box along d (for a rounded box at an oblique d
  // that is more than its support distance: the guide stays a few mm further off; measured
  // on RSS'18 p3, the exact support distance gave a P2 from which P3 ended at 0.17 instead
  // of 1.5e-3).
  const geometry::Shape& os = scene->frame(object).shape;
  const double along = 0.5 * os.size.cwiseProduct(dl.cwiseAbs()).sum();
  // The end that lies nearer the object in the loaded scene meets it.
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  local[axis] = half;
  if ((s0.position(pusher, local) - p).norm() > (s0.position(pusher, -local) - p).norm()) local = -local;
  const Eigen::Vector3d u = toRobot.normalized();
  // The object lies between the end and the robot when d points towards the robot: the
  // pusher then comes over it from behind, tilted, its end's lower edge on the object's
  // back-top edge (endOnContact), the contact normal inside the push cone.
  const bool over = u.dot(d) > 0;
  Eigen::Vector3d end = -(along + 0.01) * d;
  Eigen::Vector3d axisDir = u;
  if (over) {
    const Eigen::Vector3d zl = s0.rotation(object).transpose() * Eigen::Vector3d::UnitZ();
    const double up = 0.5 * os.size.cwiseProduct(zl.cwiseAbs()).sum();
    const EndOnContact c = endOnContact(along, up, os.radius, sh, axis,
                                        options.pushNormalCone);
    end = c.end.x() * d + Eigen::Vector3d(0, 0, c.end.y());
    axisDir = c.axis.x() * d + Eigen::Vector3d(0, 0, c.axis.y());
  }
  const Eigen::Vector3d centre = end + half * axisDir;
  const int s = layout.switchSlice[j];
  int last = -1;
  for (int t = 0; t < layout.numSlices; ++t)
    if (layout.epoch[t] == j + 1) last = t;
  for (int t : {s - 1, s}) {
    if (t < 0) continue;
    seed.guides.push_back({pusher, t, p + end, local, -1});
    if (over) seed.guides.push_back({pusher, t, p + centre, Eigen::Vector3d::Zero(), -1});
  }
  if (last > s) {
    seed.guides.push_back({pusher, last, end, local, object});
    if (over) seed.guides.push_back({pusher, last, centre, Eigen::Vector3d::Zero(), object});
  }
  // Coming over the object, the gripper must hold the pusher near its other end to reach
  // that high and far: where an earlier step grasps the pusher (inside), the gripper is
  // pulled to that end of the pusher, 5 cm in, in its loaded pose (it rests until then).
  if (over)
    for (int k = 0; k < j; ++k) {
      const int sk = layout.switchSlice[k];
      if (sk < 0) continue;
      for (const auto& c : model.constraints[k])
        if (c.predicate == Predicate::kInside && c.frames[1] == pusher)
          for (int t : {sk - 1, sk})
            if (t >= 0)
              seed.guides.push_back({c.frames[0], t, s0.position(pusher, -local * (half - 0.05) / half),
                                     Eigen::Vector3d::Zero(), -1});
    }
  return phi;
}

void PathProblem::addGuides(const ContactSeed& seed, double weight) {
  for (const auto& g : seed.guides)
    impl_->add(std::make_shared<internal::PositionGuide>(*impl_->ctx, g.slice, g.frame, g.target,
                                                         weight, g.local, g.relativeTo),
               TermKind::kCost);
}

std::vector<SliceState> PathProblem::sliceStates(const Eigen::VectorXd& x) const {
  const Impl& I = *impl_;
  std::vector<SliceState> out;
  const int nf = I.scene->numFrames();
  for (int t = 0; t < I.layout.numSlices; ++t) {
    SliceState s;
    s.time = I.layout.time[t];
    geometry::SceneState st(I.ctx->config(t));
    st.setQ(x.segment(I.layout.varOffset[t], I.ctx->numQ(t)));
    for (int f = 0; f < nf; ++f) {
      s.poses.push_back(st.pose(f));
      s.modes.push_back(internal::modeString(I.ctx->config(t), I.mode(t, f)));
    }
    out.push_back(std::move(s));
  }
  return out;
}

Eigen::VectorXd PathProblem::interpolateFrom(const PathProblem& coarse,
                                             const Eigen::VectorXd& coarseX) const {
  const Impl& I = *impl_;
  const Impl& C = *coarse.impl_;
  const bool fromSequence = C.layout.level == BoundLevel::kSequence;
  if ((!fromSequence && C.layout.level != BoundLevel::kPath) || C.model.numSteps != I.model.numSteps)
    throw std::invalid_argument("interpolateFrom: needs a P2 or P3 problem of the same skeleton");
  Eigen::VectorXd x = I.x0;
  const int K = I.model.numSteps;
  for (int t = 0; t < I.layout.numSlices; ++t) {
    const int e = I.layout.epoch[t];
    const int n = I.ctx->numQ(t);
    // Keyframes of epoch e in the coarse problem: (time, q) pairs in this epoch's layout.
    std::vector<std::pair<double, Eigen::VectorXd>> keys;
    if (e == 0) keys.push_back({0.0, I.model.configQ0[0]});
    for (int c = 0; c < C.layout.numSlices; ++c)
      if (C.layout.epoch[c] == e)
        keys.push_back({C.layout.time[c], coarseX.segment(C.layout.varOffset[c], n)});
    Eigen::VectorXd q = keys.front().second;
    const double time = I.layout.time[t];
    if (keys.size() >= 2) {
      // Between the two keys around this time (P2 has two per epoch; a coarser P3 more).
      size_t k = 0;
      while (k + 2 < keys.size() && keys[k + 1].first <= time) ++k;
      const double t0 = keys[k].first, t1 = keys[k + 1].first;
      const double a = t1 > t0 ? std::clamp((time - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
      q = (1 - a) * keys[k].second + a * keys[k + 1].second;
      if (!fromSequence && t1 > t0) {
        // A coarser path: Catmull-Rom between its slices (a linear interpolation has kinks
        // at every coarse slice, which the finer slices' acceleration rows read as jumps of
        // the coarse velocity over the fine step); one-sided tangents at the epoch's ends,
        // and past its last coarse slice (the fine epoch ends up to one coarse step later)
        // the last tangent's line.
        const double h = t1 - t0;
        auto tangent = [&](size_t i) -> Eigen::VectorXd {
          const size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < keys.size() ? i + 1 : i;
          return (keys[hi].second - keys[lo].second) / (keys[hi].first - keys[lo].first);
        };
        const double u = (time - t0) / h;
        if (u <= 1) {
          const double h10 = u * (1 - u) * (1 - u), h11 = u * u * (u - 1);
          const double h01 = u * u * (3 - 2 * u);
          q = (1 - h01) * keys[k].second + h01 * keys[k + 1].second + h * h10 * tangent(k) +
              h * h11 * tangent(k + 1);
        } else {
          q = keys[k + 1].second + (time - t1) * tangent(k + 1);
        }
        // Flights: the straight line through the two slices plus the sag (below), exact
        // between and beyond ballistic slices.
        const auto& cfg = I.ctx->config(t);
        for (int f = 0; f < cfg.numFrames(); ++f) {
          if (I.mode(t, f).kind != ModeKind::kFree || cfg.qStart(f) < 0) continue;
          if (cfg.frame(f).joint.type != geometry::JointType::kFree || cfg.frame(f).parent >= 0) continue;
          const int qs = cfg.qStart(f);
          q.segment<3>(qs) = (1 - u) * keys[k].second.segment<3>(qs) + u * keys[k + 1].second.segment<3>(qs);
          q[qs + 2] += 0.5 * I.options.gravity * (time - t0) * (t1 - time);
        }
      }
      // Objects in free flight between the keyframes follow the ballistic arc through both
      // (the straight line plus the gravity sag), so P3 starts on its dynamics.
      const auto& cfg = I.ctx->config(t);
      for (int f = 0; f < cfg.numFrames() && fromSequence; ++f) {
        if (I.mode(t, f).kind != ModeKind::kFree || cfg.qStart(f) < 0) continue;
        if (cfg.frame(f).joint.type != geometry::JointType::kFree || cfg.frame(f).parent >= 0) continue;
        const double tc = std::clamp(time, t0, t1);
        q[cfg.qStart(f) + 2] += 0.5 * I.options.gravity * (tc - t0) * (t1 - tc);
      }
      // A spinning slide (PathOptions::slideSpin): its centre of mass, not its origin, on
      // the line between the keyframes, as the slide's rows have it.
      for (int f = 0; f < cfg.numFrames() && fromSequence && I.options.slideSpin; ++f) {
        if (I.mode(t, f).kind != ModeKind::kSlide || cfg.qStart(f) < 0) continue;
        if (cfg.frame(f).joint.type != geometry::JointType::kPlanar) continue;
        const int qs = cfg.qStart(f);
        const Eigen::Vector2d c2 =
            (cfg.frame(f).post.rot * I.spinBody(t, f, I.mode(t, f).parent).centre).head<2>();
        auto centreAt = [&](const Eigen::VectorXd& qq) {
          return Eigen::Vector2d(qq.segment<2>(qs) + Eigen::Rotation2Dd(qq[qs + 2]) * c2);
        };
        const Eigen::Vector2d c = (1 - a) * centreAt(keys[k].second) + a * centreAt(keys[k + 1].second);
        q.segment<2>(qs) = c - Eigen::Rotation2Dd(q[qs + 2]) * c2;
      }
    }
    (void)K;
    x.segment(I.layout.varOffset[t], n) = q;
  }
  for (int j = 0; j < K; ++j)
    if (I.pushAngleVars[j] >= 0 && C.pushAngleVars[j] >= 0)
      x[I.pushAngleVars[j]] = coarseX[C.pushAngleVars[j]];
  if (!fromSequence) {
    // A coarser path already has its swings, pushes and impulses (velocity changes, the
    // same at any slice length).
    for (size_t i = 0; i < I.lambdaVars.size() && i < C.lambdaVars.size(); ++i)
      if (I.lambdaVars[i] >= 0 && C.lambdaVars[i] >= 0) x[I.lambdaVars[i]] = coarseX[C.lambdaVars[i]];
    return x;
  }
  if (I.options.pushContactInit) I.keepPushContacts(C, coarseX, x);
  if (I.options.throwWindUp) I.windUpThrows(x);
  if (I.options.hitWindUp) I.windUpHits(x);
  return x;
}

namespace internal {

void reachPose(geometry::SceneState& state, int f, const geometry::Pose& target,
               const std::vector<int>& robotQ, const Eigen::VectorXd& lo,
               const Eigen::VectorXd& hi, Eigen::VectorXd& q, double rotationWeight,
               int maxSteps) {
  const int m = static_cast<int>(robotQ.size());
  Eigen::MatrixXd Jp, Jw;
  for (int it = 0; it < maxSteps; ++it) {
    state.setQ(q);
    const geometry::Pose& P = state.pose(f);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.pos - P.pos;
    const Eigen::AngleAxisd aa(target.rot * P.rot.conjugate());
    e.tail<3>() = rotationWeight * aa.angle() * aa.axis();
    if (e.norm() < 1e-9) return;
    state.jacobianPosition(f, Eigen::Vector3d::Zero(), Jp);
    state.jacobianAngular(f, Jw);
    Eigen::MatrixXd J(6, m);
    for (int k = 0; k < m; ++k) {
      J.block<3, 1>(0, k) = Jp.col(robotQ[k]);
      J.block<3, 1>(3, k) = rotationWeight * Jw.col(robotQ[k]);
    }
    const Eigen::MatrixXd A = J * J.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(e);
    const double big = dq.cwiseAbs().maxCoeff();
    if (big > kReachMaxStep) dq *= kReachMaxStep / big;
    for (int k = 0; k < m; ++k) {
      const int i = robotQ[k];
      q[i] = std::clamp(q[i] + dq[k], lo[i], hi[i]);
    }
  }
}

}  // namespace internal

namespace {

using internal::reachPose;

/// The robot joints of consecutive slices solved one after the other (reachPose per slice):
/// each slice starts from the previous slice's solution moved by the interpolated start's
/// own step, so the chain stays continuous.
class SliceChain {
 public:
  explicit SliceChain(const std::vector<int>& robotQ) : robotQ_(robotQ) {}
  Eigen::VectorXd start(const Eigen::VectorXd& line) const {
    Eigen::VectorXd q = line;
    if (solved_ && solved_->size() == line.size())
      for (int i : robotQ_) q[i] = (*solved_)[i] + line[i] - (*line_)[i];
    return q;
  }
  void solved(const Eigen::VectorXd& line, const Eigen::VectorXd& q) {
    line_ = line;
    solved_ = q;
  }

 private:
  const std::vector<int>& robotQ_;
  std::optional<Eigen::VectorXd> line_, solved_;
};

}  // namespace

void PathProblem::Impl::keepPushContacts(const Impl& C, const Eigen::VectorXd& coarseX,
                                         Eigen::VectorXd& x) const {
  // The joint-space line between a push's two P2 keyframes moves the pusher on an arc while
  // the object moves straight: they separate, and P3 rarely finds the contact again. Along
  // the push, the pusher's pose relative to the object is interpolated between the
  // keyframes instead, and the robot joints reach it.
  for (int j = 0; j + 1 <= model.numSteps; ++j) {
    if (pushAngleVars[j] < 0) continue;
    const int e = j + 1;
    for (int f = 0; f < scene->numFrames(); ++f) {
      const FrameMode& fm = model.modes[e][f];
      if (fm.kind != ModeKind::kPush || fm.since != e) continue;
      std::vector<int> keys;
      for (int c = 0; c < C.layout.numSlices; ++c)
        if (C.layout.epoch[c] == e) keys.push_back(c);
      if (keys.size() < 2) continue;
      // The pusher's contact point (its witness point, in its own frame, averaged over the
      // two keyframes) moves on the straight line between its keyframe positions relative to
      // the object, and the pusher turns about it: for a flat face of the object the contact
      // stays on the face (interpolating the pusher's origin instead lets a stick's end swing
      // off it when the stick turns).
      geometry::Pose rel[2];
      Eigen::Vector3d contactLocal = Eigen::Vector3d::Zero();
      for (int k = 0; k < 2; ++k) {
        const int c = k == 0 ? keys.front() : keys.back();
        geometry::SceneState st(C.ctx->config(c));
        st.setQ(coarseX.segment(C.layout.varOffset[c], C.ctx->numQ(c)));
        const geometry::Pose& px = st.pose(fm.pusher);
        const collision::DistanceResult d = collision::frameDistance(st, fm.pusher, f);
        contactLocal += 0.5 * (px.rot.conjugate() * (d.pointA - px.pos));
      }
      for (int k = 0; k < 2; ++k) {
        const int c = k == 0 ? keys.front() : keys.back();
        geometry::SceneState st(C.ctx->config(c));
        st.setQ(coarseX.segment(C.layout.varOffset[c], C.ctx->numQ(c)));
        const geometry::Pose& py = st.pose(f);
        const geometry::Pose& px = st.pose(fm.pusher);
        rel[k].rot = py.rot.conjugate() * px.rot;
        rel[k].pos = py.rot.conjugate() * (px.pos + px.rot * contactLocal - py.pos);
      }
      const double t0 = C.layout.time[keys.front()], t1 = C.layout.time[keys.back()];
      SliceChain chain(model.robotQ);
      for (int t = 0; t < layout.numSlices; ++t) {
        if (layout.epoch[t] != e || mode(t, f).kind != ModeKind::kPush) continue;
        const auto& cfg = ctx->config(t);
        const int n = ctx->numQ(t);
        const Eigen::VectorXd line = x.segment(layout.varOffset[t], n);
        Eigen::VectorXd q = chain.start(line);
        const double lin = t1 > t0 ? std::clamp((layout.time[t] - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
        // The object starts and ends the push at rest (smoothstep in time): the switch rule
        // wants zero acceleration where the push starts and where the object is next grasped
        // or placed.
        const double a = lin * lin * (3 - 2 * lin);
        const int qs = cfg.qStart(f);
        const int kf = C.layout.varOffset[keys.front()], kb = C.layout.varOffset[keys.back()];
        for (int i = 0; i < cfg.frame(f).joint.dim(); ++i)
          q[qs + i] = (1 - a) * coarseX[kf + qs + i] + a * coarseX[kb + qs + i];
        Eigen::VectorXd objectMoved = line;
        objectMoved.segment(qs, cfg.frame(f).joint.dim()) = q.segment(qs, cfg.frame(f).joint.dim());
        geometry::SceneState st(cfg);
        st.setQ(objectMoved);
        const geometry::Pose& py = st.pose(f);
        geometry::Pose target;
        target.rot = py.rot * rel[0].rot.slerp(a, rel[1].rot);
        target.pos = py.pos + py.rot * ((1 - a) * rel[0].pos + a * rel[1].pos) -
                     target.rot * contactLocal;
        const Eigen::VectorXd lo = cfg.qLower(), hi = cfg.qUpper();
        reachPose(st, fm.pusher, target, model.robotQ, lo, hi, q);
        x.segment(layout.varOffset[t], n) = q;
        chain.solved(line, q);
      }
    }
  }
}

std::vector<PathProblem::Impl::ThrowRelease> PathProblem::Impl::throwReleases() const {
  std::vector<ThrowRelease> out;
  const std::set<int> robot(model.robotQ.begin(), model.robotQ.end());
  for (int j = 0; j < model.numSteps; ++j) {
    const int s = layout.switchSlice[j];
    const int first = j == 0 ? 0 : layout.switchSlice[j - 1];
    if (s < 1 || s + 1 >= layout.numSlices || first < 0 || first >= s - 1) continue;
    for (int f : model.switchedFrames[j]) {
      const FrameMode& before = model.modes[j][f];
      if (before.kind != ModeKind::kStable || mode(s, f).kind != ModeKind::kFree ||
          impulseAt(s, f) || before.parent < 0)
        continue;
      const auto& heldCfg = ctx->config(s - 1);
      bool moved = false;  // held by something the robot moves
      for (int d : heldCfg.dofsOf(before.parent)) moved = moved || robot.count(d) > 0;
      if (!moved || layout.epoch[s + 1] != layout.epoch[s]) continue;
      out.push_back({s, first, f});
    }
  }
  return out;
}

void PathProblem::Impl::addThrowSwings() {
  if (layout.level != BoundLevel::kSequence || !(options.throwSwingWeight > 0)) return;
  for (const ThrowRelease& r : throwReleases()) {
    // The phase's start must hold the object already (a grasp that is its own step).
    if (!jointIn(r.start, r.frame, mode(r.release - 1, r.frame).generation)) continue;
    add(std::make_shared<internal::ThrowSwing>(*ctx, r.start, r.release, r.release + 1, r.frame,
                                               options.gravity, options.throwSwingWeight),
        TermKind::kCost);
  }
}

void PathProblem::Impl::windUpThrows(Eigen::VectorXd& x) const {
  // P2 holds the robot at rest at its keyframes, so the interpolated start releases a thrown
  // object from a still hand at the velocity of its flight: the switch rule's
  // zero-acceleration row at the release is then off by that velocity over one slice, and P3
  // has to invent the whole swing. Here the held object follows the cubic from rest at the
  // start of the holding phase to its release point with the flight's first velocity (a
  // back-swing of about 0.15 T v when P2 released it where the phase started, a constant
  // acceleration when P2's throw swing put it v T / 2 ahead), and the robot joints follow it
  // slice by slice.
  for (const ThrowRelease& r : throwReleases()) {
    const int s = r.release, first = r.start, f = r.frame;
    auto positionAt = [&](int t) {
      geometry::SceneState st(ctx->config(t));
      st.setQ(x.segment(layout.varOffset[t], ctx->numQ(t)));
      return st.pose(f).pos;
    };
    const Eigen::Vector3d start = positionAt(first);
    const double t0 = layout.time[first], T = layout.time[s] - t0;
    const Eigen::Vector3d release = positionAt(s);
    const Eigen::Vector3d v = (positionAt(s + 1) - release) / (layout.time[s + 1] - layout.time[s]);
    followPoint(x, f, Eigen::Vector3d::Zero(), first, s, layout.epoch[s - 1], [&](double time) {
      const double a = (time - t0) / T;
      const double h01 = a * a * (3 - 2 * a), h11 = a * a * (a - 1);
      Eigen::Vector3d p = (1 - h01) * start + h01 * release + h11 * T * v;
      // Only a downward release may swing from above: a hand rising to the release would
      // come from below it (through the table, for an object picked up from it). Raising
      // the release point instead (to where the swing stays above the pick-up height, the
      // flight re-drawn from there) lost more P3s than it won (docs/pathopt.md).
      if (v.z() > 0) p.z() = (1 - h01) * start.z() + h01 * release.z();
      return p;
    });
  }
}

void PathProblem::Impl::followPoint(Eigen::VectorXd& x, int frame, const Eigen::Vector3d& local,
                                    int from, int to, int epoch,
                                    const std::function<Eigen::Vector3d(double)>& point) const {
  SliceChain chain(model.robotQ);
  for (int t = from; t < to; ++t) {
    if (layout.epoch[t] != epoch) continue;
    const auto& cfg = ctx->config(t);
    const int n = ctx->numQ(t);
    const Eigen::VectorXd line = x.segment(layout.varOffset[t], n);
    Eigen::VectorXd q = chain.start(line);
    geometry::SceneState st(cfg);
    st.setQ(line);
    geometry::Pose target = st.pose(frame);
    target.pos = point(layout.time[t]) - target.rot * local;
    const Eigen::VectorXd lo = cfg.qLower(), hi = cfg.qUpper();
    st.setQ(q);
    reachPose(st, frame, target, model.robotQ, lo, hi, q);
    x.segment(layout.varOffset[t], n) = q;
    chain.solved(line, q);
  }
}

int PathProblem::Impl::heldStrikerParent(int j, int a) const {
  const auto& cfg = model.configs[j];
  const FrameMode& held = model.modes[j][cfg.bodyRoot(a)];
  if (held.kind != ModeKind::kStable || held.parent < 0) return -1;
  const std::set<int> robot(model.robotQ.begin(), model.robotQ.end());
  for (int d : cfg.dofsOf(held.parent))
    if (robot.count(d)) return held.parent;
  return -1;
}

bool PathProblem::hasHeldStrikes() const {
  const Impl& I = *impl_;
  for (int j = 0; j < I.model.numSteps; ++j)
    for (const auto& c : I.model.constraints[j])
      if (c.predicate == Predicate::kImpulse && I.heldStrikerParent(j, c.frames[0]) >= 0) return true;
  return false;
}

void PathProblem::Impl::windUpHits(Eigen::VectorXd& x) const {
  // P2 holds the robot at rest at its keyframes, so the interpolated start brings a held
  // striker to the contact from wherever the joint-space line comes from, at no speed along
  // the struck object's new velocity: the restitution bound (the velocity the exchange adds
  // is at most twice the closing speed) is then violated by the whole velocity, and P3 has
  // to invent the swing, turning the approach by up to 90 degrees. Here the striker's
  // contact point follows the cubic from rest at the start of its phase to the contact,
  // arriving at kHitApproach times the struck object's velocity just after the exchange (a
  // coefficient of restitution of 1 / kHitApproach - 1 for a striker the robot moves), and
  // after it the mirrored cubic to the next keyframe; the robot joints follow slice by slice.
  constexpr double kHitApproach = 2.0 / 3.0;
  auto positionAt = [&](int t, int f) {
    geometry::SceneState st(ctx->config(t));
    st.setQ(x.segment(layout.varOffset[t], ctx->numQ(t)));
    return Eigen::Vector3d(st.pose(f).pos);
  };
  for (int j = 0; j < model.numSteps; ++j) {
    const int s = layout.switchSlice[j];
    const int first = j == 0 ? 0 : layout.switchSlice[j - 1];
    if (s < 2 || s + 1 >= layout.numSlices || first < 0 || first >= s - 1) continue;
    for (const auto& c : model.constraints[j]) {
      if (c.predicate != Predicate::kImpulse) continue;
      const int a = c.frames[0], b = c.frames[1];
      const int parent = heldStrikerParent(j, a);
      if (parent < 0) continue;
      const Eigen::Vector3d v = kHitApproach * (positionAt(s + 1, b) - positionAt(s, b)) /
                                (layout.time[s + 1] - layout.time[s]);
      // The striker's contact point (its witness point at the contact slice, fixed in its
      // frame) is what follows the cubic; the frame's rotation stays the line's. (A long
      // striker meets the object with its end while the line turns it: its origin may even
      // move away from the object.)
      auto pointAt = [&](int t, const Eigen::Vector3d& local) {
        geometry::SceneState st(ctx->config(t));
        st.setQ(x.segment(layout.varOffset[t], ctx->numQ(t)));
        return Eigen::Vector3d(st.pose(a).pos + st.pose(a).rot * local);
      };
      Eigen::Vector3d contactLocal;
      {
        geometry::SceneState st(ctx->config(s));
        st.setQ(x.segment(layout.varOffset[s], ctx->numQ(s)));
        const collision::DistanceResult d = collision::frameDistance(st, a, b);
        contactLocal = st.pose(a).rot.conjugate() * (d.pointA - st.pose(a).pos);
      }
      if (options.hitWindUpAtOrigin) contactLocal.setZero();
      const Eigen::Vector3d start = pointAt(first, contactLocal), contact = pointAt(s, contactLocal);
      const double t0 = layout.time[first], T = layout.time[s] - t0;
      followPoint(x, a, contactLocal, first + 1, s, layout.epoch[s - 1], [&](double time) {
        const double u = (time - t0) / T;
        const double h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
        Eigen::Vector3d p = (1 - h01) * start + h01 * contact + h11 * T * v;
        // As for throws: only a downward strike may swing from above (a striker rising to
        // the contact would come from below it, through the table it was picked up from).
        if (v.z() > 0) p.z() = (1 - h01) * start.z() + h01 * contact.z();
        return p;
      });
      // Follow-through: from the contact at that velocity, slowing to the phase's next
      // keyframe (the mirrored cubic), instead of stopping dead in the contact slice.
      const FrameMode& after = mode(s, ctx->config(s).bodyRoot(a));
      if (after.kind != ModeKind::kStable || after.parent != parent) continue;
      const int last = j + 1 < model.numSteps ? layout.switchSlice[j + 1] : layout.numSlices - 1;
      if (last <= s + 1) continue;
      const Eigen::Vector3d next = pointAt(last, contactLocal);
      const double T2 = layout.time[last] - layout.time[s];
      followPoint(x, a, contactLocal, s + 1, last, layout.epoch[s], [&](double time) {
        const double u = (time - layout.time[s]) / T2;
        const double h01 = u * u * (3 - 2 * u), h10 = u * (1 - u) * (1 - u);
        Eigen::Vector3d p = (1 - h01) * contact + h01 * next + h10 * T2 * v;
        // A downward strike does not follow through into what it struck on.
        if (v.z() < 0) p.z() = (1 - h01) * contact.z() + h01 * next.z();
        return p;
      });
    }
  }
}

}  // namespace corvid::pathopt
