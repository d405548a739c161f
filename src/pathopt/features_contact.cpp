// Contact features: distances (touch, collision), inside, above, impulse exchange, push.
#include <algorithm>
#include <cmath>

#include "collision/distance_hessian.hpp"
#include "collision/signed_distance.hpp"
#include "pathopt/features.hpp"

namespace corvid::pathopt::internal {

namespace {

std::string pairName(const PathContext& ctx, int t, int a, int b, const char* what) {
  const auto& s = ctx.config(t);
  return std::string(what) + ":" + s.frame(a).name + "," + s.frame(b).name + "@" +
         std::to_string(t);
}

/// d(contact normal)/dq (3 x n) at the state; `r` is frameDistance(s, a, b). In closed form
/// from the witness features where the collision module has it (sphere, capsule and box
/// cores, separated), else by central differences of the distance query over the 6 + 6
/// rigid-motion coordinates of the two frames, chained with their Jacobians (the normal is
/// smooth for sphere-swept shapes, so a small step is accurate to ~1e-9). The closed form
/// costs no distance query, where the differences cost 24, and it is exact to rounding,
/// which the numeric curvature of the impulse and push rows (differences of this Jacobian)
/// needs: differences of differences with 1e-7 steps leave errors of about 1e-2.
/// d(f(distance result))/dq (3 x n) by central differences of the distance query over the
/// 6 + 6 rigid-motion coordinates of the two frames, chained with their Jacobians.
template <class F>
Eigen::MatrixXd differencedJacobian(const geometry::SceneState& s, int a, int b, F f) {
  const auto& scene = s.scene();
  const geometry::Shape& sa = scene.frame(a).shape;
  const geometry::Shape& sb = scene.frame(b).shape;
  const geometry::Pose Xa = s.pose(a), Xb = s.pose(b);
  const double h = 1e-7;
  Eigen::Matrix<double, 3, 12> D;
  for (int i = 0; i < 12; ++i) {
    geometry::Pose pa[2] = {Xa, Xa}, pb[2] = {Xb, Xb};
    const int axis = i % 3;
    for (int sgn = 0; sgn < 2; ++sgn) {
      const double d = sgn == 0 ? h : -h;
      geometry::Pose& P = i < 6 ? pa[sgn] : pb[sgn];
      if ((i % 6) < 3) {
        P.pos[axis] += d;
      } else {
        P.rot = Eigen::Quaterniond(Eigen::AngleAxisd(d, Eigen::Vector3d::Unit(axis))) * P.rot;
        P.rot.normalize();
      }
    }
    const Eigen::Vector3d np = f(collision::shapeDistance(sa, pa[0], sb, pb[0]));
    const Eigen::Vector3d nm = f(collision::shapeDistance(sa, pa[1], sb, pb[1]));
    D.col(i) = (np - nm) / (2 * h);
  }
  Eigen::MatrixXd Jpa, Jwa, Jpb, Jwb;
  s.jacobianPosition(a, Eigen::Vector3d::Zero(), Jpa);
  s.jacobianAngular(a, Jwa);
  s.jacobianPosition(b, Eigen::Vector3d::Zero(), Jpb);
  s.jacobianAngular(b, Jwb);
  return D.block<3, 3>(0, 0) * Jpa + D.block<3, 3>(0, 3) * Jwa + D.block<3, 3>(0, 6) * Jpb +
         D.block<3, 3>(0, 9) * Jwb;
}

Eigen::MatrixXd normalJacobian(const geometry::SceneState& s, int a, int b,
                               const collision::DistanceResult& r) {
  Eigen::MatrixXd Jn;
  if (collision::contactNormalJacobian(s, a, b, r, Jn)) return Jn;
  return differencedJacobian(s, a, b, [](const collision::DistanceResult& d) { return d.normal; });
}

/// Skew-symmetric matrix of v (v x w = skew(v) w).
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// The extra variables of a Spin row with a contact: lambda, then the contact point's u
/// and v where it has them (P2 has u only).
std::vector<int> contactVars(const SpinContact& c) {
  std::vector<int> v{c.lambdaVar};
  if (c.patch.uVar >= 0) v.push_back(c.patch.uVar);
  if (c.patch.uVar >= 0 && c.patch.vVar >= 0) v.push_back(c.patch.vVar);
  return v;
}

}  // namespace

PatchPoint patchPoint(const geometry::SceneState& s, const ContactPatchVars& p, double u, double v) {
  PatchPoint c;
  const collision::DistanceResult r = collision::frameDistance(s, p.striker, p.struck);
  c.n = r.normal;
  c.Jn = normalJacobian(s, p.striker, p.struck, r);
  c.z = s.rotation(p.plane).col(2);
  s.jacobianVector(p.plane, Eigen::Vector3d::UnitZ(), c.Jz);
  const Eigen::Vector3d w = c.z.cross(c.n);
  const double wn = w.norm();
  Eigen::MatrixXd Jt;
  if (wn > 1e-9) {
    c.t = w / wn;
    const Eigen::MatrixXd Jw = skew(c.z) * c.Jn - skew(c.n) * c.Jz;
    Jt = (Eigen::Matrix3d::Identity() - c.t * c.t.transpose()) * Jw / wn;
  } else {
    // A normal along the plane's normal: its force has no moment about it, any tangent does.
    c.t = c.z.unitOrthogonal();
    Jt = Eigen::MatrixXd::Zero(3, c.Jn.cols());
  }
  if (p.through >= 0) {
    c.c = s.position(p.through);
    s.jacobianPosition(p.through, Eigen::Vector3d::Zero(), c.Jc);
    c.Juv.setZero();
    return c;
  }
  Eigen::MatrixXd Jo;
  s.jacobianPosition(p.struck, p.centreStruck, Jo);
  c.c = s.position(p.struck, p.centreStruck) + u * c.t + v * c.n;
  c.Jc = Jo + u * Jt + v * c.Jn;
  c.Juv.col(0) = c.t;
  c.Juv.col(1) = c.n;
  return c;
}

double momentArm(const geometry::SceneState& s, const PatchPoint& c, int frame,
                 const Eigen::Vector3d& centre, Eigen::MatrixXd& Jq, Eigen::RowVector2d& Juv) {
  const Eigen::Vector3d d = c.c - s.position(frame, centre);
  Eigen::MatrixXd Jo;
  s.jacobianPosition(frame, centre, Jo);
  const Eigen::Vector3d nz = c.n.cross(c.z);
  Jq = nz.transpose() * (c.Jc - Jo) + c.z.cross(d).transpose() * c.Jn + d.cross(c.n).transpose() * c.Jz;
  Juv = nz.transpose() * c.Juv;
  return d.cross(c.n).dot(c.z);
}

ContactPatch::ContactPatch(PathContext& ctx, int t, const ContactPatchVars& vars, double tolerance)
    : PathTerm(pairName(ctx, t, vars.striker, vars.struck, "patch"), "impulse", ctx, {t}, 2,
               {vars.uVar, vars.vVar}),
      p_(vars), tolerance_(tolerance) {
  declareFrame(0, vars.striker);
  declareFrame(0, vars.struck);
  declareFrame(0, vars.plane);
  declareExtra(0);
  declareExtra(1);
}

void ContactPatch::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                           Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s = st(0, x);
  const PatchPoint c = patchPoint(s, p_, x[variables()[extraCol(0)]], x[variables()[extraCol(1)]]);
  const int frames[2] = {p_.striker, p_.struck};
  for (int i = 0; i < 2; ++i) {
    const int f = frames[i];
    const auto& shape = s.scene().frame(f).shape;
    const collision::DistanceResult r = collision::pointShapeDistance(0.0, c.c, shape, s.pose(f));
    v[i] = r.distance - tolerance_;
    // The distance moves with the point along the normal, and against the motion of the
    // shape's closest core point.
    Eigen::MatrixXd Jk;
    s.jacobianWorldPoint(f, r.pointB - shape.radius * r.normal, Jk);
    addBlock(J, i, 0, r.normal.transpose() * (c.Jc - Jk));
    J(i, extraCol(0)) += r.normal.dot(c.Juv.col(0));
    J(i, extraCol(1)) += r.normal.dot(c.Juv.col(1));
  }
}

