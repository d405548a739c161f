// `corvid plan DOMAIN PROBLEM`: grounds a PDDL task and solves it with a built-in planner
// (or any registered planner family), writing the plan in the IPC format.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "common/exit_codes.hpp"
#include "planners/builtin_planner.hpp"
#include "planners/plan_text.hpp"
#include "planners/planner_catalogue.hpp"
#include "planners/task_planner.hpp"

#if __has_include("translators/load.hpp")
#include "translators/load.hpp"
#define CORVID_HAVE_PDDL 1
#endif

namespace {

using namespace corvid;
using namespace corvid::planners;

ExitCode exitCodeOf(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved: return ExitCode::kSuccess;
    case PlanStatus::kUnsolvable: return ExitCode::kUnsolvable;
    case PlanStatus::kIncomplete: return ExitCode::kNoPlanIncomplete;
    case PlanStatus::kTimeout: return ExitCode::kTimeout;
    case PlanStatus::kOutOfMemory: return ExitCode::kOutOfMemory;
    case PlanStatus::kError: return ExitCode::kInternalError;
  }
  return ExitCode::kInternalError;
}

std::vector<std::string> searchNames() {
  std::vector<std::string> n;
  for (const auto& d : searchDeclarations()) n.push_back(d.name);
  return n;
}

/// The planner spec the options ask for.
std::string chooseSpec(const ArgParser& args, const std::string& planner, const std::string& search,
                       const std::string& heuristic, bool anytime) {
  std::string spec;
  if (args.given("planner")) {
    if (args.given("search") || args.given("heuristic"))
      throw UsageError("--planner gives the whole configuration; do not combine it with "
                       "--search or --heuristic");
    spec = planner;
  } else if (args.given("search")) {
    if (search == "bfs" && args.given("heuristic"))
      throw UsageError("bfs uses no heuristic; drop --heuristic");
    spec = args.given("heuristic") ? search + "(" + heuristic + ")" : search;
  } else if (args.given("heuristic")) {
    spec = "lazy-gbfs(" + heuristic + ")";
  } else {
    spec = defaultPlannerSpec();
  }
  if (anytime && spec.find(':') == std::string::npos) {
    ComponentConfig c = parseSearchSpec(spec);
    if (c.name != "anytime") {
      if (c.nested.empty()) throw UsageError("--anytime needs a search with a heuristic");
      spec = "anytime(" + c.heuristic("h").canonical() + ")";
    }
  }
  return spec;
}

