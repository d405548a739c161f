// World-pose features: holds across switches, flight, sliding.
#include <cmath>
#include <stdexcept>

#include "pathopt/features.hpp"
#include "pathopt/rotation_math.hpp"

namespace corvid::pathopt::internal {

namespace {
std::string at(const PathContext& ctx, int t, int frame, const char* what) {
  return std::string(what) + ":" + ctx.config(t).frame(frame).name + "@" + std::to_string(t);
}
}  // namespace

RelativePoseHold::RelativePoseHold(PathContext& ctx, int t, int child, int parent)
    : PathTerm(at(ctx, t, child, "relHold"), "static", ctx, {t - 1, t}, 6),
      child_(child), parent_(parent) {
  for (int k = 0; k < 2; ++k) {
    declareFrame(k, child);
    declareFrame(k, parent);
  }
}

void RelativePoseHold::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                               Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  Eigen::MatrixXd J0, J1;
  const Eigen::Vector3d r0 = s0.relativePosition(parent_, child_, &J0);
  const Eigen::Vector3d r1 = s1.relativePosition(parent_, child_, &J1);
  v.head<3>() = r1 - r0;
  addBlock(J, 0, 0, -J0);
  addBlock(J, 0, 1, J1);

  const Eigen::Quaterniond A = s0.pose(child_).rot, B = s0.pose(parent_).rot;
  const Eigen::Quaterniond C = s1.pose(parent_).rot, D = s1.pose(child_).rot;
  const Eigen::Quaterniond Q = A.conjugate() * B * C.conjugate() * D;
  const double sg = hemisphere(Q);
  v.tail<3>() = sg * Q.vec();
  Eigen::MatrixXd WA, WB, WC, WD;
  s0.jacobianAngular(child_, WA);
  s0.jacobianAngular(parent_, WB);
  s1.jacobianAngular(parent_, WC);
  s1.jacobianAngular(child_, WD);
  const Eigen::Matrix3d MA = -0.5 * sg * sandwich(A.conjugate(), B * C.conjugate() * D);
  const Eigen::Matrix3d MB = 0.5 * sg * sandwich(A.conjugate(), B * C.conjugate() * D);
  const Eigen::Matrix3d MC = -0.5 * sg * sandwich(A.conjugate() * B * C.conjugate(), D);
  const Eigen::Matrix3d MD = 0.5 * sg * sandwich(A.conjugate() * B * C.conjugate(), D);
  addBlock(J, 3, 0, MA * WA + MB * WB);
  addBlock(J, 3, 1, MC * WC + MD * WD);
}

PositionHold::PositionHold(PathContext& ctx, int t, int frame)
    : PathTerm(at(ctx, t, frame, "posHold"), "continuity", ctx, {t - 1, t}, 3), frame_(frame) {
  declareFrame(0, frame);
  declareFrame(1, frame);
}

void PositionHold::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                           Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  v = s1.position(frame_) - s0.position(frame_);
  Eigen::MatrixXd J0, J1;
  s0.jacobianPosition(frame_, Eigen::Vector3d::Zero(), J0);
  s1.jacobianPosition(frame_, Eigen::Vector3d::Zero(), J1);
  addBlock(J, 0, 0, -J0);
  addBlock(J, 0, 1, J1);
}

RotationHold::RotationHold(PathContext& ctx, int t, int frame)
    : PathTerm(at(ctx, t, frame, "rotHold"), "dynamics", ctx, {t - 1, t}, 3), frame_(frame) {
  declareFrame(0, frame);
  declareFrame(1, frame);
}

RotationHold::RotationHold(PathContext& ctx, int t, int frame, const Eigen::Vector3d& freeAxis)
    : PathTerm(at(ctx, t, frame, "tiltHold"), "dynamics", ctx, {t - 1, t}, 2), frame_(frame),
      projected_(true) {
  const Eigen::Vector3d u = freeAxis.normalized();
  const Eigen::Vector3d e = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  across_.col(0) = (e - u * u.dot(e)).normalized();
  across_.col(1) = u.cross(across_.col(0));
  declareFrame(0, frame);
  declareFrame(1, frame);
}

