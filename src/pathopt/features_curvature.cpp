// Exact constraint curvature (sum_r w_r d2 v_r / dx2) of the kinematic features, from the
// second-order kinematics of geometry/kinematics_hessian.hpp and the distance Hessian of
// collision/distance_hessian.hpp. Impulse and PushNormal have it where the contact normal
// is smooth in closed form (vertex-vertex or vertex-face witnesses), the differences elsewhere.
#include <cmath>
#include <vector>

#include "collision/distance_hessian.hpp"
#include "collision/signed_distance.hpp"
#include "geometry/kinematics_hessian.hpp"
#include "pathopt/features.hpp"
#include "pathopt/rotation_math.hpp"

namespace corvid::pathopt::internal {

namespace {

using HRef = Eigen::Ref<Eigen::MatrixXd>;

Eigen::Quaterniond basisQuat(int i) {
  Eigen::Quaterniond e(0, 0, 0, 0);
  if (i == 0)
    e.w() = 1;
  else
    e.vec()[i - 1] = 1;
  return e;
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()); }

/// One factor of a quaternion product: the world quaternion of `frame` at window slice `k`,
/// conjugated or not.
struct QuatFactor {
  int k, frame;
  bool conj;
  const geometry::SceneState* s;
};

/// The product with factor i replaced by the basis quaternion bi and factor j by bj
/// (i, j = -1: unchanged).
Eigen::Quaterniond product(const std::vector<QuatFactor>& f, int i, int bi, int j, int bj) {
  Eigen::Quaterniond p = Eigen::Quaterniond::Identity();
  for (int m = 0; m < static_cast<int>(f.size()); ++m) {
    Eigen::Quaterniond q = m == i ? basisQuat(bi) : m == j ? basisQuat(bj) : f[m].s->pose(f[m].frame).rot;
    if (f[m].conj) q = q.conjugate();
    p = p * q;
  }
  return p;
}

}  // namespace

/// Curvature of lam4 . (product of the factors), the product multilinear in the raw
/// quaternions: each factor's own second derivative weighted by the partial gradient, plus
/// the cross terms J_X^T B_XY J_Y of every pair. blk(k, l) is the local Hessian block of
/// window slices k and l; factors of prefix slices (no variables) have active false.
template <class Block>
void addQuaternionProductCurvature(const std::vector<QuatFactor>& f, const std::vector<bool>& active,
                                   const Eigen::Vector4d& lam4, Block blk) {
  const int nf = static_cast<int>(f.size());
  std::vector<Eigen::MatrixXd> Jq(nf);
  for (int m = 0; m < nf; ++m) {
    if (!active[f[m].k]) continue;
    f[m].s->jacobianQuaternion(f[m].frame, Jq[m]);
    Eigen::Vector4d g;
    for (int i = 0; i < 4; ++i) g[i] = lam4.dot(wxyz(product(f, m, i, -1, 0)));
    geometry::addQuaternionHessian(*f[m].s, f[m].frame, g, blk(f[m].k, f[m].k));
  }
  for (int m = 0; m < nf; ++m)
    for (int l = m + 1; l < nf; ++l) {
      if (!active[f[m].k] || !active[f[l].k]) continue;
      Eigen::Matrix4d B;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) B(i, j) = lam4.dot(wxyz(product(f, m, i, l, j)));
      const Eigen::MatrixXd C = Jq[m].transpose() * B * Jq[l];
      blk(f[m].k, f[l].k) += C;
      blk(f[l].k, f[m].k) += C.transpose();
    }
}

bool QuaternionNorm::addExactCurvature(const Eigen::VectorXd&, const Eigen::VectorXd& w,
                                       HRef H) const {
  if (colOffset(0) < 0) return true;
  for (int i = 0; i < 4; ++i) H(colOffset(0) + q0_ + i, colOffset(0) + q0_ + i) += 2.0 * w[0];
  return true;
}

bool PositionHold::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                     HRef H) const {
  const Eigen::Vector3d lam = w.head<3>();
  for (int k = 0; k < 2; ++k) {
    if (colOffset(k) < 0) continue;
    const auto& s = st(k, x);
    geometry::addPointHessian(s, frame_, s.position(frame_), k == 0 ? Eigen::Vector3d(-lam) : lam,
                              block(H, k));
  }
  return true;
}

