// Finite-difference checks of the signed-distance Jacobian for every shape pair, at
// separation, touching, penetration within the radii, and core penetration.

#include <gtest/gtest.h>

#include <random>

#include "collision/signed_distance.hpp"
#include "geometry/scene_state.hpp"
#include "shapes_for_tests.hpp"

namespace corvid::collision {
namespace {

using geometry::Frame;
using geometry::JointType;
using geometry::Pose;
using geometry::Scene;
using geometry::SceneState;
using geometry::Shape;

Eigen::Quaterniond randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

/// A on a revolute + planar chain (with a random post transform), B on a free joint.
Scene twoBodies(const Shape& a, const Shape& b, std::mt19937& rng) {
  Scene sc;
  Frame arm;
  arm.name = "arm";
  arm.origin = Pose::translation(0.0, 0.0, 0.3);
  arm.joint.type = JointType::kRevolute;
  arm.joint.axis = Eigen::Vector3d(0.3, 0.4, 1).normalized();
  sc.addFrame(arm);
  Frame fa;
  fa.name = "A";
  fa.parent = 0;
  fa.origin = Pose::translation(0.2, 0, 0);
  fa.joint.type = JointType::kPlanar;
  fa.post = Pose(Eigen::Vector3d(0.01, -0.02, 0.03), randomQuat(rng));
  fa.shape = a;
  sc.addFrame(fa);
  Frame fb;
  fb.name = "B";
  fb.joint.type = JointType::kFree;
  fb.shape = b;
  sc.addFrame(fb);
  return sc;
}

/// Sets B's translation to centreA + s * u with s chosen by bisection so that the signed
/// distance is `target`; returns false if the bracket fails.
bool placeAt(SceneState& st, Eigen::VectorXd& q, const Eigen::Vector3d& u, double target) {
  const int s0 = st.scene().qStart(2);
  const Eigen::Vector3d c = st.pose(1).pos;
  auto f = [&](double s) {
    q.segment<3>(s0) = c + s * u;
    st.setQ(q);
    return frameDistance(st, 1, 2).distance - target;
  };
  double lo = 0.0, hi = 1.0;
  if (!(f(lo) < 0 && f(hi) > 0)) return false;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0 ? lo : hi) = mid;
  }
  f(0.5 * (lo + hi));
  return true;
}

int coreDim(const Shape& s) {
  switch (s.type) {
    case geometry::ShapeType::kSphere:
      return 0;
    case geometry::ShapeType::kCapsule:
      return 1;
    default:
      return 3;
  }
}

bool curved(const Shape& s) { return s.type == geometry::ShapeType::kCylinder; }

TEST(DistanceJacobian, EveryShapePairAtSeparationTouchingAndPenetration) {
  std::mt19937 rng(11);
  auto shapes = testing::allShapes();
  for (size_t i = 0; i < shapes.size(); ++i)
    for (size_t j = 0; j < shapes.size(); ++j) {
      const Shape& A = shapes[i].second;
      const Shape& B = shapes[j].second;
      const double rsum = A.radius + B.radius;
      std::vector<std::pair<std::string, double>> cases = {
          {"separated", 0.03}, {"touching", 0.0}, {"penetrating", -0.5 * rsum}};
      if (coreDim(A) + coreDim(B) >= 3) cases.push_back({"cores overlap", -rsum - 0.01});
      for (const auto& [label, target] : cases) {
        SCOPED_TRACE(shapes[i].first + " / " + shapes[j].first + " " + label);
        int checked = 0;
        for (int trial = 0; trial < 6 && checked < 3; ++trial) {
          Scene sc = twoBodies(A, B, rng);
          SceneState st(sc);
          Eigen::VectorXd q = Eigen::VectorXd::Random(sc.numQ()) * 0.5;
          Eigen::Quaterniond rb = randomQuat(rng);
          q.tail<4>() << rb.w(), rb.x(), rb.y(), rb.z();
          st.setQ(q);
          std::normal_distribution<double> n(0, 1);
          Eigen::Vector3d u(n(rng), n(rng), n(rng));
          u.normalize();
          if (!placeAt(st, q, u, target)) continue;
          DistanceResult r = frameDistance(st, 1, 2);
          // The bisection lands on the target unless the depth of curved cores has a tiny step
          // there (EPA on curved cores is accurate to ~1e-7): then try another configuration.
          if (std::abs(r.distance - target) > 1e-9) {
            EXPECT_TRUE(curved(A) || curved(B)) << "missed target by " << r.distance - target;
            continue;
          }
          EXPECT_EQ(r.coresOverlap, label == "cores overlap");
          Eigen::MatrixXd J;
          distanceJacobian(st, 1, 2, r, J);
          ASSERT_EQ(J.rows(), 1);
          ASSERT_EQ(J.cols(), sc.numQ());
          const double h = 1e-6;
          Eigen::RowVectorXd Jn(sc.numQ());
          for (int k = 0; k < sc.numQ(); ++k) {
            Eigen::VectorXd qp = q, qm = q;
            qp(k) += h;
            qm(k) -= h;
            st.setQ(qp);
            const double dp = frameDistance(st, 1, 2).distance;
            st.setQ(qm);
            const double dm = frameDistance(st, 1, 2).distance;
            Jn(k) = (dp - dm) / (2 * h);
          }
          st.setQ(q);
          // Polytope and segment cores: GJK is exact up to round-off (~1e-15), so the FD error
          // is truncation (~h^2) plus 1e-15/h: 1e-7 is a wide margin. Curved cores (cylinder):
          // distance noise ~1e-12 (1e-6 after dividing by h) plus the O(h * curvature) error of
          // central differences where the closest feature changes (cap to rim): 2e-5 (observed
          // up to 4e-6). Overlapping cores: the depth comes from EPA's basin refined by GJK;
          // polytopes 1e-6; curved cores only ~2e-3 (EPA approximates the cylinder by a
          // polytope and the refinement keeps that basin) - a documented weakness.
          double tol = curved(A) || curved(B) ? 2e-5 : 1e-7;
          if (r.coresOverlap) tol = curved(A) || curved(B) ? 5e-3 : 1e-6;
          EXPECT_LT((J - Jn).lpNorm<Eigen::Infinity>(), tol) << "J  " << J << "\nJn " << Jn;
          EXPECT_GT(J.norm(), 0.1);
          ++checked;
        }
        EXPECT_GE(checked, 2);
      }
    }
}

}  // namespace
}  // namespace corvid::collision