int run(int argc, char** argv) {
  std::string domain, problem, planner, search = "lazy-gbfs", heuristic = "ff",
                                        planFile = "sas_plan";
  double timeLimit = std::numeric_limits<double>::infinity();
  double memoryLimit = std::numeric_limits<double>::infinity();
  long long maxExpansions = -1;
  int seed = 0;
  bool anytime = false, quiet = false;
  ArgParser args("corvid plan",
                 "Grounds a PDDL task and searches for a plan; writes it in the IPC format "
                 "(one (action args) a line, then '; cost = N (unit cost|general cost)') and "
                 "prints statistics. Without options it runs " +
                     std::string(defaultPlannerSpec()) +
                     ".\nExit codes: 0 solved, 2 usage, 3 input error, 4 unsupported, "
                     "10 unsolvable, 11 no plan (incomplete), 12 timeout or expansion limit, "
                     "13 out of memory, 30 internal error.\n\n" +
                     plannerCatalogueHelp());
  args.positional("DOMAIN", &domain, "PDDL domain file");
  args.positional("PROBLEM", &problem, "PDDL problem file");
  args.option("planner", &planner,
              "full planner spec, e.g. astar(lmcut) or lazy-gbfs(ff,preferred=true) (see below)");
  args.option("search", &search, "search, combined with --heuristic", searchNames());
  args.option("heuristic", &heuristic, "heuristic spec for --search, e.g. ff or hadd(cost=one)");
  args.option("plan-file", &planFile,
              "where the plan goes; anytime runs also write PLAN-FILE.1, .2, ... per improvement");
  args.option("time-limit", &timeLimit, "wall-clock limit of the search in seconds", 0,
              std::numeric_limits<double>::infinity());
  args.option("memory-limit", &memoryLimit, "resident memory limit in MiB", 1,
              std::numeric_limits<double>::infinity());
  args.option("max-expansions", &maxExpansions, "expansion limit, -1 for none", -1,
              std::numeric_limits<long long>::max());
  args.option("seed", &seed, "seed of randomised tie-breaking (lazy-gbfs randomize=true)", 0,
              std::numeric_limits<int>::max());
  args.flag("anytime", &anytime,
            "keep improving the plan cost until the limit (anytime(H) with the chosen heuristic)");
  args.flag("quiet", &quiet, "print only the final statistics");
  if (!args.parse(argc, argv)) return 0;

  const std::string spec = chooseSpec(args, planner, search, heuristic, anytime);
  auto taskPlanner = makePlanner(spec, static_cast<unsigned>(seed));

#ifdef CORVID_HAVE_PDDL
  auto t0 = std::chrono::steady_clock::now();
  task::GroundTask task = translators::loadTask(domain, problem);
  double translateSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
#else
  (void)domain;
  throw InputError(SourceLocation{problem, 0, 0},
                   "this corvid was built without the PDDL front end", ExitCode::kUnsupported);
  task::GroundTask task;
  double translateSeconds = 0;
#endif
  if (!quiet)
    std::cout << "task: " << task.numFacts() << " facts, " << task.numOperators()
              << " operators, " << task.axioms.size() << " axioms"
              << (task.hasActionCosts ? ", action costs" : ", unit costs") << "\n"
              << "planner: " << taskPlanner->name() << "\n";

  Limits limits;
  limits.timeSeconds = timeLimit;
  limits.memoryMiB = memoryLimit;
  limits.maxExpansions = maxExpansions;
  if (std::isfinite(timeLimit)) limits.timeSeconds = std::max(0.0, timeLimit - translateSeconds);

  PlanningInput input;
  input.task = &task;
  input.domainFile = domain;
  input.problemFile = problem;
  const bool numbered = taskPlanner->name().rfind("anytime", 0) == 0;
  int planCount = 0;
  input.onPlan = [&](const Plan& p) {
    ++planCount;
    // The plan file always holds the best plan so far, so a run killed from outside
    // (e.g. by a competition's memory limit) still leaves its best answer behind.
    if (numbered) {
      writeFileAtomic(planFile + "." + std::to_string(planCount), planText(task, p));
      writeFileAtomic(planFile, planText(task, p));
    }
    if (!quiet)
      std::cout << "plan " << planCount << ": length " << p.steps.size() << ", cost "
                << formatPlanCost(p.cost) << ", after " << std::fixed << std::setprecision(3)
                << p.foundAfterSeconds << " s" << std::defaultfloat << std::endl;
  };
  PlanResult r = taskPlanner->solve(input, limits);
  if (const Plan* best = r.best()) writeFileAtomic(planFile, planText(task, *best));

  const auto& st = r.stats;
  std::ostringstream out;
  out << std::fixed << std::setprecision(3);
  out << "status: " << planStatusName(r.status) << "\n";
  if (const Plan* best = r.best())
    out << "plan length: " << best->steps.size() << "\nplan cost: " << formatPlanCost(best->cost)
        << "\nplans found: " << r.plans.size() << "\nplan file: " << planFile << "\n";
  out << "expanded: " << st.expanded << "\ngenerated: " << st.generated
      << "\nevaluated: " << st.evaluated << "\nreopened: " << st.reopened
      << "\ntranslate time: " << translateSeconds << " s\nsearch time: " << st.seconds
      << " s\nsearch cpu time: " << st.cpuSeconds << " s\nexpansions per second: "
      << std::setprecision(0) << (st.seconds > 0 ? double(st.expanded) / st.seconds : 0.0)
      << "\nexpansions per cpu second: "
      << (st.cpuSeconds > 0 ? double(st.expanded) / st.cpuSeconds : 0.0)
      << std::setprecision(1) << "\npeak memory: " << st.peakMemoryMiB << " MiB\n";
  std::cout << out.str();
  if (r.status != PlanStatus::kSolved && !r.message.empty())
    std::cerr << "corvid plan: " << planStatusName(r.status) << ": " << r.message << "\n";
  else if (!quiet && !r.message.empty())
    std::cout << "note: " << r.message << "\n";
  return toInt(exitCodeOf(r.status));
}

}  // namespace

CORVID_COMMAND(plan, "solve a PDDL task with a built-in (or external) task planner", run);
