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
Eigen::MatrixXd normalJacobian(const geometry::SceneState& s, int a, int b,
                               const collision::DistanceResult& r) {
  Eigen::MatrixXd Jn;
  if (collision::contactNormalJacobian(s, a, b, r, Jn)) return Jn;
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
    const Eigen::Vector3d np = collision::shapeDistance(sa, pa[0], sb, pb[0]).normal;
    const Eigen::Vector3d nm = collision::shapeDistance(sa, pa[1], sb, pb[1]).normal;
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

}  // namespace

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
      dvy += w_.cy[k] * s.position(y_);
      s.jacobianPosition(y_, Eigen::Vector3d::Zero(), Jy[k]);
    }
    if (momentum_ && w_.cx[k] != 0) {
      dvx += w_.cx[k] * s.position(x_);
      s.jacobianPosition(x_, Eigen::Vector3d::Zero(), Jx[k]);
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

ImpulseApproach::ImpulseApproach(PathContext& ctx, int t, int striker, int struck, int lambdaVar,
                                 double inverseMassX, int supportX, double inverseMassY,
                                 int supportY)
    : PathTerm(pairName(ctx, t, striker, struck, "restitution"), "impulse", ctx, {t - 2, t - 1, t},
               1, {lambdaVar}),
      x_(striker), y_(struck), dt_(ctx.time(t) - ctx.time(t - 1)), invMx_(inverseMassX),
      invMy_(inverseMassY), supX_(supportX), supY_(supportY) {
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
