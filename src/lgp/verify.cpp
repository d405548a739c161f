#include "lgp/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>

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
            const Pose* p2 = poseOf(support, s + 1);
            Vector3d r2 = rot(*p2).conjugate() * (pos(f.poses[s + 1]) - pos(*p2));
            update(slideAcc, ((r2 - 2 * r1 + r0) / (dt * dt)).norm(), at(f.name, s));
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

  for (const auto& im : impulses) {
    auto ia = byName.find(im.a), ib = byName.find(im.b);
    int s = im.slice;
    if (ia == byName.end() || ib == byName.end() || s < 2 || s >= t.slices) continue;
    auto dv = [&](const TrajectoryFrame& f) -> Vector3d {
      return ((pos(f.poses[s]) - pos(f.poses[s - 1])) - (pos(f.poses[s - 1]) - pos(f.poses[s - 2]))) / dt;
    };
    // A striker held or resting before the hit is moved kinematically (the robot absorbs
    // the reaction): only a flying or sliding one exchanges momentum (seed eq. 3).
    const auto& modesA = ia->second->modes;
    if (modesA.empty() || (modesA[s - 1] != "free" && modeParent(modesA[s - 1], "slide:").empty()))
      continue;
    // Masses of rigid bodies: a frame plus the parts fixed to it (stable on it throughout).
    auto bodyMass = [&](const TrajectoryFrame& f) {
      double m = f.mass;
      for (const auto& g : t.frames)
        if (!g.modes.empty() && g.modes[s - 1] == "stable:" + f.name && g.modes[s] == g.modes[s - 1])
          m += g.mass;
      return m;
    };
    Vector3d balance = bodyMass(*ia->second) * dv(*ia->second) + bodyMass(*ib->second) * dv(*ib->second);
    // When the struck object slides after the hit, momentum is balanced in the plane only.
    const auto& modesB = ib->second->modes;
    std::string support = modesB.empty() ? "" : modeParent(modesB[s], "slide:");
    if (!support.empty()) {
      if (const Pose* ps = poseOf(support, s)) {
        const Vector3d z = rot(*ps) * Vector3d::UnitZ();
        balance -= z * z.dot(balance);
        // A flying striker has no support: across the plane its change is its share of the
        // impulse, lambda n . z, with lambda from the struck object's change in the plane.
        Vector3d xa, yb;
        if (modesA[s - 1] == "free" &&
            closestCorePoints(*ia->second, ia->second->poses[s], *ib->second, ib->second->poses[s], xa, yb) &&
            (xa - yb).norm() > 1e-6) {
          const Vector3d n = (xa - yb).normalized();
          const Vector3d pn = n - z * z.dot(n);
          if (pn.squaredNorm() > 1e-12) {
            const double lambda = -bodyMass(*ib->second) * dv(*ib->second).dot(pn) / pn.squaredNorm();
            balance += z * (z.dot(bodyMass(*ia->second) * dv(*ia->second)) - lambda * n.dot(z));
          }
        }
      }
    }
    update(momentum, balance.norm(), im.a + "->" + im.b + " at slice " + std::to_string(s));
  }

  // Newton's restitution bound (coefficient at most 1), as the path optimiser states it:
  // n the normal at the exchange slice from the struck object B to the striker A, c the
  // point of A's body at B's origin there, carried rigidly back one and two slices. The
  // normal relative velocity the exchange adds (for a striker the robot moves, B's change
  // only) is at most twice the closing speed before it.
  for (const auto& im : impulses) {
    auto ia = byName.find(im.a), ib = byName.find(im.b);
    const int s = im.slice;
    if (ia == byName.end() || ib == byName.end() || s < 2 || s >= t.slices) continue;
    const TrajectoryFrame& A = *ia->second;
    const TrajectoryFrame& B = *ib->second;
    Vector3d xa, yb;
    if (!closestCorePoints(A, A.poses[s], B, B.poses[s], xa, yb) || (xa - yb).norm() < 1e-6) continue;
    const Vector3d n = (xa - yb).normalized();
    const Vector3d l = rot(A.poses[s]).conjugate() * (pos(B.poses[s]) - pos(A.poses[s]));
    auto carried = [&](int k) { return Vector3d(pos(A.poses[k]) + rot(A.poses[k]) * l); };
    const Vector3d before = ((carried(s - 1) - carried(s - 2)) - (pos(B.poses[s - 1]) - pos(B.poses[s - 2]))) / dt;
    const double closing = -before.dot(n);
    auto dv = [&](const TrajectoryFrame& f) -> Vector3d {
      return ((pos(f.poses[s]) - pos(f.poses[s - 1])) - (pos(f.poses[s - 1]) - pos(f.poses[s - 2]))) / dt;
    };
    const bool dynamicA = !A.modes.empty() && (A.modes[s - 1] == "free" || !modeParent(A.modes[s - 1], "slide:").empty());
    const Vector3d change = (dynamicA ? dv(A) : Vector3d::Zero()) - dv(B);
    const std::string where = im.a + "->" + im.b + " at slice " + std::to_string(s);
    update(restitution, std::max(0.0, change.dot(n) - 2 * closing), where);
    // The struck object's velocity change lies along -n (projected onto the plane it slides
    // on): the impulse pushes it away from the striker.
    Vector3d along = -n;
    const std::string support = B.modes.empty() ? "" : modeParent(B.modes[s], "slide:");
    if (!support.empty())
      if (const Pose* ps = poseOf(support, s)) {
        const Vector3d z = rot(*ps) * Vector3d::UnitZ();
        along -= z * z.dot(along);
      }
    const Vector3d dvB = dv(B);
    if (along.norm() > 1e-9 && dvB.norm() > 1e-9)
      update(direction, (dvB - dvB.norm() * along.normalized()).norm(), where);
    else
      update(direction, 0.0, where);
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

  std::vector<CheckResult> out{flight,    rigidP,      rigidR,      planar,    slideAcc,
                               line,      pushNormal,  momentum,    restitution, direction,
                               switchV,   switchW,     penetration};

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