namespace {
}  // namespace

SweptClearance::SweptClearance(PathContext& ctx, int s, int a, int b, double tau0, double tau1,
                               const Eigen::Vector2d& sagA, const Eigen::Vector2d& sagB,
                               double margin)
    : PathTerm(pairName(ctx, s, a, b, "swept"), "collision", ctx, {s, s + 1}, 1), a_(a), b_(b),
      tau0_(tau0), tau1_(tau1), margin_(margin), sagA_(sagA), sagB_(sagB) {
  for (int k = 0; k < 2; ++k) {
    declareFrame(k, a);
    declareFrame(k, b);
  }
}

void SweptClearance::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                             Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  auto at = [&](int f, double tau, double sag) {
    return Eigen::Vector3d((1 - tau) * s0.position(f) + tau * s1.position(f) + sag * z);
  };
  const Eigen::Vector3d a0 = at(a_, tau0_, sagA_[0]), a1 = at(a_, tau1_, sagA_[1]);
  const Eigen::Vector3d b0 = at(b_, tau0_, sagB_[0]), b1 = at(b_, tau1_, sagB_[1]);
  const geometry::Shape& sa = s0.scene().frame(a_).shape;
  const geometry::Shape& sb = s0.scene().frame(b_).shape;
  collision::PlacedCore ca(sa, s0.rotation(a_), a0), cb(sb, s0.rotation(b_), b0);
  const Eigen::Vector3d d = (a1 - a0) - (b1 - b0);
  ca.sweep = d;
  const collision::CoreDistance c = collision::coreDistance(ca, cb);
  v[0] = margin_ - (c.distance - sa.radius - sb.radius);
  // Where on the segment the witness lies: u from a's unswept support towards b.
  const Eigen::Vector3d start = ca.pos + ca.rot * collision::coreSupportLocal(sa, ca.rot.transpose() * -c.normal);
  const double dd = d.squaredNorm();
  const double u = dd > 1e-18 ? std::clamp((c.pointA - start).dot(d) / dd, 0.0, 1.0) : 0.0;
  const double tau = tau0_ + u * (tau1_ - tau0_);
  // At that moment the bodies are at a(tau) and b(tau), and the witnesses (pointA - u d on
  // a's unswept core, pointB on b, both carried by u (a1 - a0) and u (b1 - b0)) are points
  // fixed on their bodies, whose world position is (1 - tau) p(s) + tau p(s + 1) + R(s) l.
  auto point = [&](int f, const Eigen::Vector3d& w, const Eigen::Vector3d& placed, Eigen::MatrixXd& J0,
                   Eigen::MatrixXd& J1) {
    const Eigen::Vector3d w0 = w - placed + s0.position(f);
    Eigen::MatrixXd P0, P1;
    s0.jacobianWorldPoint(f, w0, J0);
    s0.jacobianPosition(f, Eigen::Vector3d::Zero(), P0);
    s1.jacobianPosition(f, Eigen::Vector3d::Zero(), P1);
    J0 -= tau * P0;
    J1 = tau * P1;
  };
  const Eigen::Vector3d aTau = a0 + u * (a1 - a0), bTau = b0 + u * (b1 - b0);
  Eigen::MatrixXd JA0, JA1, JB0, JB1;
  point(a_, c.pointA + u * (b1 - b0), aTau, JA0, JA1);
  point(b_, c.pointB + u * (b1 - b0), bTau, JB0, JB1);
  addBlock(J, 0, 0, -c.normal.transpose() * (JA0 - JB0));
  addBlock(J, 0, 1, -c.normal.transpose() * (JA1 - JB1));
}

