// Bound solve times on the two-arm robot: grasp a box with the right gripper, place it on a
// tray (tests/pathopt/scenes/two_arm_grasp_place.yaml). Targets (issue 4): P1 < 5 ms,
// P2 < 30 ms, P3 at 20 slices per phase < 300 ms, P3 growing about linearly with the slices
// per phase (40 over 10 at most 6x). Counters record feasibility, iterations and cost.
// Variants against the defaults (Gauss-Newton Hessian of the costs plus the constraint
// curvature, exact where the feature has it and by differences elsewhere, two- and
// long-cycle damping; docs/pathopt.md):
//   _LBFGS              limited-memory quasi-Newton instead;
//   _GaussNewton        no constraint curvature (the fallback Hessian);
//   _Differences        the curvature by finite differences everywhere, two-cycle damping
//                       only (the defaults before session 9);
//   _DifferencesLong    the same with the long-cycle damping;
//   _ShortCycles        the defaults without the long-cycle damping;
//   _Smooth             the smooth P3 options on top (corner rows, the rest term, the
//                       warm-start bound push; off by default because they lose puzzle
//                       solutions); _SmoothDifferences the same on _Differences;
//   _Ompl               P3 from the OMPL initialisation; _Undamped no cycle damping at all.
// BM_P3_GraspPlaceVaried: the default P3 from five robot postures near the scene's.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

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
  sk.steps.push_back({"grasp",
                      {"gripperR", "box"},
                      {{Predicate::kInside, {"gripperR", "box"}, false},
                       {Predicate::kStaFree, {"gripperR", "box"}, true}}});
  sk.steps.push_back(
      {"place",
       {"gripperR", "box", "tray"},
       {{Predicate::kAbove, {"box", "tray"}, false}, {Predicate::kStaOn, {"tray", "box"}, true}}});
  return sk;
}

enum class Variant {
  kDefault,
  kLbfgs,
  kGaussNewton,
  kDifferences,
  kDifferencesLong,
  kShortCycles,
  kSmooth,
  kSmoothDifferences,
  kOmpl,
  kUndamped
};

PathOptions options(Variant v, int slices) {
  PathOptions o;
  o.slicesPerPhase = slices;
  if (v == Variant::kLbfgs) o.solver.hessian = corvid::optim::HessianMode::kLimitedMemory;
  if (v == Variant::kGaussNewton) o.numericCurvature = false;
  if (v == Variant::kDifferences || v == Variant::kDifferencesLong ||
      v == Variant::kSmoothDifferences)
    o.analyticCurvature = false;
  if (v == Variant::kDifferences || v == Variant::kShortCycles || v == Variant::kSmoothDifferences)
    o.solver.longCycleDamping = false;
  if (v == Variant::kOmpl) o.omplInit = true;
  if (v == Variant::kUndamped) o.solver.cycleDamping = false;
  if (v == Variant::kSmooth || v == Variant::kSmoothDifferences) {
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

// The same grasp and place from kStarts robot postures near the scene's (every hinge moved by
// N(0, 0.05^2) rad, fixed seeds, clipped to its limits): a P3's iteration count jumps with
// small changes to its program (docs/pathopt.md, "Session 12": 27 to 120 iterations for the
// same solve with other collision rows), so one start can mislead. The time is the sum over
// the starts; counters give the mean iterations and how many were feasible.
constexpr int kStarts = 5;

const std::vector<corvid::geometry::Scene>& variedScenes() {
  static const std::vector<corvid::geometry::Scene> scenes = [] {
    std::vector<corvid::geometry::Scene> out;
    const std::vector<std::string> names = scene().qNames();
    const Eigen::VectorXd lo = scene().qLower(), hi = scene().qUpper();
    for (int k = 0; k < kStarts; ++k) {
      corvid::geometry::Scene s = scene();
      Eigen::VectorXd q = s.q0();
      std::mt19937 rng(static_cast<unsigned>(1000 + k));
      std::normal_distribution<double> noise(0.0, 0.05);
      for (int i = 0; i < q.size(); ++i)
        if (names[static_cast<size_t>(i)].find('#') == std::string::npos)
          q[i] = std::clamp(q[i] + noise(rng), lo[i], hi[i]);
      s.setQ0(q);
      out.push_back(std::move(s));
    }
    return out;
  }();
  return scenes;
}

void BM_P3_GraspPlaceVaried(benchmark::State& state) {
  const Skeleton sk = graspPlace();
  const PathOptions o = options(Variant::kDefault, static_cast<int>(state.range(0)));
  std::vector<BoundResult> p2;
  for (const auto& s : variedScenes())
    p2.push_back(corvid::pathopt::solveBound(s, sk, BoundLevel::kSequence, o));
  double iterations = 0, feasible = 0;
  int solves = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < p2.size(); ++k) {
      const BoundResult r =
          corvid::pathopt::solveBound(variedScenes()[k], sk, BoundLevel::kPath, o, &p2[k]);
      iterations += r.iterations;
      feasible += r.feasible ? 1 : 0;
      ++solves;
    }
    benchmark::ClobberMemory();
  }
  state.counters["iterations"] = iterations / std::max(1, solves);
  state.counters["feasible"] = feasible / std::max(1, solves) * kStarts;
}
BENCHMARK(BM_P3_GraspPlaceVaried)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// One benchmark per bound level of a variant: P1 and P2 at 20 slices per phase (which only
// P2's keyframe times depend on), P3 at the slices per phase of the argument.
#define CORVID_GRASP_PLACE(Suffix, V)                                   \
  [[maybe_unused]] void BM_P1_GraspPlace##Suffix(benchmark::State& s) { \
    run(s, BoundLevel::kPose, V, 20);                                   \
  }                                                                     \
  [[maybe_unused]] void BM_P2_GraspPlace##Suffix(benchmark::State& s) { \
    run(s, BoundLevel::kSequence, V, 20);                               \
  }                                                                     \
  [[maybe_unused]] void BM_P3_GraspPlace##Suffix(benchmark::State& s) { \
    run(s, BoundLevel::kPath, V, static_cast<int>(s.range(0)));         \
  }