void RotationHold::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                           Eigen::Ref<Eigen::MatrixXd> J) const {
  if (!projected_) {
    full(x, v, J);
    return;
  }
  Eigen::Vector3d v3;
  Eigen::MatrixXd J3 = Eigen::MatrixXd::Zero(3, J.cols());
  full(x, v3, J3);
  v = across_.transpose() * v3;
  J += across_.transpose() * J3;
}

void RotationHold::full(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                        Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const Eigen::Quaterniond a = s0.pose(frame_).rot, b = s1.pose(frame_).rot;
  const Eigen::Quaterniond Q = a.conjugate() * b;
  const double sg = hemisphere(Q);
  v = sg * Q.vec();
  const Eigen::Matrix3d M = 0.5 * sg * sandwich(a.conjugate(), b);
  Eigen::MatrixXd W0, W1;
  s0.jacobianAngular(frame_, W0);
  s1.jacobianAngular(frame_, W1);
  addBlock(J, 0, 0, -M * W0);
  addBlock(J, 0, 1, M * W1);
}

WorldAcceleration::WorldAcceleration(PathContext& ctx, int t, int frame,
                                     const Eigen::Vector3d& acceleration)
    : PathTerm(at(ctx, t, frame, acceleration.isZero() ? "zeroAcc" : "gravity"), "dynamics", ctx,
               {t - 2, t - 1, t}, 3),
      frame_(frame), dt_(ctx.layout().dt), target_(acceleration) {
  for (int k = 0; k < 3; ++k) declareFrame(k, frame);
}

void WorldAcceleration::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                                Eigen::Ref<Eigen::MatrixXd> J) const {
  const double c[3] = {1.0 / dt_, -2.0 / dt_, 1.0 / dt_};
  v = -target_ * dt_;
  for (int k = 0; k < 3; ++k) {
    const auto& s = st(k, x);
    v += c[k] * s.position(frame_);
    Eigen::MatrixXd Jp;
    s.jacobianPosition(frame_, Eigen::Vector3d::Zero(), Jp);
    addBlock(J, 0, k, c[k] * Jp);
  }
}

AngularAcceleration::AngularAcceleration(PathContext& ctx, int t, int frame)
    : PathTerm(at(ctx, t, frame, "zeroAngAcc"), "dynamics", ctx, {t - 2, t - 1, t}, 3),
      frame_(frame), dt_(ctx.layout().dt) {
  for (int k = 0; k < 3; ++k) declareFrame(k, frame);
}

Eigen::Vector3d angularVelocityChange(const geometry::SceneState& s0, const geometry::SceneState& s1,
                                      const geometry::SceneState& s2, int frame, double dt,
                                      Eigen::MatrixXd J[3]) {
  const Eigen::Quaterniond a = s0.pose(frame).rot, b = s1.pose(frame).rot, c = s2.pose(frame).rot;
  // World-frame rotations from one slice to the next; a world angular velocity w at the
  // later slice changes Q by 0.5 (0, w) Q, at the earlier one by -0.5 Q (0, w).
  const Eigen::Quaterniond Q1 = b * a.conjugate(), Q2 = c * b.conjugate();
  const double g1 = hemisphere(Q1), g2 = hemisphere(Q2), k = 2.0 / dt;
  const Eigen::Quaterniond one = Eigen::Quaterniond::Identity();
  Eigen::MatrixXd W0, W1, W2;
  s0.jacobianAngular(frame, W0);
  s1.jacobianAngular(frame, W1);
  s2.jacobianAngular(frame, W2);
  J[0] = (0.5 * k * g1 * sandwich(Q1, one)) * W0;
  J[1] = (-0.5 * k * (g2 * sandwich(Q2, one) + g1 * sandwich(one, Q1))) * W1;
  J[2] = (0.5 * k * g2 * sandwich(one, Q2)) * W2;
  return k * (g2 * Q2.vec() - g1 * Q1.vec());
}