Distance::Distance(PathContext& ctx, int t, int a, int b, double sign, double offset,
                   std::string group)
    : PathTerm(pairName(ctx, t, a, b, group.c_str()), group, ctx, {t}, 1), a_(a), b_(b),
      sign_(sign), offset_(offset) {
  declareFrame(0, a);
  declareFrame(0, b);
}

void Distance::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                       Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s = st(0, x);
  const collision::DistanceResult r = collision::frameDistance(s, a_, b_);
  v[0] = sign_ * (r.distance - offset_);
  Eigen::MatrixXd Jd;
  collision::distanceJacobian(s, a_, b_, r, Jd);
  addBlock(J, 0, 0, sign_ * Jd);
}

void Distance::addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                            Eigen::Ref<Eigen::MatrixXd> H) const {
  if (numericCurvatureEnabled()) {
    PathTerm::addCurvature(x, weights, H);
    return;
  }
  // Only the convex part: a negative multiple would make the Hessian indefinite and cost
  // Ipopt inertia corrections (collision avoidance is concave in the witness points).
  const double w = weights[0] * sign_;
  if (colOffset(0) < 0 || w <= 0) return;
  const auto& s = st(0, x);
  const collision::DistanceResult r = collision::frameDistance(s, a_, b_);
  const double ra = s.scene().frame(a_).shape.radius, rb = s.scene().frame(b_).shape.radius;
  const double rho = r.distance + ra + rb;
  if (rho < 1e-6) return;
  const Eigen::Vector3d ca = r.pointA + ra * r.normal, cb = r.pointB - rb * r.normal;
  Eigen::MatrixXd Ja, Jb;
  s.jacobianWorldPoint(a_, ca, Ja);
  s.jacobianWorldPoint(b_, cb, Jb);
  const Eigen::MatrixXd Jd = Ja - Jb;
  const Eigen::Matrix3d P = (Eigen::Matrix3d::Identity() - r.normal * r.normal.transpose()) / rho;
  const int n = static_cast<int>(Jd.cols());
  H.block(colOffset(0), colOffset(0), n, n) += w * (Jd.transpose() * P * Jd);
}

std::vector<Eigen::Vector3d> coreCorners(const geometry::Shape& shape) {
  std::vector<Eigen::Vector3d> out;
  if (shape.type != geometry::ShapeType::kSsBox && shape.type != geometry::ShapeType::kCapsule)
    return out;
  const Eigen::Vector3d h = shape.coreHalfExtents();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d c((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                            (i & 4 ? 1 : -1) * h.z());
    if (std::none_of(out.begin(), out.end(), [&](const Eigen::Vector3d& o) { return (o - c).norm() < 1e-9; }))
      out.push_back(c);
  }
  if (out.size() < 2) out.clear();
  return out;
}

