// The exact constraint curvature against central differences of Jacobians: the second-order
// kinematics (points, vectors, quaternions, relative positions through revolute, planar and
// chained free joints), the signed-distance Hessian of sphere-swept shapes, and every
// feature's sum_r w_r d2 v_r / dx2 in built programs (arm test scenes, the two-arm robot and
// the RSS'18 puzzle scenes) at random points and at solved points (in contact).

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "collision/distance_hessian.hpp"
#include "geometry/kinematic_switch.hpp"
#include "geometry/kinematics_hessian.hpp"
#include "io/scene_loader.hpp"
#include "optim/solver.hpp"
#include "pathopt/path_problem.hpp"
#include "pathopt/path_term.hpp"
#include "test_scenes.hpp"

namespace corvid::pathopt {
namespace {

using namespace testing;
using geometry::SceneState;

double maxAbs(const Eigen::MatrixXd& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

/// The two-arm robot with the box on a free joint under the right gripper, the far box on a
/// free joint under the box (a chain of two free joints) and the tray on a planar joint on
/// the table.
geometry::Scene twoArmWithJoints(Eigen::VectorXd& q) {
  const geometry::Scene base = io::loadScene(std::string(CORVID_SOURCE_DIR) +
                                             "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  auto sw = [](const char* frame, const char* parent, geometry::JointType type) {
    geometry::KinematicSwitch k;
    k.frame = frame;
    k.parent = parent;
    k.type = type;
    return k;
  };
  const auto grasp = sw("box", "gripperR", geometry::JointType::kFree);
  const auto stack = sw("farBox", "box", geometry::JointType::kFree);
  const auto slide = sw("tray", "table", geometry::JointType::kPlanar);
  geometry::Configuration c = geometry::applySwitches(base, base.q0(), {grasp, stack, slide});
  q = c.q;
  return c.scene;
}

/// q moved randomly; quaternion entries of free joints get norms away from 1 so that the
/// normalisation's derivatives are exercised.
Eigen::VectorXd randomQ(const geometry::Scene& sc, const Eigen::VectorXd& q, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  Eigen::VectorXd y = q;
  for (int i = 0; i < y.size(); ++i) y[i] += u(rng);
  for (const auto& b : sc.jointBlocks())
    if (b.type == geometry::JointType::kFree) y.segment<4>(b.start + 3) *= 1.0 + 0.3 * u(rng);
  return y;
}

/// d(lam^T J(q))/dq by central differences; J(q) from `jac` at a state set to q.
template <class Jac>
Eigen::MatrixXd differenced(const geometry::Scene& sc, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& lam, Jac jac) {
  const double h = 1e-6;
  Eigen::MatrixXd H(sc.numQ(), sc.numQ());
  SceneState s(sc);
  for (int j = 0; j < sc.numQ(); ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    s.setQ(qp);
    const Eigen::MatrixXd Jp = jac(s);
    s.setQ(qm);
    const Eigen::MatrixXd Jm = jac(s);
    H.col(j) = (Jp - Jm).transpose() * lam / (2 * h);
  }
  return H;
}

TEST(KinematicsHessian, MatchesDifferencedJacobiansThroughRevolutePlanarAndFreeJoints) {
  Eigen::VectorXd q0;
  const geometry::Scene sc = twoArmWithJoints(q0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::vector<std::string> names = {"gripperR", "box", "farBox", "tray", "gripperL"};
  int checked = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd q = randomQ(sc, q0, rng);
    SceneState s(sc);
    s.setQ(q);
    for (const std::string& name : names) {
      const int f = sc.find(name);
      ASSERT_GE(f, 0) << name;
      const Eigen::Vector3d local(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
      const Eigen::Vector3d lam(u(rng), u(rng), u(rng));
      const Eigen::Vector4d lam4(u(rng), u(rng), u(rng), u(rng));
      const int other = sc.find(name == "tray" ? "box" : "tray");

      Eigen::MatrixXd Hp = Eigen::MatrixXd::Zero(sc.numQ(), sc.numQ());
      geometry::addPointHessian(s, f, s.position(f, local), lam, Hp);
      const Eigen::MatrixXd Fp = differenced(sc, q, lam, [&](const SceneState& t) {
        Eigen::MatrixXd J;
        t.jacobianPosition(f, local, J);
        return J;
      });
      Eigen::MatrixXd Hv = Eigen::MatrixXd::Zero(sc.numQ(), sc.numQ());
      geometry::addVectorHessian(s, f, local, lam, Hv);
      const Eigen::MatrixXd Fv = differenced(sc, q, lam, [&](const SceneState& t) {
        Eigen::MatrixXd J;
        t.jacobianVector(f, local, J);
        return J;
      });
      Eigen::MatrixXd Hq = Eigen::MatrixXd::Zero(sc.numQ(), sc.numQ());
      geometry::addQuaternionHessian(s, f, lam4, Hq);
      const Eigen::MatrixXd Fq = differenced(sc, q, lam4, [&](const SceneState& t) {
        Eigen::MatrixXd J;
        t.jacobianQuaternion(f, J);
        return J;
      });
      Eigen::MatrixXd Hr = Eigen::MatrixXd::Zero(sc.numQ(), sc.numQ());
      geometry::addRelativePositionHessian(s, other, f, lam, Hr, local);
      const Eigen::MatrixXd Fr = differenced(sc, q, lam, [&](const SceneState& t) {
        Eigen::MatrixXd J;
        t.relativePosition(other, f, &J, local);
        return J;
      });
      const std::pair<const Eigen::MatrixXd*, const Eigen::MatrixXd*> pairs[] = {
          {&Hp, &Fp}, {&Hv, &Fv}, {&Hq, &Fq}, {&Hr, &Fr}};
      const char* what[] = {"point", "vector", "quaternion", "relative position"};
      for (int k = 0; k < 4; ++k) {
        const double scale = std::max(1.0, maxAbs(*pairs[k].second));
        EXPECT_LT(maxAbs(*pairs[k].first - *pairs[k].second), 1e-6 * scale)
            << what[k] << " of " << name << " trial " << trial;
        EXPECT_GT(maxAbs(*pairs[k].second), 1e-3) << what[k] << " of " << name;  // not vacuous
        EXPECT_LT(maxAbs(*pairs[k].first - pairs[k].first->transpose()), 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4 * 5 * 4);
}

/// A sphere, a capsule and two boxes (rounded and sharp): every kind of witness feature.
std::vector<geometry::Shape> witnessShapes() {
  using geometry::Shape;
  return {Shape::sphere(0.05), Shape::capsule(0.2, 0.03),
          Shape::ssBox(Eigen::Vector3d(0.3, 0.2, 0.1), 0.02),
          Shape::ssBox(Eigen::Vector3d(0.1, 0.1, 0.1), 0.0)};
}

/// Frames "a" (0) and "b" (1) with the two shapes, on free joints from the world at random
/// poses within 0.4 m of the origin (quaternion entries of random norm).
geometry::Scene randomPair(const geometry::Shape& sa, const geometry::Shape& sb,
                           std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  geometry::Scene sc;
  geometry::Frame fa, fb;
  fa.name = "a";
  fa.shape = sa;
  fb.name = "b";
  fb.shape = sb;
  fa.joint.type = fb.joint.type = geometry::JointType::kFree;
  fa.joint.setUnlimited();
  fb.joint.setUnlimited();
  Eigen::VectorXd qa(7), qb(7);
  qa << 0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng), u(rng), u(rng), u(rng), u(rng);
  qb << 0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng), u(rng), u(rng), u(rng), u(rng);
  sc.addFrame(fa, qa);
  sc.addFrame(fb, qb);
  return sc;
}

/// Calls f(ia, ib, scene, state, distance) for 25 random poses of every ordered pair of
/// witnessShapes() whose shapes are at least 1 cm apart (frames a = 0, b = 1).
template <class F>
void forSeparatedPairs(unsigned seed, F f) {
  const std::vector<geometry::Shape> shapes = witnessShapes();
  std::mt19937 rng(seed);
  for (size_t ia = 0; ia < shapes.size(); ++ia)
    for (size_t ib = 0; ib < shapes.size(); ++ib)
      for (int trial = 0; trial < 25; ++trial) {
        const geometry::Scene sc = randomPair(shapes[ia], shapes[ib], rng);
        const SceneState s(sc);
        const collision::DistanceResult r = collision::frameDistance(s, 0, 1);
        if (r.distance >= 0.01) f(ia, ib, sc, s, r);
      }
}

/// Two shapes on free joints from the world at random poses, or touching.
TEST(DistanceHessian, MatchesDifferencedDistanceJacobiansForEveryWitnessFeature) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::map<collision::WitnessCase, int> cases;
  int compared = 0, failed = 0, normals = 0, normalsFailed = 0;
  forSeparatedPairs(12, [&](size_t, size_t, const geometry::Scene& sc, const SceneState& s,
                            const collision::DistanceResult& r) {
    const int a = 0, b = 1;
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(14, 14);
    const collision::WitnessCase kase = collision::addDistanceHessian(s, a, b, r, 1.0, H);
    ++cases[kase];
    if (kase != collision::WitnessCase::kExact) return;
    const Eigen::MatrixXd F =
        differenced(sc, s.q(), Eigen::VectorXd::Ones(1), [&](const SceneState& t) {
          Eigen::MatrixXd J;
          collision::distanceJacobian(t, a, b, collision::frameDistance(t, a, b), J);
          return J;
        });
    ++compared;
    if (maxAbs(H - F) > 1e-4 * std::max(1.0, maxAbs(F))) ++failed;
    // The contact normal where it has a closed form (vertex-vertex, vertex-face).
    const Eigen::Vector3d mu(u(rng), u(rng), u(rng));
    Eigen::MatrixXd Hn = Eigen::MatrixXd::Zero(14, 14), Jn;
    if (!collision::addNormalHessian(s, a, b, r, mu, 1.0, Hn, Jn)) return;
    ++normals;
    const Eigen::MatrixXd Fj =
        differenced(sc, s.q(), Eigen::Vector3d::UnitX(), [&](const SceneState& t) {
          return Eigen::MatrixXd(collision::frameDistance(t, a, b).normal);
        });
    const Eigen::MatrixXd Fn = differenced(sc, s.q(), mu, [&](const SceneState& t) {
      Eigen::MatrixXd H0 = Eigen::MatrixXd::Zero(14, 14), J;
      if (!collision::addNormalHessian(t, a, b, collision::frameDistance(t, a, b), mu, 1.0, H0, J))
        J.setConstant(3, 14, 1e9);
      return J;
    });
    Eigen::MatrixXd Jn1 = Eigen::MatrixXd::Zero(1, 14);
    Jn1.row(0) = Fj.row(0);  // d n_x / dq, differenced
    const bool jOk = maxAbs(Jn.row(0) - Jn1) < 1e-5 * std::max(1.0, maxAbs(Jn1));
    if (!jOk || maxAbs(Hn - Fn) > 1e-4 * std::max(1.0, maxAbs(Fn))) ++normalsFailed;
  });
  // Random poses give vertex-face, edge-edge, vertex-edge and vertex-vertex witnesses;
  // a difference step that crosses a feature boundary may fail (rarely).
  EXPECT_GT(compared, 200);
  EXPECT_LE(failed, compared / 50) << failed << " of " << compared;
  EXPECT_EQ(cases[collision::WitnessCase::kUnsupported], 0);
  EXPECT_GT(normals, 60);
  EXPECT_LE(normalsFailed, normals / 25) << normalsFailed << " of " << normals;
}

/// The contact normal's closed-form Jacobian (impulse and push rows) for every witness of
/// sphere, capsule and box cores, against central differences of the normals of distance
/// queries: vertex-vertex and vertex-face (where addNormalHessian agrees), and the edge
/// witnesses that only the closed form of the flats covers.
TEST(ContactNormalJacobian, MatchesDifferencedNormalsForEveryWitnessFeature) {
  int compared = 0, failed = 0, edges = 0, agreed = 0;
  forSeparatedPairs(5, [&](size_t ia, size_t ib, const geometry::Scene& sc, const SceneState& s,
                           const collision::DistanceResult& r) {
    const int a = 0, b = 1;
    Eigen::MatrixXd Jn;
    ASSERT_TRUE(collision::contactNormalJacobian(s, a, b, r, Jn)) << ia << " " << ib;
    ASSERT_EQ(Jn.rows(), 3);
    ASSERT_EQ(Jn.cols(), 14);
    Eigen::MatrixXd F(3, 14);
    SceneState t(sc);
    for (int j = 0; j < 14; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd qp = s.q(), qm = s.q();
      qp[j] += h;
      qm[j] -= h;
      t.setQ(qp);
      const Eigen::Vector3d np = collision::frameDistance(t, a, b).normal;
      t.setQ(qm);
      F.col(j) = (np - collision::frameDistance(t, a, b).normal) / (2 * h);
    }
    ++compared;
    if (maxAbs(Jn - F) > 1e-5 * std::max(1.0, maxAbs(F))) ++failed;
    Eigen::MatrixXd Hn = Eigen::MatrixXd::Zero(14, 14), Jv;
    if (collision::addNormalHessian(s, a, b, r, Eigen::Vector3d::UnitX(), 1.0, Hn, Jv)) {
      if (maxAbs(Jv - Jn) < 1e-9 * std::max(1.0, maxAbs(Jn))) ++agreed;
    } else {
      ++edges;
    }
  });
  EXPECT_GT(compared, 300);
  EXPECT_LE(failed, compared / 50) << failed << " of " << compared;
  EXPECT_GT(edges, 60) << edges << " of " << compared;
  EXPECT_EQ(agreed, compared - edges);
}

TEST(DistanceHessian, FaceOnFaceUsesThePieceThroughTheWitness) {
  using geometry::Shape;
  geometry::Scene sc;
  geometry::Frame fa, fb;
  fa.name = "a";
  fa.shape = Shape::ssBox(Eigen::Vector3d(0.1, 0.1, 0.1), 0.01);
  fb.name = "b";
  fb.shape = Shape::ssBox(Eigen::Vector3d(0.5, 0.5, 0.1), 0.01);
  fa.joint.type = geometry::JointType::kFree;
  fa.joint.setUnlimited();
  Eigen::VectorXd qa(7);
  qa << 0.05, 0.02, 0.2, 1, 0, 0, 0;  // resting flat 0.1 m above b's top face
  const int a = sc.addFrame(fa, qa), b = sc.addFrame(fb);
  SceneState s(sc);
  const collision::DistanceResult r = collision::frameDistance(s, a, b);
  EXPECT_NEAR(r.distance, 0.1, 1e-9);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(7, 7);
  EXPECT_EQ(collision::addDistanceHessian(s, a, b, r, 1.0, H), collision::WitnessCase::kPiece);
  // Translations do not bend a plane distance; the piece is d = n_b . (p - p_b) with the
  // witness p fixed on a, so tilting a about an axis through its centre lowers a corner.
  EXPECT_LT(maxAbs(H.topLeftCorner(3, 3)), 1e-12);
  EXPECT_GT(maxAbs(H.bottomRightCorner(4, 4)), 1e-3);
}

// ---- Features in built programs ----

struct ProgramCase {
  std::string name;
  geometry::Scene scene;
  Skeleton skeleton;
};

SkeletonStep push(const std::string& pusher, const std::string& object,
                  const std::string& support) {
  return {"push",
          {pusher, object, support},
          {effect(Predicate::kPush, {pusher, object, support}, true)}};
}

std::vector<ProgramCase> programCases() {
  std::vector<ProgramCase> out;
  const SceneSpec tray = with({&SceneSpec::tray});
  const SceneSpec two = with({&SceneSpec::secondBall});
  const SceneSpec throwSpec = with({&SceneSpec::target});
  const SceneSpec slideGoal = with({&SceneSpec::secondBall, &SceneSpec::goalBlock});
  out.push_back({"arm graspPlace",
                 armScene(tray),
                 {{grasp("gripper", "ball"), place("gripper", "ball", "tray")}}});
  out.push_back(
      {"arm throwLand",
       armScene(throwSpec),
       {{grasp("gripper", "ball"), throwStep("gripper", "ball"), land("ball", "target")}}});
  out.push_back({"arm throwFlyAcross",
                 armScene(with({&SceneSpec::secondBall, &SceneSpec::target})),
                 {{grasp("gripper", "ball"), throwStep("gripper", "ball"), grasp("gripper", "ball2"),
                   land("ball", "target")}}});
  out.push_back(
      {"arm hitSlideLand",
       armScene(slideGoal),
       {{grasp("gripper", "ball"), hitSlide("ball", "ball2", "table"), land("ball2", "goal")}}});
  out.push_back(
      {"arm push", armScene(two), {{grasp("gripper", "ball"), push("ball", "ball2", "table")}}});
  out.push_back({"two-arm graspPlace",
                 io::loadScene(std::string(CORVID_SOURCE_DIR) +
                               "/tests/pathopt/scenes/two_arm_grasp_place.yaml"),
                 {{grasp("gripperR", "box"), place("gripperR", "box", "tray")}}});
  const char* balls[] = {"redBall", "redBall", "redBall", "blueBall", "blueBall", "redBall"};
  const char* sticks[] = {"stick", "stick", "stick1", "stick", "box", "stick"};
  for (int p = 1; p <= 6; ++p) {
    const std::string dir =
        std::string(CORVID_SOURCE_DIR) + "/problems/rss18/p" + std::to_string(p);
    const geometry::Scene sc = io::loadScene(dir + "/scene.yaml");
    const std::string ball = balls[p - 1], stick = sticks[p - 1];
    out.push_back({"p" + std::to_string(p) + " graspPlace",
                   sc,
                   {{grasp("gripperR", stick), place("gripperR", stick, "table")}}});
    out.push_back({"p" + std::to_string(p) + " throw",
                   sc,
                   {{grasp("gripperL", ball), throwStep("gripperL", ball), land(ball, "table")}}});
    out.push_back({"p" + std::to_string(p) + " hit",
                   sc,
                   {{grasp("gripperR", stick), hit(stick, ball), land(ball, "table")}}});
  }
  return out;
}

/// Feature class of a term from its name ("touch:a,b@3" -> "touch").
std::string kindOf(const std::string& name) { return name.substr(0, name.find_first_of(":@")); }

struct Tally {
  std::map<std::string, int> exact, numericOnly, skippedKinked;
  int failures = 0;
};

/// Every term with curvature: exact curvature (where offered) against central differences
/// of J^T w over its declared columns, w random.
void checkCurvature(const PathProblem& pp, const Eigen::VectorXd& x, const std::string& where,
                    std::mt19937& rng, Tally& tally) {
  std::uniform_real_distribution<double> u(-1, 1);
  for (const auto& bt : pp.problem().terms()) {
    const auto* term = dynamic_cast<const internal::PathTerm*>(bt.term.get());
    if (!term || !term->hasCurvature() || term->isLinear()) continue;
    const int m = term->dimension(), nv = static_cast<int>(term->variables().size());
    Eigen::VectorXd w(m);
    for (int i = 0; i < m; ++i) w[i] = u(rng);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
    const std::string kind = kindOf(term->name());
    if (!term->addExactCurvature(x, w, H)) {
      ++tally.numericOnly[kind];
      continue;
    }
    std::set<int> cols;
    for (auto [r, c] : term->pattern()) cols.insert(c);
    auto differencedAt = [&](double h) {
      Eigen::MatrixXd F = Eigen::MatrixXd::Zero(nv, nv);
      Eigen::VectorXd v(m);
      for (int c : cols) {
        Eigen::VectorXd xp = x, xm = x;
        xp[term->variables()[c]] += h;
        xm[term->variables()[c]] -= h;
        Eigen::MatrixXd Jp = Eigen::MatrixXd::Zero(m, nv), Jm = Eigen::MatrixXd::Zero(m, nv);
        term->evaluate(xp, v, Jp);
        term->evaluate(xm, v, Jm);
        F.col(c) = (Jp - Jm).transpose() * w / (2 * h);
      }
      return F;
    };
    // Impulse and push-normal Jacobians take the normal's derivative by differences of the
    // distance query themselves: difference those with a coarser step and bound.
    const bool normalKind = kind == "impulse" || kind == "pushAlign" || kind == "pushSide";
    const double h = normalKind ? 2e-5 : 1e-6;
    const Eigen::MatrixXd F = differencedAt(h);
    const double scale = std::max(1.0, maxAbs(F)), tol = normalKind ? 1e-3 : 1e-4;
    // Entry-wise, so that small cross terms (e.g. impulse magnitude x joints) are checked
    // too, not only against the largest entry.
    const Eigen::MatrixXd bound = tol * (F.cwiseAbs().array() + 0.01 * scale).matrix();
    auto ratio = [&](const Eigen::MatrixXd& A) {
      return ((A - F).cwiseAbs().array() / bound.array()).maxCoeff();
    };
    // The difference quotient is a reference only where it converges: a distance whose
    // witness feature changes within the step (a witness on a feature boundary, parallel
    // faces) is not twice differentiable there and its quotient grows like 1/h.
    if (ratio(differencedAt(h / 4)) > 0.5) {
      ++tally.skippedKinked[kind];
      continue;
    }
    ++tally.exact[kind];
    const double err = ratio(H);
    if (err > 1.0) {
      ++tally.failures;
      ADD_FAILURE() << where << " " << term->name() << ": |exact - differenced| is " << err
                    << " times the bound (largest entry " << scale << ")";
    }
  }
}

TEST(FeatureCurvature, ExactCurvatureMatchesDifferencedJacobiansAtRandomAndSolvedPoints) {
  Tally tally;
  std::mt19937 rng(5);
  int built = 0;
  for (const ProgramCase& c : programCases()) {
    PathOptions o;
    o.slicesPerPhase = 4;
    try {
      PathProblem p2(c.scene, c.skeleton, BoundLevel::kSequence, o);
      ++built;
      std::uniform_real_distribution<double> u(-0.05, 0.05);
      Eigen::VectorXd xr = p2.initialGuess();
      for (int i = 0; i < xr.size(); ++i) xr[i] += u(rng);
      checkCurvature(p2, xr, c.name + " P2 random", rng, tally);
      optim::SolverOptions so = o.solver;
      so.maxIterations = 40;
      const optim::SolverResult s2 = optim::solve(p2.problem(), p2.initialGuess(), so);
      checkCurvature(p2, s2.x, c.name + " P2 solved", rng, tally);
      PathProblem p3(c.scene, c.skeleton, BoundLevel::kPath, o, &p2, &s2.x);
      checkCurvature(p3, p3.initialGuess(), c.name + " P3 from P2", rng, tally);
    } catch (const std::invalid_argument& e) {
      ADD_FAILURE() << c.name << ": " << e.what();
    }
  }
  EXPECT_EQ(built, static_cast<int>(programCases().size()));
  EXPECT_EQ(tally.failures, 0);
  // Every feature with an exact form was compared (a tally of zero would make this vacuous).
  for (const char* kind :
       {"quatNorm", "relHold", "posHold", "rotHold", "zeroAcc", "gravity", "flight", "slide",
        "touch", "collision", "inside", "above", "pushLine", "pushForward"})
    EXPECT_GT(tally.exact[kind], 0) << kind;
  // Impulse and push-normal rows are exact where the contact normal is (vertex-vertex or
  // vertex-face witnesses) and differenced elsewhere.
  for (const char* kind : {"impulse", "pushAlign", "pushSide"})
    EXPECT_GT(tally.exact[kind], 0) << kind;
  std::string summary;
  for (const auto& [k, n] : tally.exact)
    summary +=
        k + " " + std::to_string(n) + " (kinked " + std::to_string(tally.skippedKinked[k]) + "), ";
  for (const auto& [k, n] : tally.numericOnly)
    summary += k + " numeric " + std::to_string(n) + ", ";
  RecordProperty("tally", summary);
  std::cout << "[ curvature ] " << summary << "\n";
}

// The benchmark's P3 at 20 slices per phase: with the exact curvature Ipopt cycled with
// period 8 (a full step that breaks the box-corner contact, small steps back) until the
// iteration limit; the long-cycle damping breaks that cycle.
TEST(FeatureCurvature, ExactCurvatureWithLongCycleDampingSolvesTheTwoArmPath) {
  const geometry::Scene scene = io::loadScene(std::string(CORVID_SOURCE_DIR) +
                                              "/tests/pathopt/scenes/two_arm_grasp_place.yaml");
  const Skeleton sk{{grasp("gripperR", "box"), place("gripperR", "box", "tray")}};
  PathOptions o;
  o.analyticCurvature = true;
  o.solver.longCycleDamping = true;
  o.curvatureFallback = false;
  const BoundResult p2 = solveBound(scene, sk, BoundLevel::kSequence, o);
  ASSERT_TRUE(p2.feasible) << p2.briefReport();
  const BoundResult p3 = solveBound(scene, sk, BoundLevel::kPath, o, &p2);
  ASSERT_TRUE(p3.feasible) << p3.briefReport();
  EXPECT_LT(p3.iterations, 150) << p3.briefReport();
  // 151.0 until session 12; with the released box exempt from the hand one slice longer the
  // hand leaves it on a cheaper path (148.8, 89 iterations); with the angular switch rule
  // the hand may not turn as it grasps and places the box (182.2, 20 iterations).
  EXPECT_NEAR(p3.cost, 182.2, 0.5);
}

}  // namespace
}  // namespace corvid::pathopt
