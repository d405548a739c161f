// Bound solve times on the two-arm robot: grasp a box with the right gripper, place it on a
// tray (tests/pathopt/scenes/two_arm_grasp_place.yaml). Targets (issue 4): P1 < 5 ms,
// P2 < 30 ms, P3 at 20 slices per phase < 300 ms, P3 growing about linearly with the slices
// per phase (40 over 10 at most 6x). Counters record feasibility, iterations and cost; the
// _LBFGS, _GaussNewton and _Analytic variants compare the Hessian choices (default:
// Gauss-Newton plus the constraint curvature by differences; _Analytic takes it exactly
// where the feature has an exact form; _GaussNewton leaves it out, which is the fallback;
// _Long and _AnalyticLong add the long-cycle damping of optim::SolverOptions),
// _Ompl starts P3 from the OMPL initialisation, _Undamped switches the two-cycle damping off,
// _Smooth turns on the smooth P3 options (corner rows, the rest term, the warm-start bound
// push; off by default because they lose puzzle solutions, docs/pathopt.md).

#include <benchmark/benchmark.h>

#include <string>

#include "io/scene_loader.hpp"
#include "pathopt/bound.hpp"

namespace {

using corvid::pathopt::BoundLevel;
using corvid::pathopt::BoundResult;
using corvid::pathopt::PathOptions;
using corvid::pathopt::Predicate;
using corvid::pathopt::Skeleton;

const corvid::geometry::Scene& scene() {
  static const corvid::geometry::Scene s = corvid::io::loadScene(
      std::string(CORVID_SOURCE_DIR) + "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  return s;
}

Skeleton graspPlace() {
  Skeleton sk;
  sk.steps.push_back({"grasp", {"gripperR", "box"},
                      {{Predicate::kInside, {"gripperR", "box"}, false},
                       {Predicate::kStaFree, {"gripperR", "box"}, true}}});
  sk.steps.push_back({"place", {"gripperR", "box", "tray"},
                      {{Predicate::kAbove, {"box", "tray"}, false},
                       {Predicate::kStaOn, {"tray", "box"}, true}}});
  return sk;
}

enum class Variant { kDefault, kLbfgs, kGaussNewton, kAnalytic, kAnalyticLong, kLong, kOmpl, kUndamped, kSmooth, kSmoothExact };

PathOptions options(Variant v, int slices) {
  PathOptions o;
  o.slicesPerPhase = slices;
  if (v == Variant::kLbfgs) o.solver.hessian = corvid::optim::HessianMode::kLimitedMemory;
  if (v == Variant::kGaussNewton) o.numericCurvature = false;
  if (v == Variant::kAnalytic || v == Variant::kAnalyticLong) o.analyticCurvature = true;
  if (v == Variant::kAnalyticLong || v == Variant::kLong) o.solver.longCycleDamping = true;
  if (v == Variant::kOmpl) o.omplInit = true;
  if (v == Variant::kUndamped) o.solver.cycleDamping = false;
  if (v == Variant::kSmoothExact) {
    o.analyticCurvature = true;
    o.solver.longCycleDamping = true;
  }
  if (v == Variant::kSmooth || v == Variant::kSmoothExact) {
    o.collisionVertexRows = true;
    o.pathToRest = true;
    o.pathBoundPush = 1e-4;
  }
  return o;
}

void run(benchmark::State& state, BoundLevel level, Variant v, int slices) {
  const Skeleton sk = graspPlace();
  const PathOptions o = options(v, slices);
  BoundResult r;
  for (auto _ : state) {
    if (level == BoundLevel::kPath) {
      // The P2 initialisation is part of a P3 solve for the tree search only when it has
      // no P2 result yet; here it is computed outside the timed region, as MBTS does.
      state.PauseTiming();
      const BoundResult p2 = corvid::pathopt::solveBound(scene(), sk, BoundLevel::kSequence, o);
      state.ResumeTiming();
      r = corvid::pathopt::solveBound(scene(), sk, level, o, &p2);
    } else {
      r = corvid::pathopt::solveBound(scene(), sk, level, o);
    }
    benchmark::ClobberMemory();
  }
  state.counters["feasible"] = r.feasible ? 1 : 0;
  state.counters["iterations"] = r.iterations;
  state.counters["cost"] = r.cost;
  state.counters["violation"] = r.equalityViolation + r.inequalityViolation;
}

void BM_P1_GraspPlace(benchmark::State& s) { run(s, BoundLevel::kPose, Variant::kDefault, 20); }
void BM_P2_GraspPlace(benchmark::State& s) { run(s, BoundLevel::kSequence, Variant::kDefault, 20); }
void BM_P3_GraspPlace(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kDefault, static_cast<int>(s.range(0)));
}
void BM_P1_GraspPlace_LBFGS(benchmark::State& s) { run(s, BoundLevel::kPose, Variant::kLbfgs, 20); }
void BM_P2_GraspPlace_LBFGS(benchmark::State& s) { run(s, BoundLevel::kSequence, Variant::kLbfgs, 20); }
void BM_P3_GraspPlace_LBFGS(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kLbfgs, static_cast<int>(s.range(0)));
}
void BM_P1_GraspPlace_GaussNewton(benchmark::State& s) {
  run(s, BoundLevel::kPose, Variant::kGaussNewton, 20);
}
void BM_P2_GraspPlace_GaussNewton(benchmark::State& s) {
  run(s, BoundLevel::kSequence, Variant::kGaussNewton, 20);
}
void BM_P3_GraspPlace_GaussNewton(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kGaussNewton, static_cast<int>(s.range(0)));
}
void BM_P1_GraspPlace_Analytic(benchmark::State& s) {
  run(s, BoundLevel::kPose, Variant::kAnalytic, 20);
}
void BM_P2_GraspPlace_Analytic(benchmark::State& s) {
  run(s, BoundLevel::kSequence, Variant::kAnalytic, 20);
}
void BM_P3_GraspPlace_Analytic(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kAnalytic, static_cast<int>(s.range(0)));
}
void BM_P1_GraspPlace_AnalyticLong(benchmark::State& s) {
  run(s, BoundLevel::kPose, Variant::kAnalyticLong, 20);
}
void BM_P2_GraspPlace_AnalyticLong(benchmark::State& s) {
  run(s, BoundLevel::kSequence, Variant::kAnalyticLong, 20);
}
void BM_P3_GraspPlace_AnalyticLong(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kAnalyticLong, static_cast<int>(s.range(0)));
}
void BM_P2_GraspPlace_Long(benchmark::State& s) { run(s, BoundLevel::kSequence, Variant::kLong, 20); }
void BM_P3_GraspPlace_Long(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kLong, static_cast<int>(s.range(0)));
}

void BM_P3_GraspPlace_Ompl(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kOmpl, static_cast<int>(s.range(0)));
}
void BM_P2_GraspPlace_Undamped(benchmark::State& s) {
  run(s, BoundLevel::kSequence, Variant::kUndamped, 20);
}
void BM_P3_GraspPlace_Undamped(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kUndamped, static_cast<int>(s.range(0)));
}

void BM_P3_GraspPlace_Smooth(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kSmooth, static_cast<int>(s.range(0)));
}

BENCHMARK(BM_P1_GraspPlace)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P1_GraspPlace_LBFGS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_LBFGS)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_LBFGS)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P1_GraspPlace_GaussNewton)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_GaussNewton)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_GaussNewton)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P1_GraspPlace_Analytic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_Analytic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_Analytic)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P1_GraspPlace_AnalyticLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_AnalyticLong)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_AnalyticLong)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_Long)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_Long)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
void BM_P3_GraspPlace_SmoothExact(benchmark::State& s) {
  run(s, BoundLevel::kPath, Variant::kSmoothExact, static_cast<int>(s.range(0)));
}
BENCHMARK(BM_P3_GraspPlace_SmoothExact)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_Smooth)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_Ompl)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_Undamped)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P3_GraspPlace_Undamped)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