VertexClearance::VertexClearance(PathContext& ctx, int t, int a, int b,
                                 std::vector<ClearanceVertex> vertices, double offset)
    : PathTerm(pairName(ctx, t, a, b, "corners"), "collision", ctx, {t},
               static_cast<int>(vertices.size())),
      vertices_(std::move(vertices)), offset_(offset) {
  declareFrame(0, a);
  declareFrame(0, b);
}

void VertexClearance::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                              Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s = st(0, x);
  const auto& scene = s.scene();
  Eigen::MatrixXd Jd;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const int row = static_cast<int>(i);
    if (!skip_.empty() && skip_[i]) {
      v[row] = 0;
      continue;
    }
    const ClearanceVertex& c = vertices_[i];
    const geometry::Pose X = s.pose(c.frame);
    const collision::DistanceResult r = collision::pointShapeDistance(
        scene.frame(c.frame).shape.radius, X.pos + X.rot * c.local, scene.frame(c.other).shape,
        s.pose(c.other));
    v[row] = offset_ - r.distance;
    // The sphere's witness point moves with `frame`: rotations about the vertex move it
    // along the sphere, orthogonal to the normal, so the distance Jacobian is the frame's.
    collision::distanceJacobian(s, c.frame, c.other, r, Jd);
    addBlock(J, row, 0, -Jd);
  }
}

void VertexClearance::addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                                   Eigen::Ref<Eigen::MatrixXd> H) const {
  if (!numericCurvatureEnabled() || weights.size() == 0) return;
  const double top = weights.cwiseAbs().maxCoeff();
  if (top < 1e-9) return;
  skip_.assign(vertices_.size(), 0);
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    skip_[i] = std::abs(weights[static_cast<int>(i)]) < std::max(1e-9, 1e-6 * top);
  addNumericCurvature(x, weights, H);
  skip_.clear();
}

Inside::Inside(PathContext& ctx, int t, int point, int object, double margin)
    : PathTerm(pairName(ctx, t, point, object, "inside"), "inside", ctx, {t}, 6), point_(point),
      object_(object) {
  const Eigen::Vector3d h = 0.5 * ctx.config(t).frame(object).shape.size;
  for (int i = 0; i < 3; ++i) half_[i] = h[i] - std::min(margin, 0.5 * h[i]);
  declareFrame(0, point);
  declareFrame(0, object);
}

void Inside::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                     Eigen::Ref<Eigen::MatrixXd> J) const {
  Eigen::MatrixXd Jr;
  const Eigen::Vector3d r = st(0, x).relativePosition(object_, point_, &Jr);
  for (int i = 0; i < 3; ++i) {
    v[2 * i] = r[i] - half_[i];
    v[2 * i + 1] = -r[i] - half_[i];
    addBlock(J, 2 * i, 0, Jr.row(i));
    addBlock(J, 2 * i + 1, 0, -Jr.row(i));
  }
}

Above::Above(PathContext& ctx, int t, int object, int support, double margin)
    : PathTerm(pairName(ctx, t, object, support, "above"), "above", ctx, {t}, 4),
      object_(object), support_(support) {
  const Eigen::Vector3d h = 0.5 * ctx.config(t).frame(support).shape.size;
  for (int i = 0; i < 2; ++i) half_[i] = h[i] - std::min(margin, 0.5 * h[i]);
  declareFrame(0, object);
  declareFrame(0, support);
}

void Above::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                    Eigen::Ref<Eigen::MatrixXd> J) const {
  Eigen::MatrixXd Jr;
  const Eigen::Vector3d r = st(0, x).relativePosition(support_, object_, &Jr);
  for (int i = 0; i < 2; ++i) {
    v[2 * i] = r[i] - half_[i];
    v[2 * i + 1] = -r[i] - half_[i];
    addBlock(J, 2 * i, 0, Jr.row(i));
    addBlock(J, 2 * i + 1, 0, -Jr.row(i));
  }
}

ImpulseWindow ImpulseWindow::path(int t, double dt) {
  ImpulseWindow w;
  w.slices = {t - 2, t - 1, t};
  w.contact = 2;
  w.cy = {1.0 / dt, -2.0 / dt, 1.0 / dt};
  w.cx = w.cy;
  return w;
}

Impulse::Impulse(PathContext& ctx, ImpulseWindow window, int striker, int struck,
                 int lambdaVar, double massX, double massY, bool momentum, int slideSupport)
    : PathTerm(pairName(ctx, window.slices[window.contact], striker, struck, "impulse"),
               "impulse", ctx, window.slices, (slideSupport >= 0 ? 2 : 3) * (momentum ? 2 : 1),
               {lambdaVar}),
      w_(std::move(window)), x_(striker), y_(struck), support_(slideSupport), mx_(massX),
      my_(massY), momentum_(momentum) {
  for (size_t k = 0; k < w_.slices.size(); ++k) {
    if (w_.cy[k] != 0) declareFrame(static_cast<int>(k), struck);
    if (momentum && w_.cx[k] != 0) declareFrame(static_cast<int>(k), striker);
  }
  declareFrame(w_.contact, striker);
  declareFrame(w_.contact, struck);
  if (slideSupport >= 0) declareFrame(w_.contact, slideSupport);
  declareExtra(0);
}

