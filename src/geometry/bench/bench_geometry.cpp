// Speed of the geometric substrate: forward kinematics with all Jacobians of the two-arm
// robot, and the signed distance with its Jacobian of two ssBoxes.
// Run: build/bin/corvid_bench_geometry   (targets: < 20 us and < 5 us on one core)

#include <benchmark/benchmark.h>

#include <random>

#include "collision/signed_distance.hpp"
#include "geometry/scene_state.hpp"
#include "io/scene_loader.hpp"

namespace {

using namespace corvid;

const char* kTwoArm = R"(robot:
  urdf: two_arm.urdf
  pos: [-0.4, 0, 0]
  grippers: [gripperR, gripperL]
)";

std::vector<Eigen::VectorXd> randomConfigurations(const geometry::Scene& sc, int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::VectorXd lo = sc.qLower(), hi = sc.qUpper();
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd q(sc.numQ());
    for (int i = 0; i < q.size(); ++i) q(i) = lo(i) + u(rng) * (hi(i) - lo(i));
    qs.push_back(q);
  }
  return qs;
}

/// setQ (FK of all frames) plus position and angular Jacobians of every frame.
void BM_FkJacobian_TwoArm(benchmark::State& state) {
  const geometry::Scene sc = io::loadSceneFromString(
      kTwoArm, std::string(CORVID_SOURCE_DIR) + "/problems/robots/inline.yaml");
  geometry::SceneState st(sc);
  const auto qs = randomConfigurations(sc, 64);
  std::vector<Eigen::MatrixXd> Jp, Ja;
  size_t k = 0;
  for (auto _ : state) {
    st.setQ(qs[k++ % qs.size()]);
    st.allJacobians(Jp, Ja);
    benchmark::DoNotOptimize(Jp.back().data());
  }
  state.counters["frames"] = sc.numFrames();
  state.counters["dofs"] = sc.numQ();
}
BENCHMARK(BM_FkJacobian_TwoArm);

/// Signed distance plus its Jacobian (w.r.t. 14 q entries: two free joints) of two ssBoxes
/// at random poses, half of them penetrating.
void BM_Distance_ssBox_ssBox(benchmark::State& state) {
  geometry::Scene sc;
  for (const char* name : {"a", "b"}) {
    geometry::Frame f;
    f.name = name;
    f.joint.type = geometry::JointType::kFree;
    f.shape = geometry::Shape::ssBox(Eigen::Vector3d(0.2, 0.1, 0.05), 0.01);
    sc.addFrame(f);
  }
  geometry::SceneState st(sc);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 64; ++k) {
    Eigen::VectorXd q(14);
    Eigen::Quaterniond ra(n(rng), n(rng), n(rng), n(rng)), rb(n(rng), n(rng), n(rng), n(rng));
    ra.normalize();
    rb.normalize();
    q << 0, 0, 0, ra.w(), ra.x(), ra.y(), ra.z(), 0.12 * n(rng), 0.12 * n(rng), 0.12 * n(rng),
        rb.w(), rb.x(), rb.y(), rb.z();
    qs.push_back(q);
  }
  Eigen::MatrixXd J;
  size_t k = 0;
  int penetrating = 0;
  for (auto _ : state) {
    st.setQ(qs[k++ % qs.size()]);
    collision::DistanceResult r = collision::frameDistance(st, 0, 1);
    collision::distanceJacobian(st, 0, 1, r, J);
    penetrating += r.distance < 0;
    benchmark::DoNotOptimize(J.data());
  }
  state.counters["penetrating_fraction"] =
      static_cast<double>(penetrating) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Distance_ssBox_ssBox);

}  // namespace

BENCHMARK_MAIN();
