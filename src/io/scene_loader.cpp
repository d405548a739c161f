#include "io/scene_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "common/diagnostics.hpp"
#include "geometry/scene_state.hpp"
#include "io/urdf_import.hpp"

namespace corvid::io {

namespace {

using geometry::Frame;
using geometry::Pose;
using geometry::Role;
using geometry::Shape;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  SourceLocation at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return SourceLocation{path_, 0, 0};
    return SourceLocation{path_, m.line + 1, m.column + 1};
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what,
                         ExitCode code = ExitCode::kInputError) const {
    throw InputError(at(n), what, code);
  }

  void allowKeys(const YAML::Node& map, const std::set<std::string>& keys,
                 const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a mapping");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& s : keys) list += (list.empty() ? "" : ", ") + s;
        fail(kv.first, "unknown key '" + k + "' in " + what + " (expected one of: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& n, const std::string& what) const {
    try {
      double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, what + " must be a finite number");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, what + " must be a number");
    }
  }

  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a string");
    return n.as<std::string>();
  }

  std::vector<double> numbers(const YAML::Node& n, const std::string& what, size_t minN,
                              size_t maxN) const {
    if (!n.IsSequence()) fail(n, what + " must be a list of numbers");
    if (n.size() < minN || n.size() > maxN)
      fail(n, what + " needs " +
                  (minN == maxN ? std::to_string(minN)
                                : std::to_string(minN) + " to " + std::to_string(maxN)) +
                  " numbers, got " + std::to_string(n.size()));
    std::vector<double> v;
    for (const auto& x : n) v.push_back(number(x, what));
    return v;
  }

  /// pos + (quat | rpy) of a mapping; identity when absent.
  Pose pose(const YAML::Node& m) const {
    Pose p;
    if (m["pos"]) {
      auto v = numbers(m["pos"], "pos", 3, 3);
      p.pos = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    if (m["quat"] && m["rpy"]) fail(m["rpy"], "give either quat or rpy, not both");
    if (m["quat"]) {
      auto v = numbers(m["quat"], "quat (w, x, y, z)", 4, 4);
      Eigen::Quaterniond r(v[0], v[1], v[2], v[3]);
      if (!(r.norm() > 1e-9)) fail(m["quat"], "quat must not be zero");
      p.rot = r.normalized();
    }
    if (m["rpy"]) {
      auto v = numbers(m["rpy"], "rpy (radians)", 3, 3);
      p.rot = Pose::fromRpy(Eigen::Vector3d::Zero(), Eigen::Vector3d(v[0], v[1], v[2])).rot;
    }
    return p;
  }

  std::string resolve(const std::string& rel) const {
    if (!rel.empty() && rel[0] == '/') return rel;
    const auto slash = path_.find_last_of('/');
    return slash == std::string::npos ? rel : path_.substr(0, slash + 1) + rel;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

Role roleFromName(const Reader& rd, const YAML::Node& n) {
  const std::string s = rd.text(n, "role");
  if (s == "gripper") return geometry::kRoleGripper;
  if (s == "object") return geometry::kRoleObject;
  if (s == "support" || s == "table") return geometry::kRoleSupport;
  if (s == "pusher") return geometry::kRolePusher;
  if (s == "wall") return geometry::kRoleWall;
  rd.fail(n, "unknown role '" + s + "' (expected gripper, object, support, table, pusher or wall)");
}

Shape readShape(const Reader& rd, const YAML::Node& m) {
  const YAML::Node st = m["shape"];
  const std::string type = st ? rd.text(st, "shape") : "none";
  const YAML::Node size = m["size"];
  const bool hasRadius = static_cast<bool>(m["radius"]);
  const double radius = hasRadius ? rd.number(m["radius"], "radius") : 0.0;
  auto needSize = [&](const std::string& what) {
    if (!size) rd.fail(m, "a " + type + " needs 'size' (" + what + ")");
  };
  Shape s;
  if (type == "none") {
    if (size) rd.fail(size, "'size' given without a shape");
    return s;
  } else if (type == "sphere") {
    double r = radius;
    if (size)
      r = rd.numbers(size, "sphere size [r]", 1, 1)[0];
    else if (!hasRadius)
      rd.fail(m, "a sphere needs 'size' ([r]) or 'radius'");
    s = Shape::sphere(r);
  } else if (type == "ssBox" || type == "box") {
    needSize("[x, y, z, r] full extents and rounding radius, or [x, y, z] with 'radius'");
    auto v = rd.numbers(size, "ssBox size", 3, 4);
    if (v.size() == 4 && hasRadius)
      rd.fail(m["radius"], "the radius is given twice (size[3] and radius)");
    s = Shape::ssBox(Eigen::Vector3d(v[0], v[1], v[2]), v.size() == 4 ? v[3] : radius);
  } else if (type == "capsule") {
    needSize("[length between cap centres, r]");
    auto v = rd.numbers(size, "capsule size [length, r]", 2, 2);
    s = Shape::capsule(v[0], v[1]);
  } else if (type == "cylinder") {
    needSize("[height, radius], rounding via 'radius'");
    auto v = rd.numbers(size, "cylinder size [height, radius]", 2, 2);
    s = Shape::cylinder(v[0], v[1], radius);
  } else if (type == "mesh") {
    const YAML::Node vs = m["vertices"];
    if (!vs || !vs.IsSequence() || vs.size() == 0)
      rd.fail(m, "a mesh needs 'vertices' (a list of [x, y, z])");
    std::vector<Eigen::Vector3d> pts;
    for (const auto& v : vs) {
      auto p = rd.numbers(v, "vertex", 3, 3);
      pts.emplace_back(p[0], p[1], p[2]);
    }
    s = Shape::convexMesh(std::move(pts), radius);
  } else {
    rd.fail(st, "unknown shape '" + type +
                    "' (expected sphere, capsule, ssBox, cylinder, mesh or none)");
  }
  const std::string bad = s.validate();
  if (!bad.empty()) rd.fail(size ? size : m, bad);
  return s;
}

void readRobot(const Reader& rd, const YAML::Node& r, geometry::Scene& scene) {
  rd.allowKeys(r, {"urdf", "pos", "quat", "rpy", "q0", "grippers", "selfCollisionSkip"}, "robot");
  if (!r["urdf"])
    rd.fail(r, "robot needs 'urdf' (path of the URDF file, relative to the scene file)");
  const std::string urdf = rd.resolve(rd.text(r["urdf"], "urdf"));
  UrdfRobot robot = addUrdfRobot(scene, urdf, rd.pose(r), -1, rd.at(r["urdf"]));
  const int skip = r["selfCollisionSkip"]
                       ? static_cast<int>(rd.number(r["selfCollisionSkip"], "selfCollisionSkip"))
                       : 2;
  excludeNearbyLinks(scene, robot, skip);
  Eigen::VectorXd q = scene.q0();
  if (const YAML::Node q0 = r["q0"]) {
    if (!q0.IsMap()) rd.fail(q0, "q0 must map joint names to values");
    for (const auto& kv : q0) {
      const std::string name = kv.first.as<std::string>();
      auto it = robot.joints.find(name);
      if (it == robot.joints.end())
        rd.fail(kv.first, "robot '" + robot.name + "' has no moving joint '" + name + "'");
      const double v = rd.number(kv.second, "joint value");
      const auto& j = scene.frame(it->second).joint;
      if (v < j.lower(0) || v > j.upper(0))
        rd.fail(kv.second, "value " + std::to_string(v) + " of joint '" + name +
                               "' is outside its limits [" + std::to_string(j.lower(0)) + ", " +
                               std::to_string(j.upper(0)) + "]");
      q(scene.qStart(it->second)) = v;
    }
  }
  scene.setQ0(q);
  if (const YAML::Node g = r["grippers"]) {
    if (!g.IsSequence()) rd.fail(g, "grippers must be a list of frame names");
    for (const auto& n : g) {
      const int f = scene.find(rd.text(n, "gripper"));
      if (f < 0)
        rd.fail(n, "the robot has no frame '" + n.as<std::string>() + "' to use as a gripper");
      scene.editFrame(f).roles |= geometry::kRoleGripper;
    }
  }
}

void readFrame(const Reader& rd, const YAML::Node& m, geometry::Scene& scene) {
  rd.allowKeys(m,
               {"name", "parent", "pos", "quat", "rpy", "poseIn", "shape", "size", "radius",
                "vertices", "mass", "colour", "color", "roles", "collides"},
               "frame");
  if (!m["name"]) rd.fail(m, "a frame needs a 'name'");
  Frame f;
  f.name = rd.text(m["name"], "name");
  if (scene.find(f.name) >= 0) rd.fail(m["name"], "a frame named '" + f.name + "' exists already");
  if (m["parent"]) {
    const std::string p = rd.text(m["parent"], "parent");
    if (p != "world") {
      f.parent = scene.find(p);
      if (f.parent < 0)
        rd.fail(m["parent"],
                "unknown parent frame '" + p + "' (frames must be declared before their children)");
    }
  }
  f.origin = rd.pose(m);
  if (m["poseIn"]) {
    const std::string in = rd.text(m["poseIn"], "poseIn");
    if (in == "world") {
      if (f.parent >= 0) {
        geometry::SceneState st(scene);
        f.origin = st.pose(f.parent).inverse() * f.origin;
      }
    } else if (in != "parent") {
      rd.fail(m["poseIn"], "poseIn must be 'parent' or 'world'");
    }
  }
  f.shape = readShape(rd, m);
  if (const YAML::Node roles = m["roles"]) {
    if (!roles.IsSequence()) rd.fail(roles, "roles must be a list");
    for (const auto& r : roles) f.roles |= roleFromName(rd, r);
  }
  if (m["mass"]) {
    f.mass = rd.number(m["mass"], "mass");
    if (!(f.mass > 0))
      rd.fail(m["mass"], "mass must be positive (kg), got " + m["mass"].as<std::string>());
  } else if (f.hasRole(geometry::kRoleObject)) {
    rd.fail(m, "object '" + f.name + "' needs a 'mass' (kg)");
  }
  const YAML::Node col = m["colour"] ? m["colour"] : m["color"];
  if (col) {
    auto c = rd.numbers(col, "colour [r, g, b] or [r, g, b, a] in [0, 1]", 3, 4);
    f.colour = Eigen::Vector4d(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0);
  }
  if (m["collides"]) f.collides = m["collides"].as<bool>();
  try {
    scene.addFrame(f);
  } catch (const std::invalid_argument& e) {
    rd.fail(m, e.what());
  }
}

}  // namespace

geometry::Scene parseScene(const std::string& text, const std::string& path);

geometry::Scene loadSceneFromString(const std::string& text, const std::string& path) {
  try {
    return parseScene(text, path);
  } catch (const YAML::Exception& e) {
    // Conversions (e.g. `collides: maybe`) throw with the offending node's mark.
    throw InputError(SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
}

geometry::Scene parseScene(const std::string& text, const std::string& path) {
  Reader rd(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw InputError(SourceLocation{path, 1, 1},
                     "a scene file is a mapping with 'robot' and 'frames'");
  rd.allowKeys(root, {"robot", "frames", "excludeCollisions"}, "the scene");
  geometry::Scene scene;
  if (root["robot"]) readRobot(rd, root["robot"], scene);
  if (const YAML::Node frames = root["frames"]) {
    if (!frames.IsSequence()) rd.fail(frames, "'frames' must be a list");
    for (const auto& m : frames) readFrame(rd, m, scene);
  }
  if (const YAML::Node ex = root["excludeCollisions"]) {
    if (!ex.IsSequence()) rd.fail(ex, "'excludeCollisions' must be a list of [frameA, frameB]");
    for (const auto& p : ex) {
      if (!p.IsSequence() || p.size() != 2) rd.fail(p, "each exclusion is a pair [frameA, frameB]");
      const int a = scene.find(rd.text(p[0], "frame"));
      const int b = scene.find(rd.text(p[1], "frame"));
      if (a < 0) rd.fail(p[0], "unknown frame '" + p[0].as<std::string>() + "'");
      if (b < 0) rd.fail(p[1], "unknown frame '" + p[1].as<std::string>() + "'");
      scene.excludeCollision(a, b);
    }
  }
  return scene;
}

geometry::Scene loadScene(const std::string& path) {
  return loadSceneFromString(readFile(path), path);
}

}  // namespace corvid::io