void Impulse::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                      Eigen::Ref<Eigen::MatrixXd> J) const {
  const int n = static_cast<int>(w_.slices.size());
  const int kc = w_.contact;
  Eigen::Vector3d dvx = w_.constX, dvy = w_.constY;
  std::vector<Eigen::MatrixXd> Jy(n), Jx(n);
  for (int k = 0; k < n; ++k) {
    const auto& s = st(k, x);
    if (w_.cy[k] != 0) {
      dvy += w_.cy[k] * s.position(y_, cy_);
      s.jacobianPosition(y_, cy_, Jy[k]);
    }
    if (momentum_ && w_.cx[k] != 0) {
      dvx += w_.cx[k] * s.position(x_, cx_);
      s.jacobianPosition(x_, cx_, Jx[k]);
    }
  }
  const auto& sc = st(kc, x);
  const collision::DistanceResult r = collision::frameDistance(sc, x_, y_);
  const Eigen::MatrixXd Jn = normalJacobian(sc, x_, y_, r);
  const double lambda = x[variables()[extraCol(0)]];
  const Eigen::Vector3d R = my_ * dvy;
  const Eigen::Vector3d dir = R + lambda * r.normal;

  // Rows: P (R + lambda c) [and P (m_x dv_x + R)], P = identity or the support's plane axes.
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  int rows = 3;
  std::vector<Eigen::MatrixXd> JP;  // d(P row i)/dq at the contact slice
  if (support_ >= 0) {
    rows = 2;
    P.row(0) = sc.rotation(support_).col(0).transpose();
    P.row(1) = sc.rotation(support_).col(1).transpose();
    JP.resize(2);
    sc.jacobianVector(support_, Eigen::Vector3d::UnitX(), JP[0]);
    sc.jacobianVector(support_, Eigen::Vector3d::UnitY(), JP[1]);
  }
  const Eigen::Vector3d mom = mx_ * dvx + R;
  for (int i = 0; i < rows; ++i) {
    v[i] = P.row(i).dot(dir);
    if (momentum_) v[rows + i] = P.row(i).dot(mom);
  }
  for (int k = 0; k < n; ++k) {
    if (w_.cy[k] != 0) {
      const Eigen::MatrixXd dR = my_ * w_.cy[k] * Jy[k];
      addBlock(J, 0, k, P.topRows(rows) * dR);
      if (momentum_) addBlock(J, rows, k, P.topRows(rows) * dR);
    }
    if (momentum_ && w_.cx[k] != 0) addBlock(J, rows, k, P.topRows(rows) * (mx_ * w_.cx[k] * Jx[k]));
  }
  addBlock(J, 0, kc, lambda * P.topRows(rows) * Jn);
  for (int i = 0; i < rows; ++i) J(i, extraCol(0)) += P.row(i).dot(r.normal);
  if (support_ >= 0) {
    for (int i = 0; i < 2; ++i) {
      addBlock(J, i, kc, dir.transpose() * JP[i]);
      if (momentum_) addBlock(J, rows + i, kc, mom.transpose() * JP[i]);
    }
  }
}

StrikerRebound::StrikerRebound(PathContext& ctx, ImpulseWindow window, int striker, int struck,
                               int lambdaVar, double massX, int slideSupport)
    : PathTerm(pairName(ctx, window.slices[window.contact], striker, struck, "rebound"), "impulse",
               ctx, window.slices, 1, {lambdaVar}),
      w_(std::move(window)), x_(striker), y_(struck), support_(slideSupport), mx_(massX) {
  for (size_t k = 0; k < w_.slices.size(); ++k)
    if (w_.cx[k] != 0) declareFrame(static_cast<int>(k), striker);
  declareFrame(w_.contact, striker);
  declareFrame(w_.contact, struck);
  declareFrame(w_.contact, slideSupport);
  declareExtra(0);
}

void StrikerRebound::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                             Eigen::Ref<Eigen::MatrixXd> J) const {
  const int n = static_cast<int>(w_.slices.size());
  const int kc = w_.contact;
  const auto& sc = st(kc, x);
  const Eigen::Vector3d z = sc.rotation(support_).col(2);
  Eigen::Vector3d dvx = w_.constX;
  for (int k = 0; k < n; ++k) {
    if (w_.cx[k] == 0) continue;
    const auto& s = st(k, x);
    dvx += w_.cx[k] * s.position(x_);
    Eigen::MatrixXd Jx;
    s.jacobianPosition(x_, Eigen::Vector3d::Zero(), Jx);
    addBlock(J, 0, k, mx_ * w_.cx[k] * z.transpose() * Jx);
  }
  const collision::DistanceResult r = collision::frameDistance(sc, x_, y_);
  const Eigen::MatrixXd Jn = normalJacobian(sc, x_, y_, r);
  const double lambda = x[variables()[extraCol(0)]];
  const Eigen::Vector3d u = mx_ * dvx - lambda * r.normal;
  v[0] = z.dot(u);
  Eigen::MatrixXd Jz;
  sc.jacobianVector(support_, Eigen::Vector3d::UnitZ(), Jz);
  addBlock(J, 0, kc, -lambda * z.transpose() * Jn + u.transpose() * Jz);
  J(0, extraCol(0)) -= z.dot(r.normal);
}

