#include "collision/gjk.hpp"

#include <ccd/ccd.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace corvid::collision {

namespace {

bool gjkSeparated(const PlacedCore& a, const PlacedCore& b, const GjkOptions& opt,
                  CoreDistance& out, Eigen::Vector3d& lastV, bool polish);

struct Vertex {
  Eigen::Vector3d w, a, b;  ///< w = a - b, a on core A, b on core B
};

struct Simplex {
  std::array<Vertex, 4> v;
  std::array<double, 4> lambda{};
  int n = 0;
};

/// Affine projection of the origin onto the face idx[0..K]; true when the face is
/// non-degenerate and every barycentric coordinate is positive.
template <int K>
bool affineClosest(const Simplex& s, const int* idx, std::array<double, 4>& lam,
                   Eigen::Vector3d& p) {
  const Eigen::Vector3d& w0 = s.v[static_cast<size_t>(idx[0])].w;
  Eigen::Matrix<double, 3, K> E;
  for (int j = 0; j < K; ++j) E.col(j) = s.v[static_cast<size_t>(idx[j + 1])].w - w0;
  const Eigen::Matrix<double, K, K> G = E.transpose() * E;
  const double scale = G.diagonal().prod();
  const double det = G.determinant();
  if (!(scale > 0) || std::abs(det) <= 1e-12 * scale) return false;
  const Eigen::Matrix<double, K, 1> mu = G.inverse() * (-(E.transpose() * w0));
  lam[0] = 1 - mu.sum();
  if (!(lam[0] > 0)) return false;
  for (int j = 0; j < K; ++j) {
    if (!(mu(j) > 0)) return false;
    lam[static_cast<size_t>(j + 1)] = mu(j);
  }
  p = w0 + E * mu;
  return true;
}

/// Closest point of the simplex hull to the origin: the best of all faces whose affine
/// projection of the origin has positive barycentric coordinates (exact and robust for at
/// most 4 points). Reduces the simplex to that face. Returns false when the origin lies
/// inside the full tetrahedron.
bool reduceToClosest(Simplex& s, Eigen::Vector3d& closest) {
  double bestD2 = std::numeric_limits<double>::infinity();
  int bestMask = 0;
  std::array<double, 4> bestLambda{};
  const int full = (1 << s.n) - 1;
  for (int mask = 1; mask <= full; ++mask) {
    int idx[4] = {0, 0, 0, 0}, k = 0;
    for (int i = 0; i < s.n; ++i)
      if (mask & (1 << i)) idx[k++] = i;
    std::array<double, 4> lam{};
    Eigen::Vector3d p;
    bool ok = true;
    switch (k) {
      case 1:
        lam[0] = 1;
        p = s.v[static_cast<size_t>(idx[0])].w;
        break;
      case 2:
        ok = affineClosest<1>(s, idx, lam, p);
        break;
      case 3:
        ok = affineClosest<2>(s, idx, lam, p);
        break;
      default:
        if (affineClosest<3>(s, idx, lam, p)) return false;
        ok = false;
        break;
    }
    if (!ok) continue;
    const double d2 = p.squaredNorm();
    if (d2 < bestD2) {
      bestD2 = d2;
      bestMask = mask;
      closest = p;
      for (int j = 0; j < k; ++j) bestLambda[static_cast<size_t>(j)] = lam[static_cast<size_t>(j)];
    }
  }
  Simplex r;
  for (int i = 0; i < s.n; ++i)
    if (bestMask & (1 << i)) {
      r.v[static_cast<size_t>(r.n)] = s.v[static_cast<size_t>(i)];
      r.lambda[static_cast<size_t>(r.n)] = bestLambda[static_cast<size_t>(r.n)];
      ++r.n;
    }
  s = r;
  return true;
}

void ccdSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* vec) {
  const auto* c = static_cast<const PlacedCore*>(obj);
  Eigen::Vector3d p = c->support(Eigen::Vector3d(dir->v[0], dir->v[1], dir->v[2]));
  vec->v[0] = p.x();
  vec->v[1] = p.y();
  vec->v[2] = p.z();
}

