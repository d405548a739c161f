#pragma once
// Scenes for the path-optimisation tests, built in C++: a 5-joint arm on a pedestal next to
// a table, balls, a target box beyond the arm's reach, and skeleton helpers.

#include <cmath>
#include <initializer_list>
#include <string>

#include <Eigen/Geometry>

#include "geometry/scene.hpp"
#include "pathopt/skeleton.hpp"

namespace corvid::pathopt::testing {

using geometry::Frame;
using geometry::JointType;
using geometry::Pose;
using geometry::Scene;
using geometry::Shape;

inline int addRevolute(Scene& s, const std::string& name, int parent, const Pose& origin,
                       const Eigen::Vector3d& axis, double lo, double hi, double q0) {
  Frame f;
  f.name = name;
  f.parent = parent;
  f.origin = origin;
  f.joint.type = JointType::kRevolute;
  f.joint.name = name;
  f.joint.axis = axis;
  f.joint.lower = geometry::JointVector::Constant(1, lo);
  f.joint.upper = geometry::JointVector::Constant(1, hi);
  f.roles = geometry::kRoleRobot;
  return s.addFrame(f, Eigen::VectorXd::Constant(1, q0));
}

inline int addFixed(Scene& s, const std::string& name, int parent, const Pose& origin,
                    const Shape& shape, unsigned roles, double mass = 0.0) {
  Frame f;
  f.name = name;
  f.parent = parent;
  f.origin = origin;
  f.shape = shape;
  f.roles = roles;
  f.mass = mass;
  return s.addFrame(f);
}

/// An arm with yaw, shoulder, elbow, wrist pitch and wrist roll on a pedestal at the
/// origin (shoulder at z = 0.6), gripper 0.97 m from the shoulder when straight; a table top
/// at z = 0.4 over x in [0.2, 1.0]; objects as named by the flags.
struct SceneSpec {
  bool ball = true;           ///< "ball" resting on the table at (0.45, 0.15)
  bool secondBall = false;    ///< "ball2" resting on the table at (0.75, -0.25)
  bool target = false;        ///< "target": a box on the floor at (1.6, 0.3), out of reach
  bool tray = false;          ///< "tray": a support on the table at (0.6, -0.3)
  bool farBall = false;       ///< "farBall" on a stand far out of reach at (3, 0)
  bool goalBlock = false;     ///< "goal": a block standing on the table at (1.0, -0.25)
  bool standBall = false;     ///< "ball2" on a "stand" post at (0.75, -0.45), top at z = 0.8
  bool hook = false;          ///< "bar" along x on the table at (0.75, 0.2), its "barTip" across
                              ///< its +x end (a small hook whose centre of mass is off its
                              ///< origin), and a flat "block" at (0.35, -0.25)
};

/// A spec with the given flags set: with({&SceneSpec::secondBall, &SceneSpec::goalBlock}).
inline SceneSpec with(std::initializer_list<bool SceneSpec::*> flags) {
  SceneSpec s;
  for (auto f : flags) s.*f = true;
  return s;
}

inline Scene armScene(const SceneSpec& spec = {}) {
  Scene s;
  const unsigned robot = geometry::kRoleRobot;
  const int base = addFixed(s, "pedestal", -1, Pose::translation(0, 0, 0.28),
                            Shape::capsule(0.4, 0.08), robot);
  const int yaw = addRevolute(s, "yaw", base, Pose::translation(0, 0, 0.32), Eigen::Vector3d::UnitZ(),
                              -3.0, 3.0, 0.0);
  const int sh = addRevolute(s, "shoulder", yaw, Pose::identity(), Eigen::Vector3d::UnitY(), -2.0,
                             2.0, 0.6);
  addFixed(s, "upperArm", sh, Pose::translation(0, 0, 0.225), Shape::capsule(0.3, 0.04), robot);
  const int el = addRevolute(s, "elbow", sh, Pose::translation(0, 0, 0.45), Eigen::Vector3d::UnitY(),
                             -2.5, 2.5, 1.2);
  addFixed(s, "foreArm", el, Pose::translation(0, 0, 0.2), Shape::capsule(0.26, 0.035), robot);
  const int wr = addRevolute(s, "wrist", el, Pose::translation(0, 0, 0.4), Eigen::Vector3d::UnitY(),
                             -2.5, 2.5, 0.9);
  const int roll = addRevolute(s, "roll", wr, Pose::identity(), Eigen::Vector3d::UnitZ(), -3.0, 3.0,
                               0.0);
  addFixed(s, "hand", roll, Pose::translation(0, 0, 0.04), Shape::capsule(0.02, 0.03), robot);
  addFixed(s, "gripper", roll, Pose::translation(0, 0, 0.12), Shape(),
           robot | geometry::kRoleGripper);
  addFixed(s, "table", -1, Pose::translation(0.6, 0, 0.38),
           Shape::ssBox(Eigen::Vector3d(0.8, 1.2, 0.04), 0.01), geometry::kRoleSupport);
  const unsigned obj = geometry::kRoleObject;
  if (spec.ball)
    addFixed(s, "ball", -1, Pose::translation(0.45, 0.15, 0.43),
             Shape::ssBox(Eigen::Vector3d::Constant(0.06), 0.03), obj, 0.2);
  if (spec.secondBall)
    addFixed(s, "ball2", -1, Pose::translation(0.75, -0.25, 0.43),
             Shape::ssBox(Eigen::Vector3d::Constant(0.06), 0.03), obj, 0.3);
  if (spec.goalBlock)
    addFixed(s, "goal", -1, Pose::translation(1.0, -0.25, 0.45),
             Shape::ssBox(Eigen::Vector3d(0.06, 0.3, 0.1), 0.01), geometry::kRoleSupport);
  if (spec.standBall) {
    addFixed(s, "stand", -1, Pose::translation(0.75, -0.45, 0.6),
             Shape::ssBox(Eigen::Vector3d(0.06, 0.06, 0.4), 0.01), geometry::kRoleSupport);
    addFixed(s, "ball2", -1, Pose::translation(0.75, -0.45, 0.83),
             Shape::ssBox(Eigen::Vector3d::Constant(0.06), 0.03), obj, 0.3);
  }
  if (spec.target)
    addFixed(s, "target", -1, Pose::translation(1.6, 0.3, 0.1),
             Shape::ssBox(Eigen::Vector3d(0.3, 0.3, 0.2), 0.01), geometry::kRoleSupport);
  if (spec.tray)
    addFixed(s, "tray", -1, Pose::translation(0.6, -0.3, 0.41),
             Shape::ssBox(Eigen::Vector3d(0.2, 0.2, 0.02), 0.005), geometry::kRoleSupport);
  if (spec.hook) {
    const int bar = addFixed(s, "bar", -1, Pose::translation(0.75, 0.2, 0.42),
                             Shape::ssBox(Eigen::Vector3d(0.24, 0.03, 0.04), 0.01), obj, 0.2);
    Pose tip = Pose::translation(0.11, -0.05, 0);
    tip.rot = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
    addFixed(s, "barTip", bar, tip, Shape::ssBox(Eigen::Vector3d(0.1, 0.026, 0.04), 0.01), obj, 0.05);
    addFixed(s, "block", -1, Pose::translation(0.35, -0.25, 0.42),
             Shape::ssBox(Eigen::Vector3d(0.08, 0.05, 0.04), 0.01), obj, 0.15);
  }
  if (spec.farBall)
    addFixed(s, "farBall", -1, Pose::translation(3.0, 0.0, 0.43),
             Shape::ssBox(Eigen::Vector3d::Constant(0.06), 0.03), obj, 0.2);
  return s;
}

inline ModeEffect effect(Predicate p, std::vector<std::string> frames, bool persistent = false) {
  return ModeEffect{p, std::move(frames), persistent};
}

inline SkeletonStep grasp(const std::string& gripper, const std::string& object) {
  return {"grasp", {gripper, object},
          {effect(Predicate::kInside, {gripper, object}),
           effect(Predicate::kStaFree, {gripper, object}, true)}};
}

inline SkeletonStep place(const std::string& gripper, const std::string& object,
                          const std::string& support) {
  return {"place", {gripper, object, support},
          {effect(Predicate::kAbove, {object, support}),
           effect(Predicate::kStaOn, {support, object}, true)}};
}

inline SkeletonStep throwStep(const std::string& gripper, const std::string& object) {
  return {"throw", {gripper, object}, {effect(Predicate::kDynFree, {object}, true)}};
}

inline SkeletonStep hit(const std::string& striker, const std::string& object) {
  return {"hit", {striker, object},
          {effect(Predicate::kTouch, {striker, object}), effect(Predicate::kImpulse, {striker, object}),
           effect(Predicate::kDynFree, {object}, true)}};
}

inline SkeletonStep hitSlide(const std::string& striker, const std::string& object,
                             const std::string& support) {
  return {"hitSlide", {striker, object, support},
          {effect(Predicate::kTouch, {striker, object}), effect(Predicate::kImpulse, {striker, object}),
           effect(Predicate::kAbove, {object, support}, true),
           effect(Predicate::kDynOn, {support, object}, true)}};
}

inline SkeletonStep push(const std::string& pusher, const std::string& object,
                         const std::string& support) {
  return {"push", {pusher, object, support},
          {effect(Predicate::kPush, {pusher, object, support}, true)}};
}

/// A one-slice touch without a switch: the flying object reaches the target.
inline SkeletonStep land(const std::string& object, const std::string& target) {
  return {"land", {object, target}, {effect(Predicate::kTouch, {object, target})}};
}

}  // namespace corvid::pathopt::testing
