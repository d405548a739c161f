#pragma once
/// @file
/// Adds a robot described by a URDF file (urdfdom) to a Scene.

#include <map>
#include <string>
#include <vector>

#include "common/diagnostics.hpp"
#include "geometry/scene.hpp"

namespace corvid::io {

/// What was added for one robot.
struct UrdfRobot {
  std::string name;                   ///< the URDF robot name
  std::vector<int> frames;            ///< every frame added (links and collision frames)
  std::map<std::string, int> joints;  ///< URDF joint name -> frame index (moving joints)
};

/// Adds the URDF at `urdfPath` under `parent` (-1 = world) with the root link at `base`.
/// Each link becomes a frame named like the link; each collision element becomes a child
/// frame "<link>/col<i>" carrying the shape. URDF shapes: sphere, box, cylinder; corvid reads
/// the collision name "capsule" (a <cylinder> becomes a capsule whose core segment has the
/// cylinder's length) and "ssbox r=R" (a <box> with rounding radius R). Joints: revolute
/// (with limits), continuous (unlimited revolute), prismatic, fixed. Every frame gets
/// kRoleRobot. Throws InputError at `where` when the file does not parse (kInputError) or uses
/// meshes, floating or planar joints (kUnsupported).
UrdfRobot addUrdfRobot(geometry::Scene& scene, const std::string& urdfPath,
                       const geometry::Pose& base, int parent, const SourceLocation& where);

/// Excludes collisions between robot bodies at most `skip` moving joints apart (1 = only
/// directly attached bodies, which are never pairs anyway; 2 also skips the next ones).
void excludeNearbyLinks(geometry::Scene& scene, const UrdfRobot& robot, int skip);

}  // namespace corvid::io
