// One Scene, one SceneState per thread: distances computed in parallel equal the serial ones
// bit for bit (no shared mutable state in the kinematics, GJK or libccd paths).

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "collision/signed_distance.hpp"
#include "shapes_for_tests.hpp"

namespace corvid::collision {
namespace {

TEST(Threads, PerThreadStatesGiveTheSerialResults) {
  geometry::Scene sc;
  auto shapes = testing::allShapes();
  for (size_t i = 0; i < shapes.size(); ++i) {
    geometry::Frame f;
    f.name = shapes[i].first;
    f.joint.type = geometry::JointType::kFree;
    f.shape = shapes[i].second;
    sc.addFrame(f);
  }
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0, 1);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(sc.numQ());
    for (int f = 0; f < sc.numFrames(); ++f) {
      Eigen::Quaterniond r(n(rng), n(rng), n(rng), n(rng));
      r.normalize();
      q.segment<7>(7 * f) << 0.1 * n(rng), 0.1 * n(rng), 0.1 * n(rng), r.w(), r.x(), r.y(), r.z();
    }
    qs.push_back(q);
  }
  auto run = [&](size_t begin, size_t end, std::vector<double>& out) {
    geometry::SceneState st(sc);
    Eigen::MatrixXd J;
    for (size_t k = begin; k < end; ++k) {
      st.setQ(qs[k]);
      for (int a = 0; a < sc.numFrames(); ++a)
        for (int b = a + 1; b < sc.numFrames(); ++b) {
          DistanceResult r = frameDistance(st, a, b);
          distanceJacobian(st, a, b, r, J);
          out.push_back(r.distance);
          out.push_back(J.sum());
        }
    }
  };
  std::vector<double> serial, first, second;
  run(0, qs.size(), serial);
  std::thread t1([&] { run(0, qs.size() / 2, first); });
  std::thread t2([&] { run(qs.size() / 2, qs.size(), second); });
  t1.join();
  t2.join();
  first.insert(first.end(), second.begin(), second.end());
  ASSERT_EQ(first.size(), serial.size());
  for (size_t i = 0; i < serial.size(); ++i) ASSERT_EQ(first[i], serial[i]) << i;
}

}  // namespace
}  // namespace corvid::collision
