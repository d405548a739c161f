#pragma once
/// @file
/// A frame of the kinematic tree: its place in the tree, its joint, its shape and its
/// physical and logical attributes.

#include <Eigen/Core>
#include <string>

#include "geometry/joint.hpp"
#include "geometry/pose.hpp"
#include "geometry/shape.hpp"

namespace corvid::geometry {

/// Logical roles of a frame (bit flags), as the logic level names them (rss18.md).
enum Role : unsigned {
  kRoleNone = 0,
  kRoleGripper = 1u << 0,  ///< can grasp (gripperR, gripperL)
  kRoleObject = 1u << 1,   ///< can be grasped, hit, pushed, placed
  kRoleSupport = 1u << 2,  ///< things can rest and slide on it (table, paper, bucket)
  kRolePusher = 1u << 3,   ///< can push along a straight line (stick tips)
  kRoleWall = 1u << 4,     ///< a wall (may also be a support)
  kRoleRobot = 1u << 5,    ///< part of the robot (loaded from the URDF)
};

/// "gripper", "object", "support", "pusher", "wall", "robot"; nullptr for other values.
const char* roleName(Role r);

/// One frame. Its pose relative to its parent is  origin * J(q) * post  (J: joint motion).
/// For URDF links `origin` is the URDF joint origin and `post` is identity; kinematic
/// switches choose origin, post and the initial q so that the world pose is kept.
struct Frame {
  std::string name;
  int parent = -1;  ///< frame index of the parent, -1 = world
  Pose origin;      ///< parent -> joint input frame
  Joint joint;
  Pose post;        ///< joint output frame -> this frame
  Shape shape;      ///< kNone when the frame has no geometry
  double mass = 0;  ///< kg, at the frame origin; 0 = massless (robot links, fixed scenery)
  Eigen::Vector4d colour = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);  ///< RGBA in [0,1]
  unsigned roles = kRoleNone;                                    ///< Role bit flags
  bool collides = true;  ///< takes part in collision queries (if it has a shape)

  bool hasRole(Role r) const { return (roles & r) != 0; }
};

}  // namespace corvid::geometry