void AngularAcceleration::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                                  Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& s0 = st(0, x);
  const auto& s1 = st(1, x);
  const auto& s2 = st(2, x);
  const Eigen::Quaterniond a = s0.pose(frame_).rot, b = s1.pose(frame_).rot,
                           c = s2.pose(frame_).rot;
  const Eigen::Quaterniond Q1 = b * a.conjugate(), Q2 = c * b.conjugate();
  const double g1 = hemisphere(Q1), g2 = hemisphere(Q2), k = 2.0 / dt_;
  v = k * (g2 * Q2.vec() - g1 * Q1.vec());
  const Eigen::Quaterniond one = Eigen::Quaterniond::Identity();
  Eigen::MatrixXd W0, W1, W2;
  s0.jacobianAngular(frame_, W0);
  s1.jacobianAngular(frame_, W1);
  s2.jacobianAngular(frame_, W2);
  addBlock(J, 0, 0, (0.5 * k * g1 * sandwich(Q1, one)) * W0);
  addBlock(J, 0, 1, (-0.5 * k * (g2 * sandwich(Q2, one) + g1 * sandwich(one, Q1))) * W1);
  addBlock(J, 0, 2, (0.5 * k * g2 * sandwich(one, Q2)) * W2);
}

PlanarAcceleration::PlanarAcceleration(PathContext& ctx, int t, int frame, int support,
                                       const Eigen::Vector3d& centre)
    : PathTerm(at(ctx, t, frame, "slide"), "dynamics", ctx, {t - 2, t - 1, t}, 2),
      frame_(frame), support_(support), centre_(centre) {
  if (ctx.layout().level == BoundLevel::kPath) {
    const double dt = ctx.layout().dt;
    c_[0] = 1.0 / dt;
    c_[1] = -2.0 / dt;
    c_[2] = 1.0 / dt;
  } else {
    const double T1 = ctx.time(t - 1) - ctx.time(t - 2), T2 = ctx.time(t) - ctx.time(t - 1);
    if (!(T1 > 0 && T2 > 0))
      throw std::logic_error("PlanarAcceleration: slices " + std::to_string(t - 2) + ".." +
                             std::to_string(t) + " are not in time order");
    c_[0] = 1.0 / T1;
    c_[1] = -1.0 / T1 - 1.0 / T2;
    c_[2] = 1.0 / T2;
  }
  for (int k = 0; k < 3; ++k) declareFrame(k, frame);
  declareFrame(2, support);
}

Eigen::Vector3d PlanarAcceleration::velocityChange(const Eigen::VectorXd& x,
                                                   std::vector<Eigen::MatrixXd>& Jp) const {
  const double* c = c_;
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
  Jp.assign(3, Eigen::MatrixXd());
  for (int k = 0; k < 3; ++k) {
    const auto& s = st(k, x);
    dv += c[k] * s.position(frame_, centre_);
    s.jacobianPosition(frame_, centre_, Jp[k]);
  }
  return dv;
}

void PlanarAcceleration::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                                 Eigen::Ref<Eigen::MatrixXd> J) const {
  const double* c = c_;
  std::vector<Eigen::MatrixXd> Jp;
  const Eigen::Vector3d dv = velocityChange(x, Jp);
  const auto& s2 = st(2, x);
  const Eigen::Matrix3d& R = s2.rotation(support_);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d axis = R.col(i);
    v[i] = axis.dot(dv);
    for (int k = 0; k < 3; ++k) addBlock(J, i, k, c[k] * axis.transpose() * Jp[k]);
    Eigen::MatrixXd Ja;
    s2.jacobianVector(support_, Eigen::Vector3d::Unit(i), Ja);
    addBlock(J, i, 2, dv.transpose() * Ja);
  }
}

