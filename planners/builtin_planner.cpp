#include "planners/builtin_planner.hpp"

#include <cstdio>
#include <cstring>
#include <ctime>
#include <new>
#include <stdexcept>

#include "planners/heuristics/blind_heuristic.hpp"
#include "planners/heuristics/lmcut_heuristic.hpp"
#include "planners/heuristics/relaxation_heuristic.hpp"
#include "planners/search/search_engine.hpp"

namespace corvid::planners {

double peakMemoryMiB() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::strncmp(line, "VmHWM:", 6) == 0) kib = std::strtod(line + 6, nullptr);
  std::fclose(f);
  return kib / 1024.0;
}

double processCpuSeconds() {
  timespec ts{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return 0;
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::unique_ptr<Heuristic> makeHeuristic(const ComponentConfig& c, const SearchTask& task) {
  auto costType = [&]() {
    const std::string& v = c.value("cost");
    return v == "one" ? CostType::kOne : v == "plusone" ? CostType::kPlusOne : CostType::kNormal;
  };
  using Kind = RelaxationHeuristic::Kind;
  if (c.name == "blind") return std::make_unique<BlindHeuristic>(task);
  if (c.name == "hmax") return std::make_unique<RelaxationHeuristic>(task, Kind::kMax, costType());
  if (c.name == "hadd") return std::make_unique<RelaxationHeuristic>(task, Kind::kAdd, costType());
  if (c.name == "ff") return std::make_unique<RelaxationHeuristic>(task, Kind::kFF, costType());
  if (c.name == "lmcut") return std::make_unique<LmCutHeuristic>(task);
  throw std::logic_error("heuristic without implementation: " + c.name);
}

BuiltinPlanner::BuiltinPlanner(ComponentConfig search, unsigned seed)
    : search_(std::move(search)), seed_(seed) {}

namespace {

void addSettings(const ComponentConfig& c, const std::string& prefix,
                 std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : c.values) out.emplace_back(prefix + k, v);
  for (size_t i = 0; i < c.nested.size(); ++i)
    addSettings(c.nested[i], prefix + c.nestedOption[i] + ".", out);
}

}  // namespace

PlanResult BuiltinPlanner::solve(const PlanningInput& input, const Limits& limits) {
  PlanResult result;
  result.settings.emplace_back("planner", search_.canonical());
  result.settings.emplace_back("search", search_.name);
  addSettings(search_, "search.", result.settings);
  result.settings.emplace_back("seed", std::to_string(seed_));
  Termination termination(limits);
  const double cpuStart = processCpuSeconds();
  auto finish = [&](PlanResult& r) -> PlanResult& {
    r.stats.seconds = termination.elapsedSeconds();
    r.stats.cpuSeconds = processCpuSeconds() - cpuStart;
    r.stats.peakMemoryMiB = peakMemoryMiB();
    return r;
  };
  if (!input.task) {
    result.status = PlanStatus::kError;
    result.message = "built-in planners need a ground task";
    return finish(result);
  }
  const task::GroundTask& gt = *input.task;
  try {
    if (!gt.goalRelaxedReachable) {
      result.status = PlanStatus::kUnsolvable;
      result.message = "the goal is unreachable even in the delete relaxation";
      return finish(result);
    }
    SearchTask task(gt);
    SuccessorGenerator successors(gt);
    SearchContext ctx{task, successors, termination, result.stats};
    std::unique_ptr<Heuristic> h;
    if (search_.name != "bfs") h = makeHeuristic(search_.heuristic("h"), task);

    // Every plan is replayed before it is reported: a wrong plan is worse than none.
    auto check = [&](const std::vector<task::OperatorId>& steps) {
      std::vector<Word> s(task.numWords()), next(task.numWords());
      task.initialState(s.data());
      for (size_t i = 0; i < steps.size(); ++i) {
        if (!task.applicable(s.data(), steps[i]))
          throw std::logic_error("search produced an inapplicable step " +
                                 std::to_string(i + 1) + " " + gt.operators[steps[i]].str());
        task.apply(s.data(), steps[i], next.data());
        s.swap(next);
      }
      if (!task.isGoal(s.data())) throw std::logic_error("search produced a plan missing the goal");
    };
    auto record = [&](const SearchOutcome& o) {
      check(o.plan);
      Plan p;
      p.steps = o.plan;
      for (auto op : o.plan) p.cost += gt.operators[op].cost;
      p.foundAfterSeconds = termination.elapsedSeconds();
      result.plans.push_back(p);
      if (input.onPlan) input.onPlan(result.plans.back());
    };
    SearchOutcome out;
    const std::string& s = search_.name;
    if (s == "bfs") {
      out = breadthFirstSearch(ctx);
    } else if (s == "astar") {
      EagerOptions o;
      out = eagerSearch(ctx, *h, o);
    } else if (s == "wastar") {
      EagerOptions o;
      o.weight = search_.number("w");
      o.preferred = search_.flag("preferred");
      o.boost = static_cast<int>(search_.number("boost"));
      out = eagerSearch(ctx, *h, o);
    } else if (s == "eager-gbfs") {
      EagerOptions o;
      o.greedy = true;
      o.reopenClosed = false;
      o.preferred = search_.flag("preferred");
      o.boost = static_cast<int>(search_.number("boost"));
      out = eagerSearch(ctx, *h, o);
    } else if (s == "lazy-gbfs") {
      LazyOptions o;
      o.preferred = search_.flag("preferred");
      o.boost = static_cast<int>(search_.number("boost"));
      o.preferredFirst = search_.flag("preferred_first");
      o.randomizeSuccessors = search_.flag("randomize");
      o.seed = seed_;
      out = lazySearch(ctx, *h, o);
    } else if (s == "anytime") {
      auto improve = makeHeuristic(search_.heuristic("improve"), task);
      out = anytimeSearch(ctx, *h, *improve, search_.flag("preferred"), record);
    } else {
      throw std::logic_error("search without implementation: " + s);
    }
    if (s != "anytime" && out.status == PlanStatus::kSolved) record(out);
    result.status = result.plans.empty() ? out.status : PlanStatus::kSolved;
    result.message = out.message;
    if (result.status == PlanStatus::kTimeout && result.message.empty())
      result.message = limits.maxExpansions >= 0 &&
                               result.stats.expanded >= limits.maxExpansions
                           ? "expansion limit reached"
                           : "time limit reached";
    if (result.status == PlanStatus::kOutOfMemory && result.message.empty())
      result.message = "memory limit reached";
    if (task.costScale() != 1)
      result.message += std::string(result.message.empty() ? "" : "; ") +
                        "fractional action costs were scaled by 1000 and rounded for search";
  } catch (const std::bad_alloc&) {
    result.status = result.plans.empty() ? PlanStatus::kOutOfMemory : PlanStatus::kSolved;
    result.message = "out of memory";
  } catch (const std::exception& e) {
    result.status = PlanStatus::kError;
    result.message = e.what();
  }
  return finish(result);
}

}  // namespace corvid::planners