void ccdCenter(const void* obj, ccd_vec3_t* center) {
  const auto* c = static_cast<const PlacedCore*>(obj);
  const Eigen::Vector3d m = c->pos + 0.5 * c->sweep;
  center->v[0] = m.x();
  center->v[1] = m.y();
  center->v[2] = m.z();
}

/// Penetration of overlapping cores. libccd's EPA (MPR as fallback) gives a first depth D
/// and normal n; A is then translated by (D + delta) n so that the cores are just apart, and
/// GJK on the translated cores gives the exact contact features: the witness pair (so that
/// the Jacobian uses the right points), a refined normal n' and the depth along n',
/// t . n' - gap. Two or three such steps converge to the minimal translation.
bool penetration(const PlacedCore& a, const PlacedCore& b, const GjkOptions& opt,
                 CoreDistance& out) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccdSupport;
  ccd.support2 = ccdSupport;
  ccd.center1 = ccdCenter;
  ccd.center2 = ccdCenter;
  ccd.max_iterations = 500;
  ccd.epa_tolerance = 1e-10;
  ccd.mpr_tolerance = 1e-10;
  ccd_real_t depth;
  ccd_vec3_t dir, pos;
  int rc = ccdGJKPenetration(&a, &b, &ccd, &depth, &dir, &pos);
  if (rc != 0) rc = ccdMPRPenetration(&a, &b, &ccd, &depth, &dir, &pos);
  if (rc != 0) return false;
  Eigen::Vector3d n(-dir.v[0], -dir.v[1], -dir.v[2]);
  if (!(n.norm() > 0.5)) return false;
  n.normalize();
  double D = depth;
  double delta = 1e-6;
  bool found = false;
  Eigen::Vector3d witnessB = b.support(n);
  for (int step = 0; step < 8; ++step) {
    PlacedCore moved = a;
    const Eigen::Vector3d t = (D + delta) * n;
    moved.pos += t;
    CoreDistance c;
    Eigen::Vector3d lastV;
    if (!gjkSeparated(moved, b, opt, c, lastV, false)) {
      delta *= 10;
      continue;
    }
    // The depth along any direction bounds the minimal depth from above: keep improvements
    // only, so that the result stays in the basin EPA found.
    const double Dnew = t.dot(c.normal) - c.distance;
    if (found && Dnew >= D - 1e-15) break;
    n = c.normal;
    D = Dnew;
    witnessB = c.pointB;
    found = true;
  }
  if (!found) return false;
  out.overlap = true;
  out.normal = n;
  out.distance = -D;
  out.pointB = witnessB;
  out.pointA = witnessB - D * n;
  return true;
}

/// The point of an analytic core (point, segment, box, cylinder) closest to the world point
/// p; false for convex meshes.
bool closestOnCore(const PlacedCore& c, const Eigen::Vector3d& p, Eigen::Vector3d& out) {
  const geometry::Shape& s = *c.shape;
  Eigen::Vector3d l = c.rot.transpose() * (p - c.pos);
  const Eigen::Vector3d h = s.coreHalfExtents();
  switch (s.type) {
    case geometry::ShapeType::kSphere:
      l.setZero();
      break;
    case geometry::ShapeType::kCapsule:
      l.x() = l.y() = 0;
      l.z() = std::clamp(l.z(), -h.z(), h.z());
      break;
    case geometry::ShapeType::kSsBox:
      l = l.cwiseMax(-h).cwiseMin(h);
      break;
    case geometry::ShapeType::kCylinder: {
      const double rho = std::hypot(l.x(), l.y());
      if (rho > h.x()) {
        l.x() *= h.x() / rho;
        l.y() *= h.x() / rho;
      }
      l.z() = std::clamp(l.z(), -h.z(), h.z());
      break;
    }
    default:
      return false;
  }
  out = c.pos + c.rot * l;
  return true;
}

