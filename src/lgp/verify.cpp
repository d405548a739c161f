#include "lgp/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

#include "geometry/inertia.hpp"

namespace corvid::lgp {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Vector3d pos(const Pose& p) { return Vector3d(p[0], p[1], p[2]); }
Quaterniond rot(const Pose& p) { return Quaterniond(p[3], p[4], p[5], p[6]).normalized(); }

/// The convex core of a sphere-swept shape, in local coordinates.
struct Core {
  enum Kind { kPoint, kSegment, kBox, kCylinder, kUnsupported } kind = kPoint;
  Vector3d half = Vector3d::Zero();  ///< box half extents; segment: z half length;
                                     ///< cylinder: (radius, radius, half height)
};

Core coreOf(const TrajectoryFrame& f) {
  Core c;
  auto sz = [&](int i) { return i < static_cast<int>(f.size.size()) ? f.size[i] : 0.0; };
  if (f.shape == "sphere") {
    c.kind = Core::kPoint;
  } else if (f.shape == "ssBox" || f.shape == "box") {
    c.kind = Core::kBox;
    c.half = Vector3d(std::max(0.0, sz(0) / 2 - f.radius), std::max(0.0, sz(1) / 2 - f.radius),
                      std::max(0.0, sz(2) / 2 - f.radius));
  } else if (f.shape == "capsule") {
    c.kind = Core::kSegment;
    double length = f.size.size() >= 3 ? sz(2) : sz(0);
    c.half = Vector3d(0, 0, std::max(0.0, length / 2 - f.radius));
  } else if (f.shape == "cylinder") {
    c.kind = Core::kCylinder;
    double r = std::max(0.0, sz(0) / 2 - f.radius);
    c.half = Vector3d(r, r, std::max(0.0, sz(2) / 2 - f.radius));
  } else {
    c.kind = Core::kUnsupported;
  }
  return c;
}

Vector3d projectLocal(const Core& c, const Vector3d& p) {
  switch (c.kind) {
    case Core::kPoint: return Vector3d::Zero();
    case Core::kSegment: return Vector3d(0, 0, std::clamp(p.z(), -c.half.z(), c.half.z()));
    case Core::kBox:
      return Vector3d(std::clamp(p.x(), -c.half.x(), c.half.x()),
                      std::clamp(p.y(), -c.half.y(), c.half.y()),
                      std::clamp(p.z(), -c.half.z(), c.half.z()));
    case Core::kCylinder: {
      Vector3d q(p.x(), p.y(), 0);
      double n = q.norm();
      if (n > c.half.x()) q *= c.half.x() / n;
      q.z() = std::clamp(p.z(), -c.half.z(), c.half.z());
      return q;
    }
    case Core::kUnsupported: break;
  }
  return p;
}

Vector3d projectWorld(const Core& c, const Pose& pose, const Vector3d& p) {
  Quaterniond q = rot(pose);
  Vector3d t = pos(pose);
  return t + q * projectLocal(c, q.conjugate() * (p - t));
}

geometry::ShapeType shapeTypeOf(const std::string& name) {
  using geometry::ShapeType;
  if (name == "sphere") return ShapeType::kSphere;
  if (name == "capsule") return ShapeType::kCapsule;
  if (name == "cylinder") return ShapeType::kCylinder;
  if (name == "mesh") return ShapeType::kConvexMesh;
  if (name == "ssBox" || name == "box") return ShapeType::kSsBox;
  return ShapeType::kNone;
}

bool isSwitch(pathopt::Predicate p) {
  using P = pathopt::Predicate;
  return p == P::kStaFree || p == P::kStaOn || p == P::kDynFree || p == P::kDynOn ||
         p == P::kPush;
}

std::string at(const std::string& frame, int slice) {
  return frame + " at slice " + std::to_string(slice);
}

void update(CheckResult& c, double value, const std::string& where) {
  ++c.count;
  if (c.count == 1 || value > c.worst) {
    c.worst = value;
    c.where = where;
  }
}

std::string modeParent(const std::string& mode, const char* prefix) {
  std::string p = prefix;
  if (mode.compare(0, p.size(), p) != 0) return {};
  return mode.substr(p.size());
}

}  // namespace