FlightContinuity::FlightContinuity(PathContext& ctx, int d, int frame,
                                   const Eigen::Vector3d& gravity)
    : PathTerm(at(ctx, d - 1, frame, "flight"), "dynamics", ctx, {d - 3, d - 2, d - 1, d}, 3),
      frame_(frame) {
  const double T1 = ctx.time(d - 2) - ctx.time(d - 3), T2 = ctx.time(d) - ctx.time(d - 1);
  if (!(T1 > 0 && T2 > 0))
    throw std::logic_error("FlightContinuity: slices " + std::to_string(d - 3) + " to " +
                           std::to_string(d) + " are not in time order");
  c_[0] = -1.0 / T1;
  c_[1] = 1.0 / T1;
  c_[2] = 1.0 / T2;
  c_[3] = -1.0 / T2;
  offset_ = 0.5 * (T1 + T2) * gravity;
  for (int j = 0; j < 4; ++j) declareFrame(j, frame);
}

void FlightContinuity::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                               Eigen::Ref<Eigen::MatrixXd> J) const {
  v = offset_;
  for (int k = 0; k < 4; ++k) {
    const auto& s = st(k, x);
    v += c_[k] * s.position(frame_);
    Eigen::MatrixXd Jp;
    s.jacobianPosition(frame_, Eigen::Vector3d::Zero(), Jp);
    addBlock(J, 0, k, c_[k] * Jp);
  }
}

ThrowSwing::ThrowSwing(PathContext& ctx, int start, int release, int next, int frame,
                       double gravity, double weight)
    : PathTerm(at(ctx, release, frame, "throwSwing"), "control", ctx, {start, release, next}, 3),
      frame_(frame), scale_(std::sqrt(weight)) {
  const double Th = ctx.time(release) - ctx.time(start), Tf = ctx.time(next) - ctx.time(release);
  if (!(Th > 0 && Tf > 0))
    throw std::logic_error("ThrowSwing: slices " + std::to_string(start) + ", " +
                           std::to_string(release) + ", " + std::to_string(next) +
                           " are not in time order");
  const double k = Th / (2.0 * Tf);
  c_[0] = -1.0;
  c_[1] = 1.0 + k;
  c_[2] = -k;
  offset_ = Eigen::Vector3d(0, 0, -0.25 * Th * Tf * gravity);
  for (int j = 0; j < 3; ++j) declareFrame(j, frame);
}

void ThrowSwing::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                         Eigen::Ref<Eigen::MatrixXd> J) const {
  v = scale_ * offset_;
  for (int k = 0; k < 3; ++k) {
    const auto& s = st(k, x);
    v += scale_ * c_[k] * s.position(frame_);
    Eigen::MatrixXd Jp;
    s.jacobianPosition(frame_, Eigen::Vector3d::Zero(), Jp);
    addBlock(J, 0, k, scale_ * c_[k] * Jp);
  }
}

JointAcceleration::JointAcceleration(PathContext& ctx, int t, int frame, int entry)
    : PathTerm(at(ctx, t, frame, "jointAcc"), "dynamics", ctx, {t - 2, t - 1, t}, 1),
      dt_(ctx.layout().dt) {
  for (int k = 0; k < 3; ++k) {
    const int s = cfg(k).qStart(frame);
    if (s < 0) throw std::logic_error("JointAcceleration: no joint at slice " + std::to_string(slice(k)));
    q_[k] = s + entry;
    declareQ(k, {q_[k]});
  }
}

void JointAcceleration::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                                Eigen::Ref<Eigen::MatrixXd> J) const {
  const double c[3] = {1.0 / dt_, -2.0 / dt_, 1.0 / dt_};
  v[0] = 0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd& q = st(k, x).q();
    v[0] += c[k] * q[q_[k]];
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(1, q.size());
    M(0, q_[k]) = c[k];
    addBlock(J, 0, k, M);
  }
}

}  // namespace corvid::pathopt::internal