Spin::Spin(PathContext& ctx, std::vector<int> slices, int frame, int support,
           std::vector<double> phiCoefficients, std::optional<SpinContact> contact, double radius)
    : PathTerm(contact ? pairName(ctx, slices[contact->slice], contact->patch.striker, contact->patch.struck,
                                  contact->forceSign < 0 ? "spinImpulse" : "strikerSpin")
                       : "spin:" + ctx.config(slices.back()).frame(frame).name + "@" +
                             std::to_string(slices.back()),
               contact ? "impulse" : "dynamics", ctx, slices, 1,
               contact ? contactVars(*contact) : std::vector<int>{}),
      frame_(frame), support_(support), phi_(std::move(phiCoefficients)), contact_(contact),
      dt_(ctx.layout().dt), radius_(radius) {
  const int n = numSlices();
  if (phi_.empty()) {
    if (n != 3) throw std::logic_error("Spin: the path form needs the slices t-2, t-1, t");
    for (int k = 0; k < n; ++k) declareFrame(k, frame);
  } else {
    if (static_cast<int>(phi_.size()) != n)
      throw std::logic_error("Spin: one coefficient per slice");
    for (int k = 0; k < n; ++k) {
      const int q = cfg(k).qStart(frame);
      if (q < 0 || cfg(k).frame(frame).joint.type != geometry::JointType::kPlanar)
        throw std::logic_error("Spin: '" + cfg(k).frame(frame).name + "' has no planar joint at slice " +
                               std::to_string(slice(k)));
      phiQ_.push_back(q + 2);
      declareQ(k, {q + 2});
    }
  }
  declareFrame(n - 1, support);
  if (contact_) {
    declareFrame(contact_->slice, contact_->patch.striker);
    declareFrame(contact_->slice, contact_->patch.struck);
    declareFrame(contact_->slice, contact_->patch.plane);
    declareFrame(contact_->slice, frame);
    for (std::size_t e = 0; e < contactVars(*contact_).size(); ++e) declareExtra(static_cast<int>(e));
  }
}

void Spin::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                   Eigen::Ref<Eigen::MatrixXd> J) const {
  const int n = numSlices();
  v[0] = 0;
  if (phi_.empty()) {
    const auto& s2 = st(2, x);
    Eigen::MatrixXd Jw[3], Jz;
    const Eigen::Vector3d dw = angularVelocityChange(st(0, x), st(1, x), s2, frame_, dt_, Jw);
    const Eigen::Vector3d z = s2.rotation(support_).col(2);
    v[0] = radius_ * z.dot(dw);
    for (int k = 0; k < 3; ++k) addBlock(J, 0, k, radius_ * z.transpose() * Jw[k]);
    s2.jacobianVector(support_, Eigen::Vector3d::UnitZ(), Jz);
    addBlock(J, 0, 2, radius_ * dw.transpose() * Jz);
  } else {
    for (int k = 0; k < n; ++k) {
      const auto& s = st(k, x);
      v[0] += radius_ * phi_[k] * s.q()[phiQ_[k]];
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(1, s.q().size());
      M(0, phiQ_[k]) = radius_ * phi_[k];
      addBlock(J, 0, k, M);
    }
  }
  if (!contact_) return;
  const SpinContact& c = *contact_;
  const auto& sc = st(c.slice, x);
  const bool hasU = c.patch.uVar >= 0, hasV = hasU && c.patch.vVar >= 0;
  const PatchPoint pc = patchPoint(sc, c.patch, hasU ? x[variables()[extraCol(1)]] : 0.0,
                                   hasV ? x[variables()[extraCol(2)]] : 0.0);
  Eigen::MatrixXd Jm;
  Eigen::RowVector2d Juv;
  const double m = momentArm(sc, pc, frame_, c.centre, Jm, Juv);
  const double lambda = x[variables()[extraCol(0)]];
  const double k = radius_ * c.forceSign * c.inverseInertia;
  v[0] -= k * lambda * m;
  addBlock(J, 0, c.slice, -k * lambda * Jm);
  J(0, extraCol(0)) -= k * m;
  if (hasU) J(0, extraCol(1)) -= k * lambda * Juv[0];
  if (hasV) J(0, extraCol(2)) -= k * lambda * Juv[1];
}

