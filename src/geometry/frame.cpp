#include "geometry/frame.hpp"

namespace corvid::geometry {

const char* roleName(Role r) {
  switch (r) {
    case kRoleGripper:
      return "gripper";
    case kRoleObject:
      return "object";
    case kRoleSupport:
      return "support";
    case kRolePusher:
      return "pusher";
    case kRoleWall:
      return "wall";
    case kRoleRobot:
      return "robot";
    default:
      return nullptr;
  }
}

}  // namespace corvid::geometry