/// GJK's witness points on curved cores come from barycentric coordinates of a nearly
/// degenerate final simplex and can be off tangentially (the distance itself is accurate),
/// which tilts the normal. When a cylinder is involved, alternating projections between the
/// analytic cores (each step can only shorten pointA - pointB) restore the closest pair.
void polishCylinderWitnesses(const PlacedCore& a, const PlacedCore& b, CoreDistance& out) {
  if (a.shape->type != geometry::ShapeType::kCylinder &&
      b.shape->type != geometry::ShapeType::kCylinder)
    return;
  if (!a.sweep.isZero() || !b.sweep.isZero()) return;  // closestOnCore knows no sweep
  Eigen::Vector3d pa = out.pointA, pb = out.pointB, q;
  double len = (pa - pb).norm();
  for (int k = 0; k < 64; ++k) {
    const double before = len;
    if (closestOnCore(a, pb, q)) pa = q;
    if (closestOnCore(b, pa, q)) pb = q;
    len = (pa - pb).norm();
    if (!(before - len > 1e-15 * (1 + before))) break;
  }
  if (len > 0 && len <= out.distance * (1 + 1e-9) + 1e-15) {
    out.pointA = pa;
    out.pointB = pb;
    out.distance = len;
    out.normal = (pa - pb) / len;
  }
}

/// GJK proper: false when the cores overlap (or touch within the tolerance); otherwise the
/// closest points in `out`. `lastV` is the last search vector either way.
bool gjkSeparated(const PlacedCore& a, const PlacedCore& b, const GjkOptions& opt,
                  CoreDistance& out, Eigen::Vector3d& lastV, bool polish) {
  Simplex s;
  Eigen::Vector3d v = a.pos - b.pos;
  if (v.squaredNorm() < 1e-30) v = Eigen::Vector3d::UnitX();
  {
    Vertex x{Eigen::Vector3d(), a.support(-v), b.support(v)};
    x.w = x.a - x.b;
    s.v[0] = x;
    s.lambda[0] = 1;
    s.n = 1;
    v = x.w;
  }
  const double tol2 = opt.overlapTolerance * opt.overlapTolerance;
  bool overlap = false;
  int it = 0;
  for (; it < opt.maxIterations; ++it) {
    const double vv = v.squaredNorm();
    if (vv <= tol2) {
      overlap = true;
      break;
    }
    Vertex x{Eigen::Vector3d(), a.support(-v), b.support(v)};
    x.w = x.a - x.b;
    if (vv - v.dot(x.w) <= opt.relTolerance * vv) break;
    bool duplicate = false;
    for (int i = 0; i < s.n; ++i)
      if ((s.v[static_cast<size_t>(i)].w - x.w).squaredNorm() <= 1e-24 * (1 + vv)) duplicate = true;
    if (duplicate) break;
    Simplex next = s;
    next.v[static_cast<size_t>(next.n++)] = x;
    Eigen::Vector3d vNew;
    if (!reduceToClosest(next, vNew)) {
      overlap = true;
      break;
    }
    if (vNew.squaredNorm() >= vv) break;  // no progress: numerical floor reached
    s = next;
    v = vNew;
  }
  out.iterations = it;
  lastV = v;
  if (overlap) return false;
  out.overlap = false;
  out.pointA.setZero();
  out.pointB.setZero();
  for (int i = 0; i < s.n; ++i) {
    out.pointA += s.lambda[static_cast<size_t>(i)] * s.v[static_cast<size_t>(i)].a;
    out.pointB += s.lambda[static_cast<size_t>(i)] * s.v[static_cast<size_t>(i)].b;
  }
  out.distance = v.norm();
  out.normal = v / out.distance;
  if (polish) polishCylinderWitnesses(a, b, out);
  return true;
}

}  // namespace

CoreDistance coreDistance(const PlacedCore& a, const PlacedCore& b, const GjkOptions& opt) {
  CoreDistance out;
  Eigen::Vector3d v;
  if (gjkSeparated(a, b, opt, out, v, true)) return out;
  const int it = out.iterations;
  if (penetration(a, b, opt, out)) {
    out.iterations = it;
    return out;
  }
  // Touching cores that libccd does not see as intersecting: distance 0, normal from the last
  // GJK direction, or from the centres.
  out.overlap = true;
  out.distance = 0;
  Eigen::Vector3d n = v.squaredNorm() > 1e-30 ? Eigen::Vector3d(v) : Eigen::Vector3d(a.pos - b.pos);
  out.normal = n.squaredNorm() > 1e-30 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
  out.pointA = a.support(-out.normal);
  out.pointB = b.support(out.normal);
  return out;
}

}  // namespace corvid::collision