ImpulseApproach::ImpulseApproach(PathContext& ctx, int t, int striker, int struck, int lambdaVar,
                                 double inverseMassX, int supportX, double inverseMassY,
                                 int supportY, const ApproachSpin& spin)
    : PathTerm(pairName(ctx, t, striker, struck, "restitution"), "impulse", ctx, {t - 2, t - 1, t},
               1,
               spin.patch.uVar >= 0 ? std::vector<int>{lambdaVar, spin.patch.uVar, spin.patch.vVar}
                                    : std::vector<int>{lambdaVar}),
      x_(striker), y_(struck), dt_(ctx.time(t) - ctx.time(t - 1)), invMx_(inverseMassX),
      invMy_(inverseMassY), supX_(supportX), supY_(supportY), patch_(spin.patch),
      invIx_(spin.inverseInertiaX), invIy_(spin.inverseInertiaY), centreX_(spin.centreX) {
  if (patch_.plane >= 0) declareFrame(2, patch_.plane);
  if (patch_.uVar >= 0) {
    declareExtra(1);
    declareExtra(2);
  }
  for (int k = 0; k < 3; ++k) {
    declareFrame(k, striker);
    declareFrame(k, struck);
  }
  if (supportX >= 0) declareFrame(2, supportX);
  if (supportY >= 0) declareFrame(2, supportY);
  declareExtra(0);
}

void ImpulseApproach::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                              Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const auto& s2 = st(2, x);
  const collision::DistanceResult r = collision::frameDistance(s2, x_, y_);
  const Eigen::MatrixXd Jn = normalJacobian(s2, x_, y_, r);
  const Eigen::Vector3d& n = r.normal;
  Eigen::MatrixXd Jl;
  const Eigen::Vector3d l = s2.relativePosition(x_, y_, &Jl);
  const Eigen::Vector3d c0 = s0.pose(x_).pos + s0.rotation(x_) * l;
  const Eigen::Vector3d c1 = s1.pose(x_).pos + s1.rotation(x_) * l;
  const Eigen::Vector3d d = (c1 - c0) - (s1.position(y_) - s0.position(y_));
  const double lambda = x[variables()[extraCol(0)]];
  // k = sum over the bodies of |P n|^2 / m, with |P n|^2 = 1 - (n . z)^2 on a support of
  // normal z; dk/dq at the contact slice through n and z.
  double k = 0;
  Eigen::MatrixXd dk = Eigen::MatrixXd::Zero(1, Jn.cols()), Jz;
  auto body = [&](double invM, int support) {
    if (invM == 0) return;
    if (support < 0) {
      k += invM;
      return;
    }
    const Eigen::Vector3d z = s2.rotation(support).col(2);
    const double nz = n.dot(z);
    k += invM * (1 - nz * nz);
    s2.jacobianVector(support, Eigen::Vector3d::UnitZ(), Jz);
    dk -= 2 * invM * nz * (z.transpose() * Jn + n.transpose() * Jz);
  };
  body(invMx_, supX_);
  body(invMy_, supY_);
  // A spinning body adds the normal velocity its spin change gives the contact point:
  // lambda m^2 / I_z for the moment arm m about its support's normal.
  Eigen::RowVector2d dkuv = Eigen::RowVector2d::Zero();
  if (patch_.plane >= 0) {
    const bool free = patch_.uVar >= 0;
    const PatchPoint pc = patchPoint(s2, patch_, free ? x[variables()[extraCol(1)]] : 0.0,
                                     free ? x[variables()[extraCol(2)]] : 0.0);
    auto spin = [&](double invI, int frame, const Eigen::Vector3d& centre) {
      if (invI == 0) return;
      Eigen::MatrixXd Jm;
      Eigen::RowVector2d Juv;
      const double m = momentArm(s2, pc, frame, centre, Jm, Juv);
      k += invI * m * m;
      dk += 2 * invI * m * Jm;
      dkuv += 2 * invI * m * Juv;
    };
    spin(invIx_, x_, centreX_);
    spin(invIy_, y_, patch_.centreStruck);
  }
  const double w = 2 / dt_;
  v[0] = lambda * k + w * d.dot(n);
  Eigen::MatrixXd Jc0, Jc1, Jy0, Jy1;
  s0.jacobianWorldPoint(x_, c0, Jc0);
  s1.jacobianWorldPoint(x_, c1, Jc1);
  s0.jacobianPosition(y_, Eigen::Vector3d::Zero(), Jy0);
  s1.jacobianPosition(y_, Eigen::Vector3d::Zero(), Jy1);
  addBlock(J, 0, 0, -w * n.transpose() * (Jc0 - Jy0));
  addBlock(J, 0, 1, w * n.transpose() * (Jc1 - Jy1));
  addBlock(J, 0, 2,
           w * (d.transpose() * Jn + n.transpose() * (s1.rotation(x_) - s0.rotation(x_)) * Jl) +
               lambda * dk);
  J(0, extraCol(0)) += k;
  if (patch_.uVar >= 0) {
    J(0, extraCol(1)) += lambda * dkuv[0];
    J(0, extraCol(2)) += lambda * dkuv[1];
  }
}

