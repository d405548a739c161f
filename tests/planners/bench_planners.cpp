// Google Benchmark of the search core on IPC sample tasks: expansions per second of blind
// A* on gripper (the issue's >= 1M target) and of the main configurations. Not a test.
#include <benchmark/benchmark.h>

#include "ipc_sample.hpp"
#include "planners/task_planner.hpp"

namespace {

using namespace corvid::planners;

void runPlanner(benchmark::State& state, const char* domain, const char* problem,
                const char* spec) {
  auto t = testing::sampleTask(domain, problem);
  const auto& gt = testing::grounded(t);
  long long expanded = 0;
  double seconds = 0;
  for (auto _ : state) {
    auto planner = makePlanner(spec);
    PlanningInput in;
    in.task = &gt;
    PlanResult r = planner->solve(in, {});
    if (r.status != PlanStatus::kSolved) state.SkipWithError("not solved");
    expanded += r.stats.expanded;
    seconds += r.stats.cpuSeconds;
  }
  state.counters["expanded"] = double(expanded) / double(state.iterations());
  state.counters["expansions_per_cpu_second"] = seconds > 0 ? double(expanded) / seconds : 0;
}

}  // namespace

BENCHMARK_CAPTURE(runPlanner, blind_gripper5, "gripper", "prob05.pddl", "astar(blind)")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runPlanner, bfs_gripper5, "gripper", "prob05.pddl", "bfs")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runPlanner, lmcut_gripper4, "gripper", "prob04.pddl", "astar(lmcut)")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runPlanner, lmcut_blocks8, "blocks", "probBLOCKS-8-0.pddl", "astar(lmcut)")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(runPlanner, lazyff_sokoban2, "sokoban-sat08-strips", "p02.pddl",
                  "lazy-gbfs(ff)")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
