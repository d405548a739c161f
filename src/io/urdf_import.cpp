#include "io/urdf_import.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace corvid::io {

namespace {

using geometry::Frame;
using geometry::JointType;
using geometry::Pose;
using geometry::Shape;

Pose toPose(const urdf::Pose& p) {
  return Pose(
      Eigen::Vector3d(p.position.x, p.position.y, p.position.z),
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized());
}

/// Rounding radius from a collision name "ssbox r=R"; negative when the name says nothing.
double ssboxRadius(const std::string& name) {
  if (name.rfind("ssbox", 0) != 0) return -1;
  auto p = name.find("r=");
  if (p == std::string::npos) return 0;
  return std::atof(name.c_str() + p + 2);
}

Shape toShape(const urdf::Collision& c, const std::string& link, const SourceLocation& where) {
  const auto& g = c.geometry;
  if (!g) throw InputError(where, "URDF link '" + link + "' has a collision without geometry");
  switch (g->type) {
    case urdf::Geometry::SPHERE:
      return Shape::sphere(std::static_pointer_cast<urdf::Sphere>(g)->radius);
    case urdf::Geometry::BOX: {
      auto b = std::static_pointer_cast<urdf::Box>(g);
      const double r = std::max(0.0, ssboxRadius(c.name));
      return Shape::ssBox(Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z), r);
    }
    case urdf::Geometry::CYLINDER: {
      auto cy = std::static_pointer_cast<urdf::Cylinder>(g);
      if (c.name == "capsule") return Shape::capsule(cy->length, cy->radius);
      return Shape::cylinder(cy->length, cy->radius, 0.0);
    }
    default:
      throw InputError(where,
                       "URDF link '" + link +
                           "': mesh collision geometry is not supported "
                           "(use sphere, box, cylinder, or the 'capsule' / 'ssbox r=R' names)",
                       ExitCode::kUnsupported);
  }
}

}  // namespace

UrdfRobot addUrdfRobot(geometry::Scene& scene, const std::string& urdfPath, const Pose& base,
                       int parent, const SourceLocation& where) {
  std::ifstream in(urdfPath);
  if (!in) throw InputError(where, "cannot open URDF file '" + urdfPath + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(ss.str());
  if (!model)
    throw InputError(where,
                     "URDF file '" + urdfPath + "' does not parse (see the urdfdom message above)");
  UrdfRobot out;
  out.name = model->getName();
  urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(where, "URDF file '" + urdfPath + "' has no root link");

  std::function<void(const urdf::LinkConstSharedPtr&, int)> addLink =
      [&](const urdf::LinkConstSharedPtr& link, int parentFrame) {
        Frame f;
        f.name = link->name;
        f.parent = parentFrame;
        f.roles = geometry::kRoleRobot;
        f.collides = false;
        if (link->inertial) f.mass = link->inertial->mass;
        const urdf::JointConstSharedPtr& j = link->parent_joint;
        if (!j) {
          f.origin = base;
        } else {
          f.origin = toPose(j->parent_to_joint_origin_transform);
          f.joint.name = j->name;
          f.joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
          switch (j->type) {
            case urdf::Joint::REVOLUTE:
            case urdf::Joint::CONTINUOUS:
              f.joint.type = JointType::kRevolute;
              break;
            case urdf::Joint::PRISMATIC:
              f.joint.type = JointType::kPrismatic;
              break;
            case urdf::Joint::FIXED:
              f.joint.type = JointType::kFixed;
              break;
            default:
              throw InputError(
                  where,
                  "URDF joint '" + j->name + "': floating and planar joints are not supported",
                  ExitCode::kUnsupported);
          }
          f.joint.setUnlimited();
          if ((j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC) &&
              j->limits) {
            f.joint.lower(0) = j->limits->lower;
            f.joint.upper(0) = j->limits->upper;
          }
        }
        if (link->visual && link->visual->material)
          f.colour =
              Eigen::Vector4d(link->visual->material->color.r, link->visual->material->color.g,
                              link->visual->material->color.b, link->visual->material->color.a);
        int idx;
        try {
          idx = scene.addFrame(f);
        } catch (const std::invalid_argument& e) {
          throw InputError(where, std::string("URDF '") + urdfPath + "': " + e.what());
        }
        out.frames.push_back(idx);
        if (f.joint.type != JointType::kFixed) out.joints[f.joint.name] = idx;
        int k = 0;
        for (const auto& c : link->collision_array) {
          Frame cf;
          cf.name = link->name + "/col" + std::to_string(k++);
          cf.parent = idx;
          cf.origin = toPose(c->origin);
          cf.shape = toShape(*c, link->name, where);
          cf.roles = geometry::kRoleRobot;
          cf.colour = f.colour;
          try {
            out.frames.push_back(scene.addFrame(cf));
          } catch (const std::invalid_argument& e) {
            throw InputError(where, std::string("URDF '") + urdfPath + "': " + e.what());
          }
        }
        for (const auto& child : link->child_links) addLink(child, idx);
      };
  addLink(root, parent);
  return out;
}

void excludeNearbyLinks(geometry::Scene& scene, const UrdfRobot& robot, int skip) {
  // Body roots of the robot, and for each its chain of ancestor body roots (self first).
  auto chain = [&](int f) {
    std::vector<int> c;
    for (int b = scene.bodyRoot(f); b >= 0;) {
      c.push_back(b);
      const int p = scene.frame(b).parent;
      b = p >= 0 ? scene.bodyRoot(p) : -1;
    }
    return c;
  };
  std::vector<int> geom;
  for (int f : robot.frames)
    if (scene.frame(f).shape.hasGeometry()) geom.push_back(f);
  for (size_t i = 0; i < geom.size(); ++i)
    for (size_t j = i + 1; j < geom.size(); ++j) {
      auto ca = chain(geom[i]), cb = chain(geom[j]);
      int best = 1 << 30;
      for (size_t x = 0; x < ca.size(); ++x)
        for (size_t y = 0; y < cb.size(); ++y)
          if (ca[x] == cb[y]) best = std::min(best, static_cast<int>(x + y));
      if (best <= skip) scene.excludeCollision(geom[i], geom[j]);
    }
}

}  // namespace corvid::io
