#include "pathopt/path_term.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace corvid::pathopt::internal {

PathContext::PathContext(const SkeletonModel& model, const SliceLayout& layout)
    : model_(model), layout_(layout) {
  for (int t = 0; t < layout.numSlices; ++t) {
    states_.push_back(std::make_unique<geometry::SceneState>(model.configs[layout.epoch[t]]));
    cached_.emplace_back();
    valid_.push_back(false);
  }
  prefix_ = std::make_unique<geometry::SceneState>(model.configs[0]);
  prefix_->setQ(model.configQ0[0]);
}

const geometry::Scene& PathContext::config(int t) const {
  return model_.configs[t < 0 ? 0 : layout_.epoch[t]];
}

const geometry::SceneState& PathContext::state(int t, const Eigen::VectorXd& x) {
  if (t < 0) return *prefix_;
  const int n = numQ(t);
  const double* seg = x.data() + layout_.varOffset[t];
  const size_t bytes = sizeof(double) * static_cast<size_t>(n);
  if (valid_[t] && std::memcmp(cached_[t].data(), seg, bytes) == 0) return *states_[t];
  if (!probing_) {
    cached_[t] = Eigen::Map<const Eigen::VectorXd>(seg, n);
    states_[t]->setQ(cached_[t]);
    valid_[t] = true;
    return *states_[t];
  }
  // A probe usually moves one entry of the slice from the cached x; every term probing
  // that entry with the same step shares its state (one slot per entry, one for the rest).
  int slot = n;
  if (valid_[t]) {
    int differing = 0, last = -1;
    for (int i = 0; i < n && differing < 2; ++i)
      if (seg[i] != cached_[t][i]) {
        ++differing;
        last = i;
      }
    if (differing == 1) slot = last;
  }
  if (probeStates_.empty()) {
    probeStates_.resize(states_.size());
    probeCached_.resize(states_.size());
  }
  if (probeStates_[t].empty()) {
    probeStates_[t].resize(static_cast<size_t>(n) + 1);
    probeCached_[t].resize(static_cast<size_t>(n) + 1);
  }
  auto& state = probeStates_[t][static_cast<size_t>(slot)];
  Eigen::VectorXd& cached = probeCached_[t][static_cast<size_t>(slot)];
  if (!state) {
    state = std::make_unique<geometry::SceneState>(model_.configs[layout_.epoch[t]]);
  } else if (cached.size() == n && std::memcmp(cached.data(), seg, bytes) == 0) {
    return *state;
  }
  cached = Eigen::Map<const Eigen::VectorXd>(seg, n);
  state->setQ(cached);
  return *state;
}

PathTerm::PathTerm(std::string name, std::string group, PathContext& ctx, std::vector<int> slices,
                   int dim, std::vector<int> extraVars)
    : ctx_(ctx), name_(std::move(name)), group_(std::move(group)), slices_(std::move(slices)),
      dim_(dim) {
  for (int t : slices_) {
    if (t < 0) {
      colOffset_.push_back(-1);
      continue;
    }
    colOffset_.push_back(static_cast<int>(vars_.size()));
    const int off = ctx.varOffset(t);
    for (int i = 0; i < ctx.numQ(t); ++i) vars_.push_back(off + i);
  }
  for (int v : extraVars) {
    extraCol_.push_back(static_cast<int>(vars_.size()));
    vars_.push_back(v);
  }
}

void PathTerm::declareFrame(int k, int frame) {
  if (colOffset_[k] < 0) return;
  for (int q : cfg(k).dofsOf(frame)) columns_.push_back(colOffset_[k] + q);
}

void PathTerm::declareQ(int k, const std::vector<int>& q) {
  if (colOffset_[k] < 0) return;
  for (int i : q) columns_.push_back(colOffset_[k] + i);
}

void PathTerm::declareExtra(int e) { columns_.push_back(extraCol_[e]); }

std::vector<std::pair<int, int>> PathTerm::pattern() const {
  std::vector<int> cols = columns_;
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  std::vector<std::pair<int, int>> p;
  for (int r = 0; r < dim_; ++r)
    for (int c : cols) p.emplace_back(r, c);
  return p;
}

void PathTerm::evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> value,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  compute(x, value, jacobian);
}

void PathTerm::addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                            Eigen::Ref<Eigen::MatrixXd> H) const {
  // Inactive inequalities (and satisfied equalities far from binding) carry multipliers at
  // the barrier's scale: their curvature is not worth an evaluation per column.
  if (weights.size() == 0 || weights.cwiseAbs().maxCoeff() < 1e-9) return;
  if (analyticCurvature_ && addExactCurvature(x, weights, H)) return;
  addNumericCurvature(x, weights, H);
}

bool PathTerm::addExactCurvature(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                 Eigen::Ref<Eigen::MatrixXd>) const {
  return false;
}

void PathTerm::addNumericCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                                   Eigen::Ref<Eigen::MatrixXd> H) const {
  std::vector<int> cols = columns_;
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  const int nv = static_cast<int>(vars_.size());
  Eigen::VectorXd v(dim_);
  Eigen::MatrixXd J0 = Eigen::MatrixXd::Zero(dim_, nv), Jp(dim_, nv);
  compute(x, v, J0);
  const Eigen::VectorXd g0 = J0.transpose() * weights;
  struct Probe {
    PathContext& ctx;
    explicit Probe(PathContext& c) : ctx(c) { ctx.setProbing(true); }
    ~Probe() { ctx.setProbing(false); }
  } probe(ctx_);
  // Forward differences of J^T w: one evaluation per column (central ones cost two and
  // gain nothing that matters for a Hessian approximation); the step balances truncation
  // against the rounding of the Jacobian entries.
  Eigen::VectorXd xp = x;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(cols.size(), cols.size());
  for (size_t i = 0; i < cols.size(); ++i) {
    const int var = vars_[cols[i]];
    const double h = 1e-7 * std::max(1.0, std::abs(x[var]));
    xp[var] = x[var] + h;
    Jp.setZero();
    compute(xp, v, Jp);
    xp[var] = x[var];
    const Eigen::VectorXd dg = (Jp.transpose() * weights - g0) / h;
    for (size_t k = 0; k < cols.size(); ++k) D(k, i) = dg[cols[k]];
  }
  for (size_t i = 0; i < cols.size(); ++i)
    for (size_t k = 0; k < cols.size(); ++k) H(cols[k], cols[i]) += 0.5 * (D(k, i) + D(i, k));
}

void PathTerm::addBlock(Eigen::Ref<Eigen::MatrixXd> J, int row0, int k,
                        const Eigen::MatrixXd& M) const {
  if (colOffset_[k] < 0) return;
  J.block(row0, colOffset_[k], M.rows(), M.cols()) += M;
}

}  // namespace corvid::pathopt::internal