CORVID_GRASP_PLACE(, Variant::kDefault)
CORVID_GRASP_PLACE(_LBFGS, Variant::kLbfgs)
CORVID_GRASP_PLACE(_GaussNewton, Variant::kGaussNewton)
CORVID_GRASP_PLACE(_Differences, Variant::kDifferences)
CORVID_GRASP_PLACE(_DifferencesLong, Variant::kDifferencesLong)
CORVID_GRASP_PLACE(_ShortCycles, Variant::kShortCycles)
CORVID_GRASP_PLACE(_Smooth, Variant::kSmooth)
CORVID_GRASP_PLACE(_SmoothDifferences, Variant::kSmoothDifferences)
CORVID_GRASP_PLACE(_Ompl, Variant::kOmpl)
CORVID_GRASP_PLACE(_Undamped, Variant::kUndamped)

#define CORVID_P12(Suffix)                                            \
  BENCHMARK(BM_P1_GraspPlace##Suffix)->Unit(benchmark::kMillisecond); \
  BENCHMARK(BM_P2_GraspPlace##Suffix)->Unit(benchmark::kMillisecond)
#define CORVID_P3(Suffix) \
  BENCHMARK(BM_P3_GraspPlace##Suffix)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)

CORVID_P12();
CORVID_P3();
CORVID_P12(_LBFGS);
BENCHMARK(BM_P3_GraspPlace_LBFGS)->Arg(20)->Unit(benchmark::kMillisecond);
CORVID_P12(_GaussNewton);
CORVID_P3(_GaussNewton);
CORVID_P12(_Differences);
CORVID_P3(_Differences);
BENCHMARK(BM_P2_GraspPlace_DifferencesLong)->Unit(benchmark::kMillisecond);
CORVID_P3(_DifferencesLong);
BENCHMARK(BM_P2_GraspPlace_ShortCycles)->Unit(benchmark::kMillisecond);
CORVID_P3(_ShortCycles);
CORVID_P3(_Smooth);
CORVID_P3(_SmoothDifferences);
BENCHMARK(BM_P3_GraspPlace_Ompl)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_P2_GraspPlace_Undamped)->Unit(benchmark::kMillisecond);
CORVID_P3(_Undamped);

}  // namespace

BENCHMARK_MAIN();
