// `corvid scene check SCENE`: loads a scene and prints its frames, degrees of freedom, joint
// limits and the pairs in contact or penetration at the initial configuration.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "cli/command.hpp"
#include "collision/pair_distances.hpp"
#include "common/args.hpp"
#include "common/exit_codes.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"

namespace {

using namespace corvid;

std::string roles(unsigned r) {
  std::string s;
  for (unsigned bit = 1; bit <= geometry::kRoleRobot; bit <<= 1)
    if (r & bit) {
      if (!s.empty()) s += ",";
      s += geometry::roleName(static_cast<geometry::Role>(bit));
    }
  return s.empty() ? "-" : s;
}

std::string shapeText(const geometry::Shape& s) {
  if (!s.hasGeometry()) return "-";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s [%.3f %.3f %.3f] r=%.3f", geometry::shapeTypeName(s.type),
                s.size.x(), s.size.y(), s.size.z(), s.radius);
  return buf;
}

std::string limit(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

int check(const std::string& path, double contact, bool robotFrames) {
  geometry::Scene sc = io::loadScene(path);
  geometry::SceneState st(sc);
  std::cout << "scene " << path << ": " << sc.numFrames() << " frames, " << sc.numQ()
            << " degrees of freedom\n\nframes (world position at the initial configuration):\n";
  for (int f = 0; f < sc.numFrames(); ++f) {
    const auto& fr = sc.frame(f);
    if (!robotFrames && fr.hasRole(geometry::kRoleRobot) && !fr.hasRole(geometry::kRoleGripper) &&
        fr.joint.type == geometry::JointType::kFixed && !fr.shape.hasGeometry())
      continue;
    const auto p = st.pose(f).pos;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "  %3d %-26s parent %-22s %-9s pos (%7.3f %7.3f %7.3f) %-40s mass %.3g  %s\n", f,
                  fr.name.c_str(), fr.parent < 0 ? "world" : sc.frame(fr.parent).name.c_str(),
                  geometry::jointTypeName(fr.joint.type), p.x(), p.y(), p.z(),
                  shapeText(fr.shape).c_str(), fr.mass, roles(fr.roles).c_str());
    std::cout << buf;
  }
  std::cout << "\ndegrees of freedom:\n";
  const auto names = sc.qNames();
  const Eigen::VectorXd lo = sc.qLower(), hi = sc.qUpper();
  for (int i = 0; i < sc.numQ(); ++i) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "  q[%2d] %-22s %8.4f  limits [%s, %s]\n", i,
                  names[static_cast<size_t>(i)].c_str(), sc.q0()(i), limit(lo(i)).c_str(),
                  limit(hi(i)).c_str());
    std::cout << buf;
  }
  auto pairs = collision::pairsWithin(st, contact);
  std::cout << "\npairs in contact (signed distance <= " << contact
            << " m) or penetration: " << pairs.size() << "\n";
  for (const auto& p : pairs) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %-26s %-26s %+.5f m  %s\n", sc.frame(p.a).name.c_str(),
                  sc.frame(p.b).name.c_str(), p.result.distance,
                  p.result.distance < -contact ? "PENETRATION" : "contact");
    std::cout << buf;
  }
  return toInt(ExitCode::kSuccess);
}

int run(int argc, char** argv) {
  std::string action, path;
  double contact = 1e-3;
  bool all = false;
  ArgParser args("corvid scene",
                 "Inspect scene files (YAML with a URDF robot; see docs/geometry.md).");
  args.positional("ACTION", &action, "what to do: check");
  args.positional("SCENE", &path, "the scene file");
  args.option("contact", &contact, "pairs closer than this (m) count as in contact", 0.0, 1.0);
  args.flag("all-frames", &all, "also list the robot's bare link frames");
  if (!args.parse(argc, argv, 1)) return 0;
  if (action != "check") throw UsageError("unknown action '" + action + "' (expected: check)");
  return check(path, contact, all);
}

}  // namespace

CORVID_COMMAND(scene, "scene check SCENE: frames, degrees of freedom, limits, contacts", run);
