// Costs and joint-space features: control, homing, static joint holds, quaternion norms.
#include <cmath>
#include <stdexcept>

#include "pathopt/features.hpp"

namespace corvid::pathopt::internal {

namespace {
int blockStart(const geometry::Scene& s, int frame) {
  const int start = s.qStart(frame);
  if (start < 0)
    throw std::logic_error("frame " + s.frame(frame).name + " has no joint in this epoch");
  return start;
}
}  // namespace

ControlAcceleration::ControlAcceleration(PathContext& ctx, int t, double weight)
    : ControlAcceleration(ctx, t, weight, {t - 2, t - 1, t}) {}

ControlAcceleration::ControlAcceleration(PathContext& ctx, int t, double weight,
                                         std::vector<int> slices)
    : PathTerm("control@" + std::to_string(t), "control", ctx, slices,
               static_cast<int>(ctx.model().robotQ.size())) {
  dt_ = ctx.layout().dt;
  scale_ = std::sqrt(weight * dt_) / (dt_ * dt_);
  coeff_ = slices.size() == 3 ? std::vector<double>{1.0, -2.0, 1.0} : std::vector<double>{1.0, -1.0};
  for (int k = 0; k < numSlices(); ++k) declareQ(k, ctx.model().robotQ);
}

std::shared_ptr<ControlAcceleration> ControlAcceleration::toRest(PathContext& ctx, int t,
                                                                 double weight) {
  return std::shared_ptr<ControlAcceleration>(
      new ControlAcceleration(ctx, t, weight, {t - 2, t - 1}));
}

void ControlAcceleration::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                                  Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& rq = ctx_.model().robotQ;
  v.setZero();
  for (int k = 0; k < numSlices(); ++k) {
    const Eigen::VectorXd& q = st(k, x).q();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rq.size(), q.size());
    for (size_t i = 0; i < rq.size(); ++i) {
      v[i] += scale_ * coeff_[k] * q[rq[i]];
      M(i, rq[i]) = scale_ * coeff_[k];
    }
    addBlock(J, 0, k, M);
  }
}

ControlGap::ControlGap(PathContext& ctx, int t, double weight)
    : PathTerm("controlGap@" + std::to_string(t), "control", ctx, {t - 1, t},
               static_cast<int>(ctx.model().robotQ.size())) {
  const double T = ctx.time(t) - ctx.time(t - 1);
  scale_ = std::sqrt(12.0 * weight / (T * T * T));
  for (int k = 0; k < 2; ++k) declareQ(k, ctx.model().robotQ);
}

std::shared_ptr<ControlGap> ControlGap::hold(PathContext& ctx, int t) {
  auto g = std::make_shared<ControlGap>(ctx, t, 1.0);
  g->scale_ = 1.0;
  return g;
}

void ControlGap::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                         Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& rq = ctx_.model().robotQ;
  v.setZero();
  for (int k = 0; k < 2; ++k) {
    const double c = k == 0 ? -1.0 : 1.0;
    const Eigen::VectorXd& q = st(k, x).q();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rq.size(), q.size());
    for (size_t i = 0; i < rq.size(); ++i) {
      v[i] += scale_ * c * q[rq[i]];
      M(i, rq[i]) = scale_ * c;
    }
    addBlock(J, 0, k, M);
  }
}

Homing::Homing(PathContext& ctx, int t, double weight, double duration)
    : PathTerm("homing@" + std::to_string(t), "homing", ctx, {t},
               static_cast<int>(ctx.model().robotQ.size())) {
  scale_ = std::sqrt(weight * duration);
  declareQ(0, ctx.model().robotQ);
}

void Homing::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                     Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& rq = ctx_.model().robotQ;
  const Eigen::VectorXd& q = st(0, x).q();
  const Eigen::VectorXd& q0 = ctx_.model().configQ0[0];
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rq.size(), q.size());
  for (size_t i = 0; i < rq.size(); ++i) {
    v[i] = scale_ * (q[rq[i]] - q0[rq[i]]);
    M(i, rq[i]) = scale_;
  }
  addBlock(J, 0, 0, M);
}

Regularisation::Regularisation(PathContext& ctx, std::vector<int> vars, Eigen::VectorXd init,
                               double weight)
    : PathTerm("regularisation", "regularisation", ctx, {},
               static_cast<int>(vars.size()), vars),
      init_(std::move(init)), scale_(std::sqrt(weight)) {
  for (size_t i = 0; i < vars.size(); ++i) declareExtra(static_cast<int>(i));
}

std::vector<std::pair<int, int>> Regularisation::pattern() const {
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < dimension(); ++i) p.emplace_back(i, i);
  return p;
}

void Regularisation::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                             Eigen::Ref<Eigen::MatrixXd> J) const {
  const auto& vars = variables();
  for (size_t i = 0; i < vars.size(); ++i) {
    v[i] = scale_ * (x[vars[i]] - init_[i]);
    J(i, extraCol(static_cast<int>(i))) = scale_;
  }
}

JointHold::JointHold(PathContext& ctx, int t, int frame, std::vector<int> entries)
    : PathTerm("hold:" + ctx.config(t).frame(frame).name + "@" + std::to_string(t), "static", ctx,
               {t - 1, t}, static_cast<int>(entries.size())) {
  const int sa = blockStart(cfg(0), frame), sb = blockStart(cfg(1), frame);
  for (int e : entries) {
    qa_.push_back(sa + e);
    qb_.push_back(sb + e);
  }
  declareQ(0, qa_);
  declareQ(1, qb_);
}

void JointHold::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                        Eigen::Ref<Eigen::MatrixXd> J) const {
  const Eigen::VectorXd& a = st(0, x).q();
  const Eigen::VectorXd& b = st(1, x).q();
  Eigen::MatrixXd Ma = Eigen::MatrixXd::Zero(qa_.size(), a.size());
  Eigen::MatrixXd Mb = Eigen::MatrixXd::Zero(qb_.size(), b.size());
  for (size_t i = 0; i < qa_.size(); ++i) {
    v[i] = b[qb_[i]] - a[qa_[i]];
    Ma(i, qa_[i]) = -1;
    Mb(i, qb_[i]) = 1;
  }
  addBlock(J, 0, 0, Ma);
  addBlock(J, 0, 1, Mb);
}

QuaternionNorm::QuaternionNorm(PathContext& ctx, int t, int frame)
    : PathTerm("quatNorm:" + ctx.config(t).frame(frame).name + "@" + std::to_string(t),
               "quaternion", ctx, {t}, 1) {
  q0_ = blockStart(cfg(0), frame) + 3;
  declareQ(0, {q0_, q0_ + 1, q0_ + 2, q0_ + 3});
}

void QuaternionNorm::compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                             Eigen::Ref<Eigen::MatrixXd> J) const {
  const Eigen::VectorXd& q = st(0, x).q();
  const Eigen::Vector4d u = q.segment<4>(q0_);
  v[0] = u.squaredNorm() - 1.0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(1, q.size());
  M.block<1, 4>(0, q0_) = 2.0 * u.transpose();
  addBlock(J, 0, 0, M);
}

}  // namespace corvid::pathopt::internal
