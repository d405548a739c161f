// `corvid solve`: LGP on a physical PDDL task and a scene, with multi-bound tree search or with
// skeletons proposed by a task planner (built-in or external) and evaluated by the bounds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"
#include "lgp/fixed_skeleton.hpp"
#include "lgp/lgp_task.hpp"
#include "lgp/mbts.hpp"
#include "lgp/results.hpp"
#include "lgp/trajectory.hpp"
#ifdef CORVID_LGP_HAVE_STREAMS
#include "lgp/stream_search.hpp"
#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/skeleton_stream.hpp"
#endif
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#ifdef CORVID_LGP_HAVE_PATHOPT
#include "io/scene_loader.hpp"
#include "lgp/pathopt_evaluator.hpp"
#include "pathopt/path_options.hpp"
#endif

namespace {

namespace fs = std::filesystem;

/// "20:1,40:0.3,60:0.1" (the form --p3-violation-schedule reads), "none" when empty.
std::string scheduleText(const std::vector<std::pair<int, double>>& schedule) {
  std::string out;
  for (const auto& [iteration, violation] : schedule) {
    char entry[48];
    std::snprintf(entry, sizeof entry, "%s%d:%g", out.empty() ? "" : ",", iteration, violation);
    out += entry;
  }
  return out.empty() ? "none" : out;
}

/// The schedule of --p3-violation-schedule: "none" or ITERATION:VIOLATION entries.
std::vector<std::pair<int, double>> parseSchedule(const std::string& text) {
  std::vector<std::pair<int, double>> schedule;
  if (text == "none") return schedule;
  auto bad = [&] {
    return corvid::UsageError("--p3-violation-schedule: expected 'none' or entries "
                              "ITERATION:VIOLATION (an integer >= 0, a number >= 0) separated by "
                              "commas, got '" + text + "'");
  };
  if (text.empty() || text.back() == ',') throw bad();
  std::istringstream in(text);
  std::string entry;
  while (std::getline(in, entry, ',')) {
    const std::size_t colon = entry.find(':');
    if (colon == std::string::npos) throw bad();
    std::size_t used = 0;
    int iteration = -1;
    double violation = -1;
    try {
      iteration = std::stoi(entry.substr(0, colon), &used);
      if (used != colon) throw bad();
      violation = std::stod(entry.substr(colon + 1), &used);
      if (used != entry.size() - colon - 1) throw bad();
    } catch (const std::logic_error&) {  // stoi/stod: no number, or out of range
      throw bad();
    }
    if (iteration < 0 || !(violation >= 0)) throw bad();
    schedule.emplace_back(iteration, violation);
  }
  return schedule;
}

#ifdef CORVID_LGP_HAVE_STREAMS
/// Reports how a skeleton stream ended when the planner is the reason; returns the exit code
/// to use when there is no solution, or -1 when the search's own status decides.
int streamExitCode(const corvid::lgp::StreamSearchResult& r, const std::string& planner) {
  using corvid::ExitCode;
  using corvid::planners::PlanStatus;
  if (r.plannerCalls.empty()) return -1;
  const corvid::lgp::PlannerCall& last = r.plannerCalls.back();
  if (r.plannerFailed) {
    std::fprintf(stderr, "corvid solve: the task planner %s failed on call %d (%s): %s\n",
                 planner.c_str(), last.index, last.status.c_str(), last.message.c_str());
    if (r.lastStatus == PlanStatus::kOutOfMemory) return toInt(ExitCode::kOutOfMemory);
    return toInt(planner.rfind("external:", 0) == 0 ? ExitCode::kExternalFailure
                                                    : ExitCode::kInternalError);
  }
  if (r.lastStatus == PlanStatus::kUnsolvable && r.plannerCalls.size() == 1) {
    std::fprintf(stderr, "corvid solve: the task planner %s proved the symbolic task unsolvable\n",
                 planner.c_str());
    return toInt(ExitCode::kUnsolvable);
  }
  return -1;
}
#endif

int run(int argc, char** argv) {
  using namespace corvid;
  std::string first, second, scenePath, outDir, planner = "mbts", parallel = "processes";
  std::string skeletonText;
  std::string domainsDir = std::string(CORVID_SOURCE_DIR) + "/domains";
  double timeLimit = 60, phaseDuration = 0.5;
  double levelLimit[3] = {2, 5, 20};
  int solutions = 12, threads = 0, stepsPerPhase = 20, maxDepth = 6, lookahead = 1;
  int coarsePath = pathopt::PathOptions().coarsePathSlices;
  int finerPath = pathopt::PathOptions().finerPathSlices;
  double finerViolation = pathopt::PathOptions().finerPathViolation;
  int restIterations = pathopt::PathOptions().restStartsIterations;
  double throwSwing = pathopt::PathOptions().throwSwingWeight;
  int progressIterations = pathopt::PathOptions().solver.progressIterations;
  int keptPatience = pathopt::PathOptions().solver.keptPatience;
#ifdef CORVID_LGP_HAVE_PATHOPT
  int poseRestarts = pathopt::PathOptions{}.restarts;
#else
  int poseRestarts = 0;
#endif
  long long seed = 1;
  bool quiet = false, boundPaths = false, noCollisions = false, noGeneralise = false, omplInit = false,
       noSwept = false;
  bool noGoalDistance = false, noExpandAll = false, onePassP2 = false;
  double p1Share = lgp::SearchOptions{}.p1Share;
  bool noLongCycleDamping = false, smoothPath = false, linearSwitchRule = false,
       noKeepFeasible = false, slideSpin = false;
  std::string hitWindUp = "both";
  double pushCone = pathopt::PathOptions().pushNormalCone;
  std::string curvature = "exact", traceLevelsText;
  std::string p3ScheduleText = scheduleText(pathopt::PathOptions().pathViolationSchedule);
  int p3ProgressIterations = pathopt::PathOptions().pathProgressIterations;
  ArgParser args("corvid solve",
                 "Finds physically consistent manipulation plans by Logic-Geometric "
                 "Programming: `corvid solve DOMAIN PROBLEM --scene SCENE` or `corvid solve "
                 "PROBLEM_DIR` for a folder with problem.pddl and scene.yaml (and optionally "
                 "domain.pddl; otherwise domains/physical.pddl). Writes DIR/summary.json and "
                 "DIR/solution-k/{plan.txt,trajectory.json} as solutions are found.");
  args.positional("domain-or-dir", &first, "domain PDDL file, or a problem folder");
  args.positional("problem", &second, "problem PDDL file (with a domain file)", false);
  args.option("scene", &scenePath, "scene YAML (default: PROBLEM_DIR/scene.yaml)");
  args.option("time-limit", &timeLimit, "wall seconds for the whole search", 0, 1e6);
  args.option("solutions", &solutions, "stop after this many solutions", 1, 1000000);
  args.option("out", &outDir, "result folder (default: results/<problem folder or name>)");
  args.option("seed", &seed, "random seed of the bound solves", 0, 4294967295LL);
  args.option("threads", &threads, "parallel bound solves (0 = all cores)", 0, 1024);
  args.option("steps-per-phase", &stepsPerPhase, "P3 slices per action phase", 2, 1000);
  args.option("phase-duration", &phaseDuration, "seconds per action phase", 0.01, 100);
  args.option("coarse-path", &coarsePath,
              "P3 first solved with this many slices per phase, the full path started from it "
              "when feasible (0 = off; docs/pathopt.md)",
              0, 1000);
  args.option("finer-path", &finerPath,
              "a P3 that ends infeasible below --finer-path-violation is solved once more from "
              "its P2 at this many slices per phase (0 = never; docs/pathopt.md)",
              0, 1000);
  args.option("finer-path-violation", &finerViolation,
              "total constraint violation below which a failed P3 gets the --finer-path solve",
              0, 1e9);
  args.option("rest-starts-iterations", &restIterations,
              "the second P2 pass of a node (its contact sides and restarts after the first "
              "failed) makes no further start after this many solver iterations (0 = no cap; "
              "docs/lgp.md)",
              0, 1000000);
  args.option("throw-swing", &throwSwing,
              "P2 weight of the throw-swing cost: a throw's release keyframe half its velocity "
              "times the phase ahead of the phase's start (0 = off; docs/pathopt.md)",
              0, 1e9);
  args.option("p1-time-limit", &levelLimit[0], "CPU seconds per P1 solve (of its thread)", 0.01, 1e5);
  args.option("p2-time-limit", &levelLimit[1], "CPU seconds per P2 solve (of its thread)", 0.01, 1e5);
  args.option("p3-time-limit", &levelLimit[2], "CPU seconds per P3 solve (of its thread; it starts from its node's P2)", 0.01,
              1e5);
  args.option("progress-iterations", &progressIterations,
              "a P1 or P2 solve gives up when its constraint violation has not halved over "
              "this many iterations (optim::SolverOptions::progressIterations; 0 = never; P3 "
              "has its own, --p3-progress-iterations)",
              0, 100000);
  args.option("p3-progress-iterations", &p3ProgressIterations,
              "the no-progress stop of P3 solves (-1: as --progress-iterations; 0 = never)", -1,
              100000);
  args.option("p3-violation-schedule", &p3ScheduleText,
              "a P3 solve gives up when, from iteration I on, its smallest constraint violation "
              "so far is above V: 'I:V,I:V,...' or 'none' (optim::SolverOptions::"
              "violationSchedule, docs/pathopt.md)");
  args.option("trace-levels", &traceLevelsText,
              "record every solver iteration (constraint violation, objective) of the bound "
              "solves of these levels in summary.json, e.g. 3 or 1,2,3 (evaluations[].traces)");
  args.option("max-depth", &maxDepth, "longest skeleton searched", 1, 50);
  args.option("p1-restarts", &poseRestarts,
              "perturbed restarts of an infeasible P1 solve (P2 keeps the path options' "
              "restarts)",
              0, 100);
  args.option("planner", &planner,
              "where skeletons come from: mbts (multi-bound tree search), external:NAME or "
              "'external:CMD {domain} {problem} {plan}' (an IPC planner, see docs/external.md), "
              "or a built-in classical planner spec such as 'astar(lmcut)' (a skeleton stream "
              "with infeasible prefixes forbidden)");
  args.option("lookahead", &lookahead,
              "with a task planner: planner calls per round; the round's skeletons are "
              "evaluated together, P2/P3 in parallel batches ordered by bound cost",
              1, 1000);
  args.option("parallel", &parallel,
              "how bound solves run in parallel: child processes, or threads (Ipopt's MUMPS "
              "is not thread-safe: its solves then take turns)",
              {"processes", "threads"});
  args.option("domains-dir", &domainsDir, "where domains/physical.pddl lives (short form)");
  args.option("skeleton", &skeletonText,
              "evaluate this skeleton at P1-P3 instead of searching, e.g. \"(grasp gripperR "
              "stick) (push stickTip redBall table) (grasp gripperL redBall)\"");
  args.flag("bound-paths", &boundPaths,
            "with --skeleton: also write the path of every level solved, feasible or not, "
            "to DIR/P1.json, DIR/P2.json, DIR/P3.json (trajectory format; P1 and P2 are their "
            "keyframes, with \"times\"): what to look at when a skeleton fails");
  args.flag("no-collisions", &noCollisions, "no collision avoidance (as the original)");
  args.flag("no-swept-collisions", &noSwept,
            "P2 checks collisions at its keyframes only, not along the slides and flights between "
            "them (PathOptions::sweptCollisions off; docs/pathopt.md)");
  args.flag("ompl-init", &omplInit,
            "start P3 from robot motions made collision-free with OMPL RRTConnect "
            "between the P2 keyframes (docs/pathopt.md)");
  args.option("curvature", &curvature,
              "constraint curvature in the bounds' Hessian: finite differences of J^T lambda "
              "everywhere, or exact second derivatives where the feature has them "
              "(docs/pathopt.md)",
              {"differences", "exact"});
  args.flag("no-long-cycle-damping", &noLongCycleDamping,
            "damp two-step cycles only, not longer ones (optim::SolverOptions::"
            "longCycleDamping, on by default)");
  args.flag("linear-switch-rule", &linearSwitchRule,
            "P3's switch rule on the linear velocity only: a grasped or placed object may "
            "start or stop turning at its switch slice (PathOptions::angularSwitchRule off; "
            "the model until session 12, and its solutions are verified against it; "
            "docs/pathopt.md)");
  args.option("push-cone", &pushCone,
              "radians: largest angle of a push's contact normal from the backward push "
              "direction (PathOptions::pushNormalCone; pi/2 = the model until session 12, "
              "which admits a pusher on the object's top); solutions are verified against it",
              0, M_PI / 2);
  args.flag("no-keep-feasible", &noKeepFeasible,
            "a bound solve returns where Ipopt ended even when it passed a feasible iterate "
            "and left it (PathOptions::keepFeasibleIterate off; docs/pathopt.md)");
  args.option("kept-patience", &keptPatience,
              "a bound solve that has a feasible iterate ends with it once this many "
              "iterations brought no better one (optim::SolverOptions::keptPatience; 0 = "
              "never: the solve runs on to its other stops; docs/pathopt.md)",
              0, 100000);
  args.option("hit-wind-up", &hitWindUp,
              "P3's start of a hit by a held striker: its contact point swung into the hit "
              "(contact), its frame's origin (origin), contact and then origin when the first "
              "P3 fails (both), or the joint-space line between P2's still keyframes (off) "
              "(PathOptions::hitWindUp, hitWindUpAtOrigin, hitWindUpRetry; docs/pathopt.md)",
              {"both", "contact", "origin", "off"});
  args.flag("slide-spin", &slideSpin,
            "struck objects slide as rigid bodies that spin: P3 changes their spin by the "
            "impulse's moment about the centre of mass (PathOptions::slideSpin; off: slides "
            "translate without turning; docs/pathopt.md)");
  args.flag("smooth-path", &smoothPath,
            "P3 with corner rows for box and capsule pairs, the rest term and the warm-start "
            "bound push (PathOptions::collisionVertexRows, pathToRest, pathBoundPush; "
            "docs/pathopt.md)");
  args.flag("no-generalise", &noGeneralise, "do not generalise P1 infeasibility to siblings");
  args.flag("no-goal-distance", &noGoalDistance,
            "order the queues by cost so far only (no symbolic cost to go, no depth pruning)");
  args.flag("no-expand-all", &noExpandAll,
            "expand nodes best first only until a P1 batch is full (not all at once)");
  args.flag("one-pass-p2", &onePassP2,
            "make all starts of a P2 at once (not every node's first starts before the others)");
  args.option("p1-share", &p1Share,
              "a slot beyond --threads for P1 jobs while P2/P3 chains fill the others, used "
              "while P1 has had less than this share of the bound seconds (0: none)",
              0.0, 1.0);
  args.flag("quiet", &quiet, "no progress on stderr");
  if (!args.parse(argc, argv)) return 0;

  std::string domainPath, problemPath, name;
  if (second.empty()) {
    if (!fs::is_directory(first))
      throw UsageError("'" + first + "' is not a folder; give DOMAIN PROBLEM --scene SCENE or "
                       "a problem folder");
    problemPath = (fs::path(first) / "problem.pddl").string();
    domainPath = fs::exists(fs::path(first) / "domain.pddl")
                     ? (fs::path(first) / "domain.pddl").string()
                     : (fs::path(domainsDir) / "physical.pddl").string();
    if (scenePath.empty()) scenePath = (fs::path(first) / "scene.yaml").string();
    fs::path p = fs::absolute(first).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    name = p.parent_path().filename().string() + "-" + p.filename().string();
  } else {
    domainPath = first;
    problemPath = second;
    if (scenePath.empty()) throw UsageError("--scene SCENE is required with DOMAIN PROBLEM");
    name = fs::path(problemPath).stem().string();
  }
  if (planner == "mbts" && args.given("lookahead"))
    throw UsageError("--lookahead applies to skeletons from a task planner (--planner "
                     "external:... or a classical planner spec), not to mbts");
  if (boundPaths && skeletonText.empty())
    throw UsageError("--bound-paths writes the bounds of a --skeleton evaluation; give --skeleton");
  if (planner != "mbts" && !skeletonText.empty())
    throw UsageError("--skeleton evaluates one given skeleton; do not combine it with --planner");
  if (outDir.empty()) outDir = (fs::path("results") / name).string();
  const std::vector<std::pair<int, double>> p3Schedule = parseSchedule(p3ScheduleText);
  unsigned traceLevels = 0;
  if (args.given("trace-levels")) {
    std::size_t at = 0;
    do {
      const std::size_t comma = traceLevelsText.find(',', at);
      const std::string level = traceLevelsText.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      if (level != "1" && level != "2" && level != "3")
        throw UsageError("--trace-levels: expected bound levels 1, 2 or 3 separated by commas, got '" +
                         traceLevelsText + "'");
      traceLevels |= 1u << (level[0] - '1');
      at = comma == std::string::npos ? std::string::npos : comma + 1;
    } while (at != std::string::npos);
  }

#ifdef CORVID_LGP_HAVE_STREAMS
  std::unique_ptr<planners::TaskPlanner> taskPlanner;
  if (planner != "mbts") {
    external::registerExternalPlanners();
    taskPlanner = planners::makePlanner(planner, static_cast<unsigned>(seed));
  }
#else
  if (planner != "mbts")
    throw UsageError("this build has no task-planner adapter (planners/ipc): only --planner mbts");
#endif

  pddl::Domain domain = pddl::parseDomainFile(domainPath);
  pddl::Problem problem = pddl::parseProblemFile(problemPath, domain);
  task::GroundTask ground = translators::groundTask(domain, problem);

#ifdef CORVID_LGP_HAVE_PATHOPT
  geometry::Scene scene = io::loadScene(scenePath);
  lgp::TranslateOptions to;
  for (const auto& f : scene.frames()) {
    to.sceneFrames.push_back(f.name);
    if (f.hasRole(geometry::kRoleGripper)) to.robotFrames.push_back(f.name);
  }
  lgp::LgpTask lgpTask = lgp::translateLgpTask(domain, problem, ground, to);

  pathopt::PathOptions po;
  po.slicesPerPhase = stepsPerPhase;
  po.coarsePathSlices = coarsePath;
  po.finerPathSlices = finerPath;
  po.finerPathViolation = finerViolation;
  po.restStartsIterations = restIterations;
  po.throwSwingWeight = throwSwing;
  po.phaseDuration = phaseDuration;
  po.timeLimit = std::max({levelLimit[0], levelLimit[1], levelLimit[2]});
  po.collisionAvoidance = !noCollisions;
  po.sweptCollisions = !noSwept;
  po.omplInit = omplInit;
  po.analyticCurvature = curvature == "exact";
  po.solver.longCycleDamping = !noLongCycleDamping;
  po.angularSwitchRule = !linearSwitchRule;
  po.pushNormalCone = pushCone;
  po.keepFeasibleIterate = !noKeepFeasible;
  po.slideSpin = slideSpin;
  po.solver.keptPatience = keptPatience;
  po.hitWindUp = hitWindUp != "off";
  po.hitWindUpAtOrigin = hitWindUp == "origin";
  po.hitWindUpRetry = hitWindUp == "both";
  po.solver.progressIterations = progressIterations;
  po.pathProgressIterations = p3ProgressIterations;
  po.pathViolationSchedule = p3Schedule;
  if (smoothPath) {
    po.collisionVertexRows = true;
    po.pathToRest = true;
    po.pathBoundPush = 1e-4;
  }
  po.seed = static_cast<unsigned>(seed);
  std::string bad = po.validate();
  if (!bad.empty()) throw UsageError(bad);
  lgp::PathoptEvaluator evaluator(scene, lgpTask, po, poseRestarts, traceLevels, boundPaths);

  lgp::SearchOptions so;
  so.timeLimit = timeLimit;
  so.solutions = solutions;
  so.seed = static_cast<std::uint64_t>(seed);
  so.threads = threads;
  for (int k = 0; k < 3; ++k) so.levelTimeLimit[k] = levelLimit[k];
  so.processes = parallel == "processes";
  so.maxDepth = maxDepth;
  so.generalise = !noGeneralise;
  so.goalDistance = !noGoalDistance;
  so.expandAll = !noExpandAll;
  so.twoPassP2 = !onePassP2;
  so.p1Share = p1Share;
  so.progress = quiet ? nullptr : &std::cerr;

  lgp::SummaryInfo info;
  info.domainFile = domainPath;
  info.problemFile = problemPath;
  info.sceneFile = scenePath;
  info.settings = args.settings();
  info.goal = lgpTask.goalText;
  fs::create_directories(outDir);
  auto onSolution = [&](const lgp::SearchResult& r, int k) {
    lgp::writeSolution(outDir, r, k);
    lgp::writeSummary(outDir, r, info, false);
    if (!quiet) {
      const auto& s = r.solutions[k];
      char cpu[48] = "";
      if (s.cpuTime >= 0) std::snprintf(cpu, sizeof cpu, " (%.2f s CPU)", s.cpuTime);
      std::fprintf(stderr, "solution %d at %.2fs%s: cost %.4g  %s\n", k + 1, s.time, cpu, s.cost,
                   lgp::skeletonText(s.skeleton).c_str());
    }
  };
  lgp::SearchResult result;
  int plannerExit = -1;
  std::vector<lgp::PlannerCall> plannerCalls;
  if (!skeletonText.empty()) {
    auto ops = lgp::parseSkeleton(lgpTask, skeletonText);
    bool goal = false;
    std::vector<lgp::BoundOutcome> outcomes;
    result = lgp::evaluateSkeleton(lgpTask, evaluator, ops, so.seed, timeLimit, &goal, &outcomes);
    for (std::size_t k = 0; k < outcomes.size(); ++k)
      if (boundPaths && outcomes[k].trajectory)
        writeFileAtomic((fs::path(outDir) / ("P" + std::to_string(k + 1) + ".json")).string(),
                        lgp::trajectoryToJson(*outcomes[k].trajectory));
    if (!goal) std::fprintf(stderr, "note: the skeleton does not reach the goal symbolically\n");
    for (const auto& rec : result.records) {
      std::fprintf(stderr, "P%d %s cost %.4g violation %.3g/%.3g, %d iterations, %.3f s (%s)\n",
                   rec.level, rec.feasible ? "feasible" : "INFEASIBLE", rec.cost,
                   rec.eqViolation, rec.ineqViolation, rec.iterations, rec.seconds,
                   rec.status.c_str());
      // Every start the bound made: which contact side or restart got where.
      if (rec.attempts.size() > 1)
        for (const auto& line : rec.attempts) std::fprintf(stderr, "    %s\n", line.c_str());
    }
    if (!result.solutions.empty()) onSolution(result, 0);
  } else if (planner == "mbts") {
    result = lgp::solveMbts(lgpTask, evaluator, so, onSolution);
  } else {
#ifdef CORVID_LGP_HAVE_STREAMS
    external::SkeletonStream stream(lgpTask.symbolic, std::move(taskPlanner));
    auto onStreamSolution = [&](const lgp::StreamSearchResult& r, int k) {
      info.plannerCalls = &r.plannerCalls;
      onSolution(r.search, k);
      info.plannerCalls = nullptr;
    };
    lgp::StreamSearchResult sr =
        lgp::solveSkeletonStream(lgpTask, evaluator, stream, so, onStreamSolution,
                                 lgp::StreamOptions{lookahead});
    plannerExit = streamExitCode(sr, planner);
    result = std::move(sr.search);
    plannerCalls = std::move(sr.plannerCalls);
    info.plannerCalls = &plannerCalls;
#endif
  }
  lgp::writeSummary(outDir, result, info, true);

  std::printf("status %s, %zu solution(s), %lld nodes, bounds P1 %lld P2 %lld P3 %lld, %.2f s",
              lgp::searchStatusName(result.status), result.solutions.size(), result.stats.nodes,
              result.stats.bounds[0], result.stats.bounds[1], result.stats.bounds[2],
              result.stats.elapsed);
  if (result.stats.cpuSeconds >= 0) std::printf(" (%.2f s CPU)", result.stats.cpuSeconds);
  std::printf("\n");
  for (int k : result.ranking()) {
    const auto& s = result.solutions[k];
    std::printf("  solution-%d  cost %-10.4g found at %6.2fs  %s\n", k + 1, s.cost, s.time,
                lgp::skeletonText(s.skeleton).c_str());
  }
  if (info.plannerCalls) {
    double seconds = 0;
    for (const auto& c : *info.plannerCalls) seconds += c.seconds;
    std::printf("planner %s: %zu call(s), %.2f s\n", planner.c_str(), info.plannerCalls->size(),
                seconds);
  }
  std::printf("results in %s\n", outDir.c_str());
  if (!result.solutions.empty()) return toInt(ExitCode::kSuccess);
  if (plannerExit >= 0) return plannerExit;
  return toInt(result.status == lgp::SearchStatus::kTimeLimit ? ExitCode::kTimeout
                                                              : ExitCode::kNoPlanIncomplete);
#else
  (void)ground;
  std::cerr << "corvid solve: this build has no path optimisation (src/pathopt); cannot "
               "evaluate bounds\n";
  return toInt(ExitCode::kUnsupported);
#endif
}

}  // namespace

CORVID_COMMAND(solve,
               "find physical manipulation plans (LGP: multi-bound tree search or "
               "planner-proposed skeletons)",
               run);
