// `corvid verify TRAJECTORY`: re-checks the physics of a trajectory file from the file alone.
#include <cstdio>
#include <iostream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"
#include "lgp/trajectory.hpp"
#include "lgp/verify.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace corvid;
  std::string file;
  bool quiet = false;
  lgp::VerifyTolerances tol;
  ArgParser args("corvid verify",
                 "Re-checks a trajectory.json written by `corvid solve`: free flight follows "
                 "gravity, stable relations stay rigid, slides stay planar, pushes straight, "
                 "pushes touch from behind, impulse exchanges conserve momentum, gain no energy "
                 "and push along the "
                 "contact normal, an object taken or put down keeps its velocity and "
                 "angular velocity across the switch, no interpenetration, the goal holds at "
                 "the end. Prints the worst residual of each check; exit 0 when all pass, 1 "
                 "otherwise.");
  args.positional("trajectory", &file, "trajectory.json to check");
  args.option("tol-acceleration", &tol.acceleration, "m/s^2: free flight and slides", 0, 1e3);
  args.option("tol-rigid", &tol.rigidPosition, "m: drift of a stable relation per slice", 0, 1);
  args.option("tol-rigid-angle", &tol.rigidAngle, "rad: rotation drift of a stable relation", 0, 3.2);
  args.option("tol-planar", &tol.planar, "m: height change on a support per slice", 0, 1);
  args.option("tol-line", &tol.line, "m: distance of a push from its straight line", 0, 1);
  args.option("tol-momentum", &tol.momentum, "kg m/s: impulse momentum balance", 0, 1e3);
  args.option("tol-restitution", &tol.restitution,
              "m/s: separation after an impulse beyond its closing speed, and the struck "
              "object's velocity change off the contact normal",
              0, 1e3);
  args.option("tol-push-angle", &tol.pushAngle,
              "rad: angle of a push's contact normal from the backward push direction", 0, 3.2);
  args.option("tol-switch", &tol.switchVelocity,
              "m/s: velocity change of an object across a switch between stable relations "
              "(grasp, handover, place)",
              0, 1e3);
  args.option("tol-switch-angular", &tol.switchAngularVelocity,
              "rad/s: angular velocity change of an object across such a switch", 0, 1e3);
  args.option("tol-penetration", &tol.penetration, "m: deepest interpenetration", 0, 1);
  args.option("tol-goal", &tol.goal, "m: gap and margin of an `on` goal", 0, 1);
  args.flag("quiet", &quiet, "print only failing checks");
  if (!args.parse(argc, argv)) return 0;

  lgp::Trajectory t = lgp::parseTrajectory(readFile(file), file);
  if (!t.times.empty())
    throw InputError(SourceLocation{file, 0, 0},
                     "a keyframe path (it has \"times\": a P1 or P2 bound written by --bound-paths); "
                     "verify checks evenly sliced paths such as solution-K/trajectory.json");
  auto checks = lgp::verifyTrajectory(t, tol);
  bool ok = true;
  for (const auto& c : checks) {
    ok = ok && c.ok();
    if (quiet && c.ok()) continue;
    char line[512];
    std::snprintf(line, sizeof line, "%-28s %-4s worst %-11.4g %-9s (tolerance %g, %d checked)%s%s\n",
                  c.name.c_str(), c.ok() ? "ok" : "FAIL", c.worst, c.unit.c_str(), c.tolerance,
                  c.count, c.where.empty() ? "" : "  ", c.where.c_str());
    std::cout << line;
  }
  std::cout << (ok ? "trajectory valid\n" : "trajectory INVALID\n");
  return toInt(ok ? ExitCode::kSuccess : ExitCode::kPlanInvalid);
}

}  // namespace

CORVID_COMMAND(verify, "re-check the physics of a solved trajectory", run);