PushDirection pushDirection(const geometry::SceneState& s, int support, double theta) {
  const double c = std::cos(theta), sn = std::sin(theta);
  const Eigen::Vector3d alongLocal(c, sn, 0), acrossLocal(-sn, c, 0);
  const Eigen::Matrix3d& R = s.rotation(support);
  PushDirection d;
  d.along = R * alongLocal;
  d.across = R * acrossLocal;
  d.dAlong = d.across;
  d.dAcross = -d.along;
  s.jacobianVector(support, alongLocal, d.Jalong);
  s.jacobianVector(support, acrossLocal, d.Jacross);
  return d;
}

PushNormal::PushNormal(PathContext& ctx, int t, int pusher, int object, int support,
                       int angleVar, bool inequality, double cone)
    : PathTerm(pairName(ctx, t, pusher, object, inequality ? "pushSide" : "pushAlign"), "push",
               ctx, {t}, 1, {angleVar}),
      x_(pusher), y_(object), support_(support), inequality_(inequality),
      offset_(inequality && cone < M_PI / 2 ? std::cos(cone) : 0.0) {
  declareFrame(0, pusher);
  declareFrame(0, object);
  declareFrame(0, support);
  declareExtra(0);
}

void PushNormal::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                         Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s = st(0, x);
  const collision::DistanceResult r = collision::frameDistance(s, x_, y_);
  const Eigen::MatrixXd Jn = normalJacobian(s, x_, y_, r);
  const PushDirection d = pushDirection(s, support_, x[variables()[extraCol(0)]]);
  const Eigen::Vector3d& axis = inequality_ ? d.along : d.across;
  v[0] = r.normal.dot(axis) + offset_;
  addBlock(J, 0, 0, axis.transpose() * Jn + r.normal.transpose() * (inequality_ ? d.Jalong : d.Jacross));
  J(0, extraCol(0)) += r.normal.dot(inequality_ ? d.dAlong : d.dAcross);
}

PushLine::PushLine(PathContext& ctx, int t, int object, int support, int angleVar, bool inequality)
    : PathTerm(pairName(ctx, t, object, object, inequality ? "pushForward" : "pushLine"), "push",
               ctx, {t - 1, t}, 1, {angleVar}),
      y_(object), support_(support), inequality_(inequality) {
  declareFrame(0, object);
  declareFrame(1, object);
  declareFrame(1, support);
  declareExtra(0);
}

void PushLine::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                       Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const Eigen::Vector3d dp = s1.position(y_) - s0.position(y_);
  const PushDirection d = pushDirection(s1, support_, x[variables()[extraCol(0)]]);
  const double sg = inequality_ ? -1.0 : 1.0;
  const Eigen::Vector3d& axis = inequality_ ? d.along : d.across;
  v[0] = sg * dp.dot(axis);
  Eigen::MatrixXd J0, J1;
  s0.jacobianPosition(y_, Eigen::Vector3d::Zero(), J0);
  s1.jacobianPosition(y_, Eigen::Vector3d::Zero(), J1);
  addBlock(J, 0, 0, -sg * axis.transpose() * J0);
  addBlock(J, 0, 1, sg * (axis.transpose() * J1 + dp.transpose() * (inequality_ ? d.Jalong : d.Jacross)));
  J(0, extraCol(0)) += sg * dp.dot(inequality_ ? d.dAlong : d.dAcross);
}

PositionGuide::PositionGuide(PathContext& ctx, int t, int frame, const Eigen::Vector3d& target,
                             double weight, const Eigen::Vector3d& local, int relativeTo)
    : PathTerm(pairName(ctx, t, frame, relativeTo >= 0 ? relativeTo : frame, "guide"), "guide",
               ctx, {t}, 3),
      frame_(frame), relativeTo_(relativeTo), target_(target), local_(local),
      scale_(std::sqrt(weight)) {
  declareFrame(0, frame);
  if (relativeTo >= 0) declareFrame(0, relativeTo);
}

void PositionGuide::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                            Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s = st(0, x);
  Eigen::Vector3d p = s.position(frame_, local_) - target_;
  Eigen::MatrixXd Jp;
  s.jacobianPosition(frame_, local_, Jp);
  if (relativeTo_ >= 0) {
    p -= s.position(relativeTo_);
    Eigen::MatrixXd Jr;
    s.jacobianPosition(relativeTo_, Eigen::Vector3d::Zero(), Jr);
    Jp -= Jr;
  }
  v = scale_ * p;
  addBlock(J, 0, 0, scale_ * Jp);
}

}  // namespace corvid::pathopt::internal