namespace {

/// Closest points x (on a's core) and y (on b's core); false for unsupported shapes.
bool closestCorePoints(const TrajectoryFrame& a, const Pose& pa, const TrajectoryFrame& b,
                       const Pose& pb, Vector3d& xOut, Vector3d& yOut) {
  Core ca = coreOf(a), cb = coreOf(b);
  if (ca.kind == Core::kUnsupported || cb.kind == Core::kUnsupported) return false;
  // Alternating projections between the two convex cores converge to a closest pair when
  // they are disjoint and to a common point when they overlap.
  Vector3d x = pos(pa);
  Vector3d y = projectWorld(cb, pb, x);
  for (int i = 0; i < 200; ++i) {
    Vector3d xn = projectWorld(ca, pa, y);
    Vector3d yn = projectWorld(cb, pb, xn);
    double moved = (xn - x).norm() + (yn - y).norm();
    x = xn;
    y = yn;
    if (moved < 1e-10) break;
  }
  xOut = x;
  yOut = y;
  return true;
}

}  // namespace

double frameSignedDistance(const TrajectoryFrame& a, const Pose& pa, const TrajectoryFrame& b,
                           const Pose& pb) {
  Vector3d x, y;
  if (!closestCorePoints(a, pa, b, pb, x, y)) return std::numeric_limits<double>::infinity();
  return (x - y).norm() - a.radius - b.radius;
}