bool RotationHold::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                     HRef H) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const double sg = hemisphere(s0.pose(frame_).rot.conjugate() * s1.pose(frame_).rot);
  const std::vector<QuatFactor> f = {{0, frame_, true, &s0}, {1, frame_, false, &s1}};
  // Projected rows weigh the full ones by across_ w.
  const Eigen::Vector3d wf = projected_ ? Eigen::Vector3d(across_ * w.head<2>()) : Eigen::Vector3d(w.head<3>());
  addQuaternionProductCurvature(f, {colOffset(0) >= 0, colOffset(1) >= 0},
                                sg * Eigen::Vector4d(0, wf[0], wf[1], wf[2]),
                                [&](int k, int l) { return block(H, k, l); });
  return true;
}

bool RelativePoseHold::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                         HRef H) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const Eigen::Vector3d lam = w.head<3>();
  if (colOffset(0) >= 0) geometry::addRelativePositionHessian(s0, parent_, child_, -lam, block(H, 0));
  if (colOffset(1) >= 0) geometry::addRelativePositionHessian(s1, parent_, child_, lam, block(H, 1));
  const Eigen::Quaterniond A = s0.pose(child_).rot, B = s0.pose(parent_).rot;
  const Eigen::Quaterniond C = s1.pose(parent_).rot, D = s1.pose(child_).rot;
  const double sg = hemisphere(A.conjugate() * B * C.conjugate() * D);
  const std::vector<QuatFactor> f = {
      {0, child_, true, &s0}, {0, parent_, false, &s0}, {1, parent_, true, &s1}, {1, child_, false, &s1}};
  addQuaternionProductCurvature(f, {colOffset(0) >= 0, colOffset(1) >= 0},
                                sg * Eigen::Vector4d(0, w[3], w[4], w[5]),
                                [&](int k, int l) { return block(H, k, l); });
  return true;
}

bool WorldAcceleration::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                          HRef H) const {
  const double c[3] = {1.0 / dt_, -2.0 / dt_, 1.0 / dt_};
  for (int k = 0; k < 3; ++k) {
    if (colOffset(k) < 0) continue;
    const auto& s = st(k, x);
    geometry::addPointHessian(s, frame_, s.position(frame_), c[k] * Eigen::Vector3d(w.head<3>()),
                              block(H, k));
  }
  return true;
}

bool FlightContinuity::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                         HRef H) const {
  for (int k = 0; k < 4; ++k) {
    if (colOffset(k) < 0) continue;
    const auto& s = st(k, x);
    geometry::addPointHessian(s, frame_, s.position(frame_), c_[k] * Eigen::Vector3d(w.head<3>()),
                              block(H, k));
  }
  return true;
}

bool PlanarAcceleration::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                           HRef H) const {
  const double* c = c_;
  std::vector<Eigen::MatrixXd> Jp;
  const Eigen::Vector3d dv = velocityChange(x, Jp);
  // L = m . dv with m = R_support (w0, w1, 0), a vector fixed on the support at slice t.
  const auto& s2 = st(2, x);
  const Eigen::Vector3d local(w[0], w[1], 0);
  const Eigen::Vector3d m = s2.rotation(support_) * local;
  for (int k = 0; k < 3; ++k) {
    if (colOffset(k) < 0) continue;
    const auto& s = st(k, x);
    geometry::addPointHessian(s, frame_, s.position(frame_, centre_), c[k] * m, block(H, k));
  }
  if (colOffset(2) < 0) return true;
  geometry::addVectorHessian(s2, support_, local, dv, block(H, 2));
  Eigen::MatrixXd Jm;
  s2.jacobianVector(support_, local, Jm);
  for (int k = 0; k < 3; ++k) {
    if (colOffset(k) < 0) continue;
    const Eigen::MatrixXd C = Jm.transpose() * (c[k] * Jp[k]);
    block(H, 2, k) += C;
    block(H, k, 2) += C.transpose();
  }
  return true;
}

bool Distance::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                 HRef H) const {
  if (colOffset(0) < 0) return true;
  const auto& s = st(0, x);
  const collision::DistanceResult r = collision::frameDistance(s, a_, b_);
  // Parallel faces or edges (a box resting flat, a capsule along a face) make the distance
  // the minimum of smooth pieces, which has no Hessian there: such pairs keep the
  // differences (which see the kink as large curvature) instead of one piece's Hessian.
  return collision::addDistanceHessian(s, a_, b_, r, sign_ * w[0], block(H, 0), false) ==
         collision::WitnessCase::kExact;
}

bool Inside::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                               HRef H) const {
  if (colOffset(0) < 0) return true;
  const Eigen::Vector3d lam(w[0] - w[1], w[2] - w[3], w[4] - w[5]);
  geometry::addRelativePositionHessian(st(0, x), object_, point_, lam, block(H, 0));
  return true;
}

