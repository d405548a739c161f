// Signed distance values against closed forms and against FCL's own distance query.

#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <random>

#include "collision/signed_distance.hpp"
#include "shapes_for_tests.hpp"

namespace corvid::collision {
namespace {

using geometry::Pose;
using geometry::Shape;
using geometry::ShapeType;

Eigen::Quaterniond randomQuat(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}

Eigen::Vector3d randomVec(std::mt19937& rng, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

void expectConsistent(const DistanceResult& r) {
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12);
  EXPECT_LT((r.pointA - r.pointB - r.distance * r.normal).norm(), 1e-9);
}

TEST(DistanceValues, SphereSphereClosedForm) {
  std::mt19937 rng(1);
  for (int i = 0; i < 200; ++i) {
    const double ra = 0.01 + 0.1 * std::uniform_real_distribution<double>()(rng);
    const double rb = 0.01 + 0.1 * std::uniform_real_distribution<double>()(rng);
    Pose Xa(randomVec(rng, 0.3), randomQuat(rng)), Xb(randomVec(rng, 0.3), randomQuat(rng));
    DistanceResult r = shapeDistance(Shape::sphere(ra), Xa, Shape::sphere(rb), Xb);
    EXPECT_NEAR(r.distance, (Xa.pos - Xb.pos).norm() - ra - rb, 1e-12);
    EXPECT_LT((r.normal - (Xa.pos - Xb.pos).normalized()).norm(), 1e-9);
    expectConsistent(r);
  }
}

/// Signed distance from point p (box coordinates) to an axis-aligned box of half extents h.
double pointBoxSigned(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  if ((q.array() > 0).any()) return q.cwiseMax(0.0).norm();
  return q.maxCoeff();
}

TEST(DistanceValues, SphereSsBoxClosedForm) {
  std::mt19937 rng(2);
  const Eigen::Vector3d ext(0.3, 0.2, 0.1);
  const double rr = 0.02, rs = 0.03;
  int deep = 0;
  for (int i = 0; i < 300; ++i) {
    Pose Xb(randomVec(rng, 0.2), randomQuat(rng));
    // Half the samples inside the core box (the penetration solver), half anywhere near.
    const Eigen::Vector3d core = 0.5 * ext - Eigen::Vector3d::Constant(rr);
    const Eigen::Vector3d local = i % 2 ? Eigen::Vector3d(randomVec(rng, 0.25))
                                        : Eigen::Vector3d(randomVec(rng, 0.95).cwiseProduct(core));
    Pose Xs(Xb * local, Eigen::Quaterniond::Identity());
    const Eigen::Vector3d pLocal = Xb.inverse() * Xs.pos;
    const double expected =
        pointBoxSigned(pLocal, 0.5 * ext - Eigen::Vector3d::Constant(rr)) - rr - rs;
    DistanceResult r = shapeDistance(Shape::sphere(rs), Xs, Shape::ssBox(ext, rr), Xb);
    // Inside the core box the depth comes from EPA, accurate to its tolerance.
    const bool inside = r.coresOverlap;
    deep += inside;
    EXPECT_NEAR(r.distance, expected, 1e-11) << pLocal.transpose();
    expectConsistent(r);
  }
  EXPECT_GT(deep, 100);  // the sample covers the penetration solver too
}

/// Closest distance between segments [p1,q1] and [p2,q2] (Ericson, Real-Time Collision
/// Detection, 5.1.9): an independent closed form for capsule-capsule.
double segmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                      const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
  double s = denom > 1e-14 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

TEST(DistanceValues, CapsuleCapsuleClosedForm) {
  std::mt19937 rng(3);
  const double la = 0.3, ra = 0.03, lb = 0.2, rb = 0.05;
  for (int i = 0; i < 300; ++i) {
    Pose Xa(randomVec(rng, 0.2), randomQuat(rng)), Xb(randomVec(rng, 0.2), randomQuat(rng));
    const Eigen::Vector3d za = Xa.rot * Eigen::Vector3d::UnitZ(),
                          zb = Xb.rot * Eigen::Vector3d::UnitZ();
    const double seg = segmentSegment(Xa.pos - 0.5 * la * za, Xa.pos + 0.5 * la * za,
                                      Xb.pos - 0.5 * lb * zb, Xb.pos + 0.5 * lb * zb);
    DistanceResult r = shapeDistance(Shape::capsule(la, ra), Xa, Shape::capsule(lb, rb), Xb);
    EXPECT_NEAR(r.distance, seg - ra - rb, 1e-10);
    expectConsistent(r);
  }
}

/// The FCL shape equal to our shape minus `dropped` of its sweep radius.
std::shared_ptr<fcl::CollisionGeometryd> toFcl(const Shape& s, double& dropped) {
  dropped = 0;
  switch (s.type) {
    case ShapeType::kSphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case ShapeType::kCapsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.size.z() - 2 * s.radius);
    case ShapeType::kSsBox: {
      dropped = s.radius;
      const Eigen::Vector3d c = s.size - Eigen::Vector3d::Constant(2 * s.radius);
      return std::make_shared<fcl::Boxd>(c.x(), c.y(), c.z());
    }
    case ShapeType::kCylinder:
      dropped = s.radius;
      return std::make_shared<fcl::Cylinderd>(0.5 * s.size.x() - s.radius,
                                              s.size.z() - 2 * s.radius);
    case ShapeType::kConvexMesh: {
      dropped = s.radius;
      auto v = std::make_shared<const std::vector<Eigen::Vector3d>>(*s.vertices);
      auto f = std::make_shared<const std::vector<int>>(testing::octahedronFaces());
      return std::make_shared<fcl::Convexd>(v, 8, f);
    }
    default:
      return nullptr;
  }
}

TEST(DistanceValues, MatchesFclForEveryShapePairWhenSeparated) {
  std::mt19937 rng(4);
  auto shapes = testing::allShapes();
  for (size_t i = 0; i < shapes.size(); ++i)
    for (size_t j = i; j < shapes.size(); ++j) {
      SCOPED_TRACE(shapes[i].first + " / " + shapes[j].first);
      double dropA, dropB;
      auto ga = toFcl(shapes[i].second, dropA);
      auto gb = toFcl(shapes[j].second, dropB);
      int compared = 0;
      for (int k = 0; k < 40; ++k) {
        Pose Xa(randomVec(rng, 0.1), randomQuat(rng));
        Pose Xb(Xa.pos + randomVec(rng, 0.5), randomQuat(rng));
        DistanceResult r = shapeDistance(shapes[i].second, Xa, shapes[j].second, Xb);
        if (r.distance < 0.01) continue;
        fcl::Transform3d ta = fcl::Transform3d::Identity(), tb = fcl::Transform3d::Identity();
        ta.translation() = Xa.pos;
        ta.linear() = Xa.rotationMatrix();
        tb.translation() = Xb.pos;
        tb.linear() = Xb.rotationMatrix();
        fcl::DistanceRequestd req(true, false, 1e-12, 1e-12, 1e-10, fcl::GST_INDEP);
        fcl::DistanceResultd res;
        fcl::distance(ga.get(), ta, gb.get(), tb, req, res);
        // FCL's GJK stops at its own tolerance (about 1e-6 relative on curved shapes).
        EXPECT_NEAR(r.distance, res.min_distance - dropA - dropB, 2e-6);
        expectConsistent(r);
        ++compared;
      }
      EXPECT_GT(compared, 10);
    }
}

TEST(DistanceValues, CorePenetrationMatchesFclSignedDistanceForPolytopes) {
  std::mt19937 rng(6);
  auto shapes = testing::allShapes();
  int compared = 0;
  for (size_t i = 0; i < shapes.size(); ++i)
    for (size_t j = i; j < shapes.size(); ++j) {
      const auto ta = shapes[i].second.type, tb = shapes[j].second.type;
      const bool polytopes = ta != ShapeType::kCylinder && tb != ShapeType::kCylinder &&
                             ta != ShapeType::kCapsule && tb != ShapeType::kCapsule &&
                             !(ta == ShapeType::kSphere && tb == ShapeType::kSphere);
      if (!polytopes) continue;
      SCOPED_TRACE(shapes[i].first + " / " + shapes[j].first);
      double dropA, dropB;
      auto ga = toFcl(shapes[i].second, dropA);
      auto gb = toFcl(shapes[j].second, dropB);
      for (int k = 0; k < 30; ++k) {
        Pose Xa(randomVec(rng, 0.02), randomQuat(rng)), Xb(randomVec(rng, 0.02), randomQuat(rng));
        DistanceResult r = shapeDistance(shapes[i].second, Xa, shapes[j].second, Xb);
        if (!r.coresOverlap) continue;
        fcl::Transform3d fa = fcl::Transform3d::Identity(), fb = fcl::Transform3d::Identity();
        fa.translation() = Xa.pos;
        fa.linear() = Xa.rotationMatrix();
        fb.translation() = Xb.pos;
        fb.linear() = Xb.rotationMatrix();
        fcl::DistanceRequestd req(true, true, 1e-12, 1e-12, 1e-10, fcl::GST_LIBCCD);
        fcl::DistanceResultd res;
        fcl::distance(ga.get(), fa, gb.get(), fb, req, res);
        // FCL runs libccd's EPA to its default tolerance (1e-6 relative); ours is refined.
        EXPECT_NEAR(r.distance, res.min_distance - dropA - dropB, 1e-5);
        ++compared;
      }
    }
  EXPECT_GT(compared, 50);
}

TEST(DistanceValues, TouchingAndPenetratingSsBoxes) {
  const Shape box = Shape::ssBox(Eigen::Vector3d(0.2, 0.2, 0.2), 0.02);
  Pose Xa, Xb = Pose::translation(0.2, 0, 0);
  DistanceResult r = shapeDistance(box, Xa, box, Xb);
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  EXPECT_LT((r.normal + Eigen::Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_FALSE(r.coresOverlap);
  Xb = Pose::translation(0.18, 0, 0);
  r = shapeDistance(box, Xa, box, Xb);
  EXPECT_NEAR(r.distance, -0.02, 1e-12);
  EXPECT_FALSE(r.coresOverlap);
  Xb = Pose::translation(0.1, 0.01, 0.02);
  r = shapeDistance(box, Xa, box, Xb);
  EXPECT_TRUE(r.coresOverlap);
  EXPECT_NEAR(r.distance, -0.1, 1e-12);
  EXPECT_LT((r.normal + Eigen::Vector3d::UnitX()).norm(), 1e-9);
  expectConsistent(r);
}

// The closed forms of pointShapeDistance (sphere, capsule and box cores) against the general
// query with a sphere at the point, outside and inside the shapes; cylinders and meshes take
// the general query itself.
TEST(DistanceValues, PointDistanceMatchesTheSphereQueryForEveryShape) {
  std::mt19937 rng(5);
  int inside = 0, outside = 0;
  for (const auto& [name, shape] : testing::allShapes()) {
    for (int i = 0; i < 300; ++i) {
      const Pose Xb(randomVec(rng, 0.2), randomQuat(rng));
      const double radius = i % 3 == 0 ? 0.0 : 0.02;
      const Eigen::Vector3d p = Xb.pos + randomVec(rng, i % 2 ? 0.2 : 0.05);
      const DistanceResult q = pointShapeDistance(radius, p, shape, Xb);
      const DistanceResult g = shapeDistance(Shape::sphere(radius), Pose(p, Eigen::Quaterniond::Identity()), shape, Xb);
      (q.coresOverlap ? inside : outside)++;
      EXPECT_NEAR(q.distance, g.distance, 1e-9) << name << " " << i;
      EXPECT_EQ(q.coresOverlap, g.coresOverlap) << name << " " << i;
      if (!q.coresOverlap) {
        EXPECT_LT((q.normal - g.normal).norm(), 1e-6) << name << " " << i;
      }
      expectConsistent(q);
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 500);
}

// A core swept along a segment (PlacedCore::sweep) is the union of the core at every point
// of it: its distance to another core is the smallest over those placements (sampled
// finely here: while apart, the swept distance may only be a little below the samples'
// minimum).
TEST(DistanceValues, ASweptCoreIsNearestWhereItsSegmentComesClosest) {
  std::mt19937 rng(5);
  const Shape box = Shape::ssBox(Eigen::Vector3d(0.3, 0.1, 0.05), 0.01);
  const Shape ball = Shape::sphere(0.03);
  const Shape bar = Shape::ssBox(Eigen::Vector3d(0.2, 0.04, 0.04), 0.01);
  int separated = 0;
  for (int i = 0; i < 100; ++i) {
    const Shape& moving = i % 2 ? ball : bar;
    const Pose Xb(randomVec(rng, 0.1), randomQuat(rng));
    const Eigen::Quaterniond R = randomQuat(rng);
    const Eigen::Vector3d p0 = randomVec(rng, 0.6), d = randomVec(rng, 0.8);
    PlacedCore a(moving, R.toRotationMatrix(), p0), b(box, Xb);
    a.sweep = d;
    const CoreDistance swept = coreDistance(a, b);
    double sampled = 1e9;
    for (int k = 0; k <= 2000; ++k) {
      PlacedCore at(moving, R.toRotationMatrix(), p0 + (k / 2000.0) * d);
      sampled = std::min(sampled, coreDistance(at, b).distance);
    }
    EXPECT_LE(swept.distance, sampled + 1e-9) << i;
    if (sampled > 0) {
      EXPECT_GT(swept.distance, sampled - 1e-3 * d.norm() - 1e-9) << i;
      EXPECT_LT((swept.pointA - swept.pointB - swept.distance * swept.normal).norm(), 1e-9);
      ++separated;
    } else {
      // Overlapping: the union reaches at least as deep as its deepest placement.
      EXPECT_LT(swept.distance, 0.0) << i;
    }
  }
  EXPECT_GT(separated, 50);
}

TEST(DistanceValues, DegenerateInputsGiveFiniteResults) {
  // Coincident sphere centres: cores (points) coincide, depth = both radii.
  DistanceResult r = shapeDistance(Shape::sphere(0.1), Pose(), Shape::sphere(0.05), Pose());
  EXPECT_NEAR(r.distance, -0.15, 1e-12);
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12);
  // Identical boxes at the same pose: depth along the thinnest axis.
  const Shape box = Shape::ssBox(Eigen::Vector3d(0.3, 0.2, 0.1), 0.01);
  r = shapeDistance(box, Pose(), box, Pose());
  EXPECT_NEAR(r.distance, -0.1, 1e-9);
  EXPECT_GT(std::abs(r.normal.z()), 1 - 1e-9);
  // Parallel capsules touching along their length.
  r = shapeDistance(Shape::capsule(0.2, 0.02), Pose(), Shape::capsule(0.2, 0.02),
                    Pose::translation(0.04, 0, 0));
  EXPECT_NEAR(r.distance, 0.0, 1e-12);
  EXPECT_LT((r.normal + Eigen::Vector3d::UnitX()).norm(), 1e-9);
}

}  // namespace
}  // namespace corvid::collision