std::vector<CheckResult> verifyTrajectory(const Trajectory& t, const VerifyTolerances& tol) {
  const double dt = t.dt;
  const Vector3d g(t.gravity[0], t.gravity[1], t.gravity[2]);
  std::map<std::string, const TrajectoryFrame*> byName;
  for (const auto& f : t.frames) byName[f.name] = &f;
  auto poseOf = [&](const std::string& name, int s) -> const Pose* {
    auto it = byName.find(name);
    if (it == byName.end() || s < 0 || s >= t.slices) return nullptr;
    return &it->second->poses[s];
  };

  // Rigid bodies. A frame's body is the frame and the frames held stable on it at slices
  // k - 1 and k (a hook's tip); a striking part belongs to the body it is stable on, up to
  // the first frame that is not stable on another movable frame.
  auto partsOf = [&](const TrajectoryFrame& f, int k) {
    std::vector<const TrajectoryFrame*> parts{&f};
    for (const auto& g : t.frames)
      if (&g != &f && !g.modes.empty() && k >= 1 && g.modes[k] == "stable:" + f.name &&
          g.modes[k - 1] == g.modes[k])
        parts.push_back(&g);
    return parts;
  };
  auto rootOf = [&](const TrajectoryFrame* f, int k) {
    for (int depth = 0; depth < 16 && !f->modes.empty(); ++depth) {
      auto it = byName.find(modeParent(f->modes[k], "stable:"));
      if (it == byName.end() || it->second->modes.empty()) break;
      f = it->second;
    }
    return f;
  };
  using Parts = std::vector<const TrajectoryFrame*>;
  auto massOf = [](const Parts& parts) {
    double m = 0;
    for (const auto* g : parts) m += g->mass;
    return m;
  };
  // Centre of mass at slice k (each frame's mass at its origin; the first frame's origin
  // for a massless body).
  auto centreOf = [&](const Parts& parts, int k) {
    const double m = massOf(parts);
    if (!(m > 0)) return pos(parts.front()->poses[k]);
    Vector3d c = Vector3d::Zero();
    for (const auto* g : parts) c += g->mass * pos(g->poses[k]);
    return Vector3d(c / m);
  };
  auto dvOf = [&](const Parts& parts, int k) {
    return Vector3d(((centreOf(parts, k) - centreOf(parts, k - 1)) -
                     (centreOf(parts, k - 1) - centreOf(parts, k - 2))) / dt);
  };
  // Moment of inertia about the axis z through the centre of mass at slice k.
  auto inertiaOf = [&](const Parts& parts, int k, const Vector3d& z) {
    std::vector<geometry::MassPart> mp;
    for (const auto* g : parts) {
      if (!(g->mass > 0)) continue;
      Vector3d size = Vector3d::Zero();
      for (int i = 0; i < 3 && i < static_cast<int>(g->size.size()); ++i) size[i] = g->size[i];
      if (g->shape == "sphere" && g->size.size() < 3) size.setConstant(2 * g->radius);
      mp.push_back({g->mass, pos(g->poses[k]), rot(g->poses[k]).toRotationMatrix(),
                    geometry::shapeInertia(shapeTypeOf(g->shape), size, g->mass)});
    }
    return mp.empty() ? 0.0 : z.dot(geometry::combineParts(mp).inertia * z);
  };
  // Spin about z over slices k-1..k (rad/s): 2 z . vec(R_k R_{k-1}^-1) / dt.
  auto spinOf = [&](const TrajectoryFrame& f, int k, const Vector3d& z) {
    Quaterniond q = rot(f.poses[k]) * rot(f.poses[k - 1]).conjugate();
    if (q.w() < 0) q.coeffs() *= -1;
    return 2 * z.dot(q.vec()) / dt;
  };
  auto supportNormal = [&](const std::string& support, int k) -> Vector3d {
    const Pose* ps = poseOf(support, k);
    return ps ? Vector3d(rot(*ps) * Vector3d::UnitZ()) : Vector3d::UnitZ();
  };

  // Slices at which a frame switches or exchanges an impulse: the laws of motion do not
  // hold across them.
  std::map<std::string, std::set<int>> eventSlices;
  struct Impulse { std::string a, b; int slice; };
  std::vector<Impulse> impulses;
  std::map<int, std::set<std::pair<std::string, std::string>>> contacts;
  for (const auto& s : t.skeleton) {
    for (const auto& e : s.effects) {
      if (isSwitch(e.predicate)) {
        std::size_t k = e.predicate == pathopt::Predicate::kDynFree ? 0 : 1;
        if (k < e.frames.size()) eventSlices[e.frames[k]].insert(s.slice);
      }
      if (e.predicate == pathopt::Predicate::kImpulse && e.frames.size() == 2) {
        // The exchange is the velocity change into the impulse slice, (p_s - p_{s-1}) -
        // (p_{s-1} - p_{s-2}), as the path optimiser models it: the central second
        // difference at s - 1 is the exchange, not free flight.
        impulses.push_back({e.frames[0], e.frames[1], s.slice});
        for (int d : {-1, 0}) {
          eventSlices[e.frames[0]].insert(s.slice + d);
          eventSlices[e.frames[1]].insert(s.slice + d);
          // The body a striking part belongs to (a sliding hook whose tip strikes).
          auto ia = byName.find(e.frames[0]);
          if (ia != byName.end() && s.slice >= 1 && s.slice < t.slices)
            eventSlices[rootOf(ia->second, s.slice - 1)->name].insert(s.slice + d);
        }
      }
      if ((e.predicate == pathopt::Predicate::kTouch || e.predicate == pathopt::Predicate::kImpulse ||
           e.predicate == pathopt::Predicate::kPush || e.predicate == pathopt::Predicate::kInside) &&
          e.frames.size() >= 2) {
        for (int d = -1; d <= 1; ++d) {
          contacts[s.slice + d].insert({e.frames[0], e.frames[1]});
          contacts[s.slice + d].insert({e.frames[1], e.frames[0]});
        }
      }
    }
  }
  auto quiet = [&](const std::string& f, int s) {
    auto it = eventSlices.find(f);
    return it == eventSlices.end() || !it->second.count(s);
  };

  CheckResult flight{"free flight", "m/s^2", 0, tol.acceleration, 0, ""};
  CheckResult rigidP{"stable position", "m", 0, tol.rigidPosition, 0, ""};
  CheckResult rigidR{"stable rotation", "rad", 0, tol.rigidAngle, 0, ""};
  CheckResult planar{"planar slide/push", "m", 0, tol.planar, 0, ""};
  CheckResult slideAcc{"slide velocity", "m/s^2", 0, tol.acceleration, 0, ""};
  // The spin's change at the body's radius of gyration: a tangential acceleration.
  CheckResult slideSpin{"slide spin", "m/s^2", 0, tol.acceleration, 0, ""};
  CheckResult moment{"impulse moment", "m", 0, tol.impulseMoment, 0, ""};
  CheckResult strikerSpin{"striker spin", "m/s", 0, tol.strikerSpin, 0, ""};
  CheckResult line{"push line", "m", 0, tol.line, 0, ""};
  CheckResult momentum{"impulse momentum", "kg m/s", 0, tol.momentum, 0, ""};
  CheckResult penetration{"interpenetration", "m", 0, tol.penetration, 0, ""};
  CheckResult restitution{"impulse restitution", "m/s", 0, tol.restitution, 0, ""};
  CheckResult direction{"impulse direction", "m/s", 0, tol.restitution, 0, ""};
  CheckResult pushNormal{"push normal", "rad", 0, tol.pushAngle, 0, ""};
  CheckResult switchV{"switch velocity", "m/s", 0, tol.switchVelocity, 0, ""};
  CheckResult switchW{"switch angular velocity", "rad/s", 0, tol.switchAngularVelocity, 0, ""};
  auto exchanges = [&](const std::string& f, int s) {
    for (const auto& im : impulses)
      if (im.slice == s && (im.a == f || im.b == f)) return true;
    return false;
  };

  for (const auto& f : t.frames) {
    if (f.modes.empty()) continue;
    for (int s = 0; s < t.slices; ++s) {
      const std::string& m = f.modes[s];
      bool prevSame = s > 0 && f.modes[s - 1] == m;
      bool nextSame = s + 1 < t.slices && f.modes[s + 1] == m;
      if (m == "free" && prevSame && nextSame && quiet(f.name, s)) {
        Vector3d a = (pos(f.poses[s + 1]) - 2 * pos(f.poses[s]) + pos(f.poses[s - 1])) / (dt * dt);
        update(flight, (a - g).norm(), at(f.name, s));
      }
      std::string parent = modeParent(m, "stable:");
      if (!parent.empty() && prevSame) {
        const Pose* p0 = poseOf(parent, s - 1);
        const Pose* p1 = poseOf(parent, s);
        if (p0 && p1) {
          Vector3d r0 = rot(*p0).conjugate() * (pos(f.poses[s - 1]) - pos(*p0));
          Vector3d r1 = rot(*p1).conjugate() * (pos(f.poses[s]) - pos(*p1));
          Quaterniond q0 = rot(*p0).conjugate() * rot(f.poses[s - 1]);
          Quaterniond q1 = rot(*p1).conjugate() * rot(f.poses[s]);
          update(rigidP, (r1 - r0).norm(), at(f.name, s));
          update(rigidR, q0.angularDistance(q1), at(f.name, s));
        }
      }
      // From one stable relation to another (a grasp, a handover, a place) the object's
      // velocity and angular velocity carry on across the switch slice: (p_s - p_{s-1}) -
      // (p_{s-1} - p_{s-2}) over dt, and the same for the world rotation increments. A
      // landing starts from flight or a slide and exchanges an impulse with its support.
      if (!parent.empty() && s >= 2 && !prevSame && !modeParent(f.modes[s - 1], "stable:").empty() &&
          !exchanges(f.name, s)) {
        const Vector3d dv = ((pos(f.poses[s]) - pos(f.poses[s - 1])) -
                             (pos(f.poses[s - 1]) - pos(f.poses[s - 2]))) / dt;
        auto turn = [&](int k) {
          Quaterniond q = rot(f.poses[k]) * rot(f.poses[k - 1]).conjugate();
          if (q.w() < 0) q.coeffs() *= -1;
          return Vector3d(2 * q.vec() / dt);
        };
        update(switchV, dv.norm(), at(f.name, s));
        update(switchW, (turn(s) - turn(s - 1)).norm(), at(f.name, s));
      }
      std::string support = modeParent(m, "slide:");
      bool pushing = support.empty() && !(support = modeParent(m, "push:")).empty();
      if (!support.empty() && prevSame) {
        const Pose* p0 = poseOf(support, s - 1);
        const Pose* p1 = poseOf(support, s);
        if (p0 && p1) {
          Vector3d r0 = rot(*p0).conjugate() * (pos(f.poses[s - 1]) - pos(*p0));
          Vector3d r1 = rot(*p1).conjugate() * (pos(f.poses[s]) - pos(*p1));
          update(planar, std::abs(r1.z() - r0.z()), at(f.name, s));
          if (!pushing && nextSame && quiet(f.name, s)) {
            // Frictionless sliding: the centre of mass keeps its velocity in the plane and
            // the body its spin about the support's normal.
            const Parts parts = partsOf(f, s);
            const Pose* p2 = poseOf(support, s + 1);
            auto rel = [&](const Pose& ps, int k) {
              return Vector3d(rot(ps).conjugate() * (centreOf(parts, k) - pos(ps)));
            };
            const Vector3d c0 = rel(*p0, s - 1), c1 = rel(*p1, s), c2 = rel(*p2, s + 1);
            update(slideAcc, ((c2 - 2 * c1 + c0) / (dt * dt)).norm(), at(f.name, s));
            const Vector3d z = supportNormal(support, s);
            const double m = massOf(parts), I = inertiaOf(parts, s, z);
            const double gyration = m > 0 && I > 0 ? std::sqrt(I / m) : 0.0;
            update(slideSpin, gyration * std::abs(spinOf(f, s + 1, z) - spinOf(f, s, z)) / dt,
                   at(f.name, s));
          }
        }
      }
    }
    // Each push phase: distance of the positions from the line through its end points.
    for (int s = 0; s < t.slices;) {
      if (modeParent(f.modes[s], "push:").empty()) {
        ++s;
        continue;
      }
      int e = s;
      while (e + 1 < t.slices && f.modes[e + 1] == f.modes[s]) ++e;
      Vector3d a = pos(f.poses[s]), b = pos(f.poses[e]);
      Vector3d d = b - a;
      for (int k = s; k <= e; ++k) {
        Vector3d v = pos(f.poses[k]) - a;
        double off = d.norm() > 1e-12 ? (v - d * (v.dot(d) / d.squaredNorm())).norm() : v.norm();
        update(line, off, at(f.name, k));
      }
      s = e + 1;
    }
  }

  // Each push: at every slice of its phase, the contact normal (object to pusher) within
  // the cone about the backward direction of the push's line.
  for (const auto& step : t.skeleton)
    for (const auto& e : step.effects) {
      if (e.predicate != pathopt::Predicate::kPush || e.frames.size() < 2) continue;
      auto ix = byName.find(e.frames[0]), iy = byName.find(e.frames[1]);
      if (ix == byName.end() || iy == byName.end() || iy->second->modes.empty()) continue;
      const TrajectoryFrame& X = *ix->second;
      const TrajectoryFrame& Y = *iy->second;
      int s0 = step.slice, s1 = step.slice;
      if (s0 < 0 || s0 >= t.slices || modeParent(Y.modes[s0], "push:").empty()) continue;
      while (s1 + 1 < t.slices && Y.modes[s1 + 1] == Y.modes[s0]) ++s1;
      const Vector3d d = pos(Y.poses[s1]) - pos(Y.poses[s0]);
      if (d.norm() < 1e-6) continue;
      for (int k = s0; k <= s1; ++k) {
        Vector3d xc, yc;
        if (!closestCorePoints(X, X.poses[k], Y, Y.poses[k], xc, yc) || (xc - yc).norm() < 1e-9)
          continue;
        const double c = (xc - yc).normalized().dot(-d.normalized());
        update(pushNormal, std::acos(std::clamp(c, -1.0, 1.0)), at(Y.name, k));
      }
    }

  // The exchange at each impulse: n the normal from the struck object B to the striking
  // frame a (closest core points), A the striker's body (a part's body), lambda the impulse
  // from B's change of momentum (in its slide plane when it slides).
  struct Exchange {
    bool ok = false, dynamicA = false;
    Parts partsA, partsB;
    Vector3d n = Vector3d::Zero(), dvA = Vector3d::Zero(), dvB = Vector3d::Zero();
    double lambda = 0;
    // Spin about a support's normal z: the change of each spinning body and its moment arm
    // about the line of action the spin changes imply (0 for a body that does not spin).
    Vector3d z = Vector3d::UnitZ();
    double spinA = 0, spinB = 0, armA = 0, armB = 0;
  };
  std::vector<Exchange> exchangesAt(impulses.size());
  const double kTranslational = 1e-3;  // rad/s: a spin change below this is none
  for (std::size_t i = 0; i < impulses.size(); ++i) {
    const auto& im = impulses[i];
    auto ia = byName.find(im.a), ib = byName.find(im.b);
    const int s = im.slice;
    if (ia == byName.end() || ib == byName.end() || s < 2 || s >= t.slices) continue;
    Exchange& x = exchangesAt[i];
    const TrajectoryFrame& a = *ia->second;
    const TrajectoryFrame& B = *ib->second;
    const TrajectoryFrame& A = *rootOf(&a, s - 1);
    x.dynamicA = !A.modes.empty() && (A.modes[s - 1] == "free" || !modeParent(A.modes[s - 1], "slide:").empty());
    x.partsA = partsOf(A, s);
    x.partsB = partsOf(B, s);
    x.dvA = dvOf(x.partsA, s);
    x.dvB = dvOf(x.partsB, s);
    Vector3d xa, yb;
    if (!closestCorePoints(a, a.poses[s], B, B.poses[s], xa, yb) || (xa - yb).norm() < 1e-6) continue;
    x.ok = true;
    x.n = (xa - yb).normalized();
    const std::string supportB = B.modes.empty() ? "" : modeParent(B.modes[s], "slide:");
    const std::string supportA = x.dynamicA ? modeParent(A.modes[s - 1], "slide:") : "";
    Vector3d pn = x.n;
    if (!supportB.empty()) {
      x.z = supportNormal(supportB, s);
      pn -= x.z * x.z.dot(pn);
    } else if (!supportA.empty()) {
      x.z = supportNormal(supportA, s);
    }
    const double mB = massOf(x.partsB);
    if (pn.squaredNorm() > 1e-12) x.lambda = -mB * x.dvB.dot(pn) / pn.squaredNorm();
    if (supportB.empty() && supportA.empty()) continue;
    // The line of action c + sigma n through c = o_B + u tan, tan = z x n / |z x n|: B's
    // moment arm about its centre o_B is -u |z x n|, A's ((o_B - o_A) x n) . z - u |z x n|.
    const Vector3d w = x.z.cross(x.n);
    const double wn = w.norm();
    if (wn < 1e-9) continue;
    const Vector3d oB = centreOf(x.partsB, s), oA = centreOf(x.partsA, s);
    const double offsetA = (oB - oA).cross(x.n).dot(x.z);
    const double IB = supportB.empty() ? 0.0 : inertiaOf(x.partsB, s, x.z);
    const double IA = supportA.empty() ? 0.0 : inertiaOf(x.partsA, s - 1, x.z);
    if (IB > 0) x.spinB = spinOf(B, s, x.z) - spinOf(B, s - 1, x.z);
    if (IA > 0) x.spinA = spinOf(A, s, x.z) - spinOf(A, s - 1, x.z);
    const std::string where = im.a + "->" + im.b + " at slice " + std::to_string(s);
    // A translational slide (no spin change: corvid's default model, which ignores the
    // moment of an off-centre impulse) is not checked; a spin must come from a moment.
    if (std::abs(x.spinA) < kTranslational && std::abs(x.spinB) < kTranslational) continue;
    if (std::abs(x.lambda) < 1e-6) {
      // No impulse, no moment: neither body may change its spin.
      const double gB = IB > 0 ? std::sqrt(IB / mB) : 0.0;
      update(strikerSpin, gB * std::abs(x.spinB), where);
      continue;
    }
    // Euler: I dw = (c - o) x F . z with F = -lambda n on B, +lambda n on A.
    double u = 0;
    if (IB > 0) {
      x.armB = -IB * x.spinB / x.lambda;
      u = -x.armB / wn;
      x.armA = offsetA - u * wn;
      if (IA > 0) {
        const double gA = std::sqrt(IA / massOf(x.partsA));
        update(strikerSpin, gA * std::abs(x.spinA - x.lambda * x.armA / IA), where);
      }
    } else {
      x.armA = IA * x.spinA / x.lambda;
      u = (offsetA - x.armA) / wn;
      x.armB = -u * wn;
    }
    // That line must cross the contact: some point of it within both bodies.
    const Vector3d c = oB + u * w / wn;
    TrajectoryFrame point;
    point.shape = "sphere";
    auto depth = [&](double sigma) {
      const Vector3d p = c + sigma * x.n;
      const Pose pp{p.x(), p.y(), p.z(), 1, 0, 0, 0};
      return std::max(frameSignedDistance(point, pp, a, a.poses[s]),
                      frameSignedDistance(point, pp, B, B.poses[s]));
    };
    double lo = -1, hi = 1;  // max of two convex functions: ternary search
    for (int k = 0; k < 80; ++k) {
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if (depth(m1) < depth(m2)) hi = m2; else lo = m1;
    }
    update(moment, std::max(0.0, depth(0.5 * (lo + hi))), where);
  }

  for (std::size_t i = 0; i < impulses.size(); ++i) {
    const auto& im = impulses[i];
    const Exchange& x = exchangesAt[i];
    const int s = im.slice;
    // A striker held or resting before the hit is moved kinematically (the robot absorbs
    // the reaction): only a flying or sliding one exchanges momentum (seed eq. 3).
    if (x.partsA.empty() || !x.dynamicA) continue;
    const double mA = massOf(x.partsA), mB = massOf(x.partsB);
    Vector3d balance = mA * x.dvA + mB * x.dvB;
    // When the struck object slides after the hit, momentum is balanced in the plane only.
    const TrajectoryFrame& B = *x.partsB.front();
    const std::string support = B.modes.empty() ? "" : modeParent(B.modes[s], "slide:");
    if (!support.empty()) {
      const Vector3d z = supportNormal(support, s);
      balance -= z * z.dot(balance);
      // A flying striker has no support: across the plane its change is its share of the
      // impulse, lambda n . z, with lambda from the struck object's change in the plane.
      const TrajectoryFrame& A = *x.partsA.front();
      if (x.ok && A.modes[s - 1] == "free") balance += z * (z.dot(mA * x.dvA) - x.lambda * x.n.dot(z));
    }
    update(momentum, balance.norm(), im.a + "->" + im.b + " at slice " + std::to_string(s));
  }

  // Newton's restitution bound (coefficient at most 1), as the path optimiser states it:
  // n the normal at the exchange slice from the struck object B to the striker A, c the
  // point of A's body at B's origin there, carried rigidly back one and two slices. The
  // normal relative velocity the exchange adds (for a striker the robot moves, B's change
  // only) is at most twice the closing speed before it.
  for (std::size_t i = 0; i < impulses.size(); ++i) {
    const auto& im = impulses[i];
    const Exchange& x = exchangesAt[i];
    if (!x.ok) continue;
    const int s = im.slice;
    const TrajectoryFrame& A = *byName.at(im.a);
    const TrajectoryFrame& B = *x.partsB.front();
    const Vector3d& n = x.n;
    const Vector3d l = rot(A.poses[s]).conjugate() * (pos(B.poses[s]) - pos(A.poses[s]));
    auto carried = [&](int k) { return Vector3d(pos(A.poses[k]) + rot(A.poses[k]) * l); };
    const Vector3d before = ((carried(s - 1) - carried(s - 2)) - (pos(B.poses[s - 1]) - pos(B.poses[s - 2]))) / dt;
    const double closing = -before.dot(n);
    // The change of the contact points' normal velocity: the centres' and, for a spinning
    // body, dw times its moment arm.
    const double change = (x.dynamicA ? x.dvA.dot(n) + x.spinA * x.armA : 0.0) -
                          (x.dvB.dot(n) + x.spinB * x.armB);
    const std::string where = im.a + "->" + im.b + " at slice " + std::to_string(s);
    update(restitution, std::max(0.0, change - 2 * closing), where);
    // The struck object's velocity change lies along -n (projected onto the plane it slides
    // on): the impulse pushes it away from the striker.
    Vector3d along = -n;
    const std::string support = B.modes.empty() ? "" : modeParent(B.modes[s], "slide:");
    if (!support.empty()) {
      const Vector3d z = supportNormal(support, s);
      along -= z * z.dot(along);
    }
    // Projected onto that plane, a normal along the plane's normal (a striker on top of a
    // sliding object) gives the object no velocity in it: all of its change is unexplained.
    const Vector3d& dvB = x.dvB;
    if (along.norm() > 1e-9 && dvB.norm() > 1e-9)
      update(direction, (dvB - dvB.norm() * along.normalized()).norm(), where);
    else
      update(direction, dvB.norm(), where);
  }

  // Interpenetration between frames that are not grippers (their frames are grasp centres)
  // nor robot links (the path optimiser's collision terms cover them, with its exclusions),
  // not in a commanded contact at that slice, and not overlapping by design (already at the
  // first slice by more than a millimetre, e.g. a hook's tip fixed 1 cm into its stick, a
  // bucket set into the table; resting contacts start at distance ~0 and stay checked).
  const double designOverlap = 1e-3;
  std::set<std::pair<std::size_t, std::size_t>> byDesign;
  for (std::size_t i = 0; i < t.frames.size(); ++i)
    for (std::size_t j = i + 1; j < t.frames.size() && t.slices > 0; ++j)
      if (frameSignedDistance(t.frames[i], t.frames[i].poses[0], t.frames[j],
                              t.frames[j].poses[0]) < -designOverlap)
        byDesign.insert({i, j});
  for (int s = 0; s < t.slices; ++s) {
    for (std::size_t i = 0; i < t.frames.size(); ++i) {
      const auto& a = t.frames[i];
      if (a.role == "gripper" || a.role == "robot") continue;
      for (std::size_t j = i + 1; j < t.frames.size(); ++j) {
        const auto& b = t.frames[j];
        if (b.role == "gripper" || b.role == "robot" || byDesign.count({i, j})) continue;
        if (a.modes.empty() && b.modes.empty()) continue;
        if (contacts.count(s) && contacts[s].count({a.name, b.name})) continue;
        double d = frameSignedDistance(a, a.poses[s], b, b.poses[s]);
        if (!std::isfinite(d)) continue;
        update(penetration, std::max(0.0, -d), a.name + "/" + b.name + " at slice " + std::to_string(s));
      }
    }
  }

  std::vector<CheckResult> out{flight,     rigidP,      rigidR,    planar,      slideAcc,
                               slideSpin,  line,        pushNormal, momentum,   moment,
                               strikerSpin, restitution, direction, switchV,    switchW,
                               penetration};

  const int last = t.slices - 1;
  for (const auto& gl : t.goal) {
    CheckResult c{"goal " + gl.literal, "", 0, 0.5, 0, ""};
    if (gl.negated || last < 0) {
      c.where = "not checked";
      out.push_back(c);
      continue;
    }
    if (gl.predicate == "held" && gl.frames.size() == 1 && byName.count(gl.frames[0])) {
      const TrajectoryFrame* cur = byName.at(gl.frames[0]);
      bool held = false;
      for (int depth = 0; cur && depth < 16 && !cur->modes.empty(); ++depth) {
        std::string p = modeParent(cur->modes[last], "stable:");
        auto it = byName.find(p);
        if (p.empty() || it == byName.end()) break;
        if (it->second->role == "gripper") {
          held = true;
          break;
        }
        cur = it->second;
      }
      c.unit = "(0 = holds)";
      c.count = 1;
      c.worst = held ? 0 : 1;
      c.where = held ? "held at the last slice" : "not held by a gripper at the last slice";
    } else if (gl.predicate == "on" && gl.frames.size() == 2 && byName.count(gl.frames[0]) &&
               byName.count(gl.frames[1])) {
      const auto& x = *byName.at(gl.frames[0]);
      const auto& y = *byName.at(gl.frames[1]);
      Vector3d rel = rot(y.poses[last]).conjugate() * (pos(x.poses[last]) - pos(y.poses[last]));
      double hx = y.size.size() > 0 ? y.size[0] / 2 : 0, hy = y.size.size() > 1 ? y.size[1] / 2 : 0;
      double outside = std::max({0.0, std::abs(rel.x()) - hx, std::abs(rel.y()) - hy});
      double gap = std::abs(frameSignedDistance(x, x.poses[last], y, y.poses[last]));
      if (!std::isfinite(gap)) gap = 0;
      bool resting = !x.modes.empty() && (x.modes[last] == "stable:" + y.name);
      c.unit = "m";
      c.tolerance = tol.goal;
      c.count = 1;
      c.worst = std::max(outside, gap) + (resting ? 0.0 : 1.0);
      c.where = resting ? "outside/gap at the last slice" : "not resting on " + y.name;
    } else {
      c.where = "not checked (only held and on are)";
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace corvid::lgp