bool Above::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                              HRef H) const {
  if (colOffset(0) < 0) return true;
  const Eigen::Vector3d lam(w[0] - w[1], w[2] - w[3], 0);
  geometry::addRelativePositionHessian(st(0, x), support_, object_, lam, block(H, 0));
  return true;
}

// v = sg dp . R_support aL(theta): the object's positions at both slices, the support's
// rotation at t and the push angle theta (the extra column).
bool PushLine::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                 HRef H) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const double theta = x[variables()[extraCol(0)]];
  const double sg = inequality_ ? -1.0 : 1.0;
  const double c = std::cos(theta), sn = std::sin(theta);
  const Eigen::Vector3d aL = inequality_ ? Eigen::Vector3d(c, sn, 0) : Eigen::Vector3d(-sn, c, 0);
  const Eigen::Vector3d daL = inequality_ ? Eigen::Vector3d(-sn, c, 0) : Eigen::Vector3d(-c, -sn, 0);
  const Eigen::Matrix3d& R = s1.rotation(support_);
  const Eigen::Vector3d p0 = s0.position(y_), p1 = s1.position(y_), dp = p1 - p0;
  const double ws = w[0] * sg;
  const int e = extraCol(0);
  H(e, e) += -ws * dp.dot(R * aL);
  Eigen::MatrixXd Ja, Jb, J0, J1;
  s1.jacobianVector(support_, ws * aL, Ja);
  s1.jacobianVector(support_, ws * daL, Jb);
  s1.jacobianPosition(y_, Eigen::Vector3d::Zero(), J1);
  if (colOffset(1) >= 0) {
    geometry::addPointHessian(s1, y_, p1, R * (ws * aL), block(H, 1));
    geometry::addVectorHessian(s1, support_, ws * aL, dp, block(H, 1));
    const Eigen::MatrixXd C11 = Ja.transpose() * J1;
    block(H, 1) += C11 + C11.transpose();
    const Eigen::VectorXd g1 = J1.transpose() * (R * (ws * daL)) + Jb.transpose() * dp;
    H.block(e, colOffset(1), 1, g1.size()) += g1.transpose();
    H.block(colOffset(1), e, g1.size(), 1) += g1;
  }
  if (colOffset(0) >= 0) {
    s0.jacobianPosition(y_, Eigen::Vector3d::Zero(), J0);
    geometry::addPointHessian(s0, y_, p0, -(R * (ws * aL)), block(H, 0));
    const Eigen::VectorXd g0 = -J0.transpose() * (R * (ws * daL));
    H.block(e, colOffset(0), 1, g0.size()) += g0.transpose();
    H.block(colOffset(0), e, g0.size(), 1) += g0;
    if (colOffset(1) >= 0) {
      const Eigen::MatrixXd C10 = -Ja.transpose() * J0;
      block(H, 1, 0) += C10;
      block(H, 0, 1) += C10.transpose();
    }
  }
  return true;
}

bool Impulse::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                HRef H) const {
  const int n = static_cast<int>(w_.slices.size());
  const int kc = w_.contact;
  const int rows = support_ >= 0 ? 2 : 3;
  const auto& sc = st(kc, x);
  const collision::DistanceResult r = collision::frameDistance(sc, x_, y_);
  const double lambda = x[variables()[extraCol(0)]];
  // L = mu . (R + lambda c) + mu' . (m_x dv_x + R), mu = sum_i w_i P_i, mu' likewise over the
  // momentum rows; P_i = e_i, or the support's x and y axes at the contact slice.
  const Eigen::Vector3d ml(w[0], w[1], rows == 3 ? w[2] : 0.0);
  Eigen::Vector3d mlp = Eigen::Vector3d::Zero();
  if (momentum_) mlp = Eigen::Vector3d(w[rows], w[rows + 1], rows == 3 ? w[rows + 2] : 0.0);
  const Eigen::Matrix3d Rs = support_ >= 0 ? sc.rotation(support_) : Eigen::Matrix3d::Identity();
  const Eigen::Vector3d mu = Rs * ml, mup = Rs * mlp;
  Eigen::MatrixXd Jn;
  Eigen::MatrixXd Hn = Eigen::MatrixXd::Zero(ctx_.numQ(slice(kc)), ctx_.numQ(slice(kc)));
  if (colOffset(kc) >= 0 && !collision::addNormalHessian(sc, x_, y_, r, mu, lambda, Hn, Jn))
    return false;
  Eigen::Vector3d dvx = w_.constX, dvy = w_.constY;
  std::vector<Eigen::MatrixXd> Jy(n), Jx(n);
  for (int k = 0; k < n; ++k) {
    const auto& s = st(k, x);
    const bool active = colOffset(k) >= 0;
    if (w_.cy[k] != 0) {
      dvy += w_.cy[k] * s.position(y_, cy_);
      if (active) {
        s.jacobianPosition(y_, cy_, Jy[k]);
        geometry::addPointHessian(s, y_, s.position(y_, cy_), my_ * w_.cy[k] * (mu + mup), block(H, k));
      }
    }
    if (momentum_ && w_.cx[k] != 0) {
      dvx += w_.cx[k] * s.position(x_, cx_);
      if (active) {
        s.jacobianPosition(x_, cx_, Jx[k]);
        geometry::addPointHessian(s, x_, s.position(x_, cx_), mx_ * w_.cx[k] * mup, block(H, k));
      }
    }
  }
  if (colOffset(kc) < 0) return true;
  block(H, kc) += Hn;
  const int lc = extraCol(0), c0 = colOffset(kc), nc = static_cast<int>(Jn.cols());
  Eigen::RowVectorXd dLdq = mu.transpose() * Jn;  // d2 L / d lambda dq at the contact slice
  if (support_ >= 0) {
    const Eigen::Vector3d dir = my_ * dvy + lambda * r.normal;
    const Eigen::Vector3d mom = mx_ * dvx + my_ * dvy;
    geometry::addVectorHessian(sc, support_, ml, dir, block(H, kc));
    if (momentum_) geometry::addVectorHessian(sc, support_, mlp, mom, block(H, kc));
    Eigen::MatrixXd Jm, Jmp;
    sc.jacobianVector(support_, ml, Jm);
    sc.jacobianVector(support_, mlp, Jmp);
    dLdq += r.normal.transpose() * Jm;
    for (int k = 0; k < n; ++k) {
      if (colOffset(k) < 0) continue;
      Eigen::MatrixXd dDir = Eigen::MatrixXd::Zero(3, ctx_.numQ(slice(k)));
      Eigen::MatrixXd dMom = dDir;
      if (w_.cy[k] != 0) {
        dDir += my_ * w_.cy[k] * Jy[k];
        dMom += my_ * w_.cy[k] * Jy[k];
      }
      if (momentum_ && w_.cx[k] != 0) dMom += mx_ * w_.cx[k] * Jx[k];
      if (k == kc) dDir += lambda * Jn;
      Eigen::MatrixXd C = Jm.transpose() * dDir;
      if (momentum_) C += Jmp.transpose() * dMom;
      block(H, kc, k) += C;
      block(H, k, kc) += C.transpose();
    }
  }
  H.block(lc, c0, 1, nc) += dLdq;
  H.block(c0, lc, nc, 1) += dLdq.transpose();
  return true;
}

// v = n . R_support aL(theta), aL the push direction (along) or its normal (across) in the
// support's plane; theta is the extra column.
bool PushNormal::addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& w,
                                   HRef H) const {
  if (colOffset(0) < 0) return true;
  const auto& s = st(0, x);
  const collision::DistanceResult r = collision::frameDistance(s, x_, y_);
  const double theta = x[variables()[extraCol(0)]];
  const double c = std::cos(theta), sn = std::sin(theta);
  const Eigen::Vector3d aL = inequality_ ? Eigen::Vector3d(c, sn, 0) : Eigen::Vector3d(-sn, c, 0);
  const Eigen::Vector3d daL = inequality_ ? Eigen::Vector3d(-sn, c, 0) : Eigen::Vector3d(-c, -sn, 0);
  const Eigen::Matrix3d& R = s.rotation(support_);
  const Eigen::Vector3d axis = R * aL;
  Eigen::MatrixXd Jn, Ja, Jb;
  Eigen::MatrixXd Hn = Eigen::MatrixXd::Zero(ctx_.numQ(slice(0)), ctx_.numQ(slice(0)));
  if (!collision::addNormalHessian(s, x_, y_, r, axis, w[0], Hn, Jn)) return false;
  block(H, 0) += Hn;
  geometry::addVectorHessian(s, support_, aL, w[0] * r.normal, block(H, 0));
  s.jacobianVector(support_, aL, Ja);
  s.jacobianVector(support_, daL, Jb);
  const Eigen::MatrixXd C = w[0] * (Jn.transpose() * Ja);
  block(H, 0) += C + C.transpose();
  const int e = extraCol(0);
  H(e, e) += -w[0] * r.normal.dot(axis);
  const Eigen::VectorXd g = w[0] * (Jn.transpose() * (R * daL) + Jb.transpose() * r.normal);
  H.block(e, colOffset(0), 1, g.size()) += g.transpose();
  H.block(colOffset(0), e, g.size(), 1) += g;
  return true;
}

}  // namespace corvid::pathopt::internal
