#include "optim/ipopt_adapter_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <unordered_map>

namespace corvid::optim::internal {
namespace {
constexpr double kIpoptInf = 1e19;
double clipInf(double v) { return std::max(-kIpoptInf, std::min(kIpoptInf, v)); }
}  // namespace

IpoptAdapter::IpoptAdapter(const Problem& problem, const Eigen::VectorXd& x0,
                           const SolverOptions& options, const Multipliers* warm)
    : problem_(problem), x0_(x0), options_(options), warm_(warm) {
  n_ = problem.numVariables();
  const KindStructure& eq = problem.structure(TermKind::kEquality);
  const KindStructure& in = problem.structure(TermKind::kInequality);
  mEq_ = eq.rows;
  mIneq_ = in.rows;
  jacRow_ = eq.row;
  jacCol_ = eq.col;
  for (size_t i = 0; i < in.row.size(); ++i) {
    jacRow_.push_back(in.row[i] + mEq_);
    jacCol_.push_back(in.col[i]);
  }
  if (options.hessian == HessianMode::kGaussNewton) {
    // Entries of each cost row (contiguous, see Problem::addTerm), then all pairs (lower
    // triangle) of those entries. Consecutive rows over the same columns (every row of a
    // term declared dense) share one table of Hessian slots.
    const KindStructure& cs = problem.structure(TermKind::kCost);
    std::unordered_map<long long, int> index;
    costRowStart_.assign(cs.rows + 1, 0);
    for (size_t e = 0; e < cs.row.size(); ++e) ++costRowStart_[cs.row[e] + 1];
    for (int r = 0; r < cs.rows; ++r) costRowStart_[r + 1] += costRowStart_[r];
    costRowTable_.assign(cs.rows, -1);
    for (int r = 0; r < cs.rows; ++r) {
      const int first = costRowStart_[r], m = costRowStart_[r + 1] - first;
      if (r > 0 && costRowStart_[r] - costRowStart_[r - 1] == m &&
          std::equal(cs.col.begin() + first, cs.col.begin() + first + m,
                     cs.col.begin() + costRowStart_[r - 1])) {
        costRowTable_[r] = costRowTable_[r - 1];
        continue;
      }
      costRowTable_[r] = static_cast<int>(pairTables_.size());
      pairTables_.emplace_back();
      std::vector<int>& table = pairTables_.back();
      for (int a = 0; a < m; ++a) {
        for (int b = 0; b <= a; ++b) {
          const int ca = std::max(cs.col[first + a], cs.col[first + b]);
          const int cb = std::min(cs.col[first + a], cs.col[first + b]);
          const long long key = static_cast<long long>(ca) * n_ + cb;
          auto it = index.find(key);
          if (it == index.end()) {
            it = index.emplace(key, static_cast<int>(hessRow_.size())).first;
            hessRow_.push_back(ca);
            hessCol_.push_back(cb);
          }
          table.push_back(it->second);
        }
      }
    }
    for (size_t k = 0; k < hessRow_.size(); ++k)
      if (hessRow_[k] == hessCol_[k]) hessDiagonal_.push_back(static_cast<int>(k));
    if (options.constraintCurvature) {
      const auto& terms = problem.terms();
      for (size_t t = 0; t < terms.size(); ++t) {
        const BoundTerm& bt = terms[t];
        if (bt.kind == TermKind::kCost || !bt.term->hasCurvature()) continue;
        CurvatureTerm ct;
        ct.term = static_cast<int>(t);
        ct.rowStart = problem.termRow(static_cast<int>(t)) + (bt.kind == TermKind::kInequality ? mEq_ : 0);
        std::vector<int> cols;
        auto pat = bt.term->pattern();
        const auto& vars = bt.term->variables();
        if (pat.empty())
          for (size_t c = 0; c < vars.size(); ++c) cols.push_back(static_cast<int>(c));
        for (auto [r, c] : pat) cols.push_back(c);
        std::sort(cols.begin(), cols.end());
        cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
        for (size_t a = 0; a < cols.size(); ++a) {
          for (size_t b = 0; b <= a; ++b) {
            int la = cols[a], lb = cols[b];
            int ca = vars[la], cb = vars[lb];
            if (ca < cb) {
              std::swap(ca, cb);
              std::swap(la, lb);
            }
            const long long key = static_cast<long long>(ca) * n_ + cb;
            auto it = index.find(key);
            int k;
            if (it == index.end()) {
              k = static_cast<int>(hessRow_.size());
              index.emplace(key, k);
              hessRow_.push_back(ca);
              hessCol_.push_back(cb);
            } else {
              k = it->second;
            }
            ct.localA.push_back(la);
            ct.localB.push_back(lb);
            ct.index.push_back(k);
          }
        }
        curvatureScratch_.emplace_back(vars.size(), vars.size());
        curvature_.push_back(std::move(ct));
      }
    }
  }
}

bool IpoptAdapter::update(const Ipopt::Number* x) {
  if (cacheValid_ && std::memcmp(cachedX_.data(), x, sizeof(double) * n_) == 0) return evalOk_;
  cachedX_ = Eigen::Map<const Eigen::VectorXd>(x, n_);
  cacheValid_ = true;
  try {
    problem_.evaluate(cachedX_, eval_);
    evalOk_ = eval_.cost.value.allFinite() && eval_.cost.jacobian.allFinite() &&
              eval_.equality.value.allFinite() && eval_.equality.jacobian.allFinite() &&
              eval_.inequality.value.allFinite() && eval_.inequality.jacobian.allFinite();
  } catch (const std::exception&) {
    evalOk_ = false;
  }
  return evalOk_;
}

bool IpoptAdapter::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac,
                                Ipopt::Index& nnzHess, IndexStyleEnum& style) {
  n = n_;
  m = mEq_ + mIneq_;
  nnzJac = static_cast<Ipopt::Index>(jacRow_.size());
  nnzHess = static_cast<Ipopt::Index>(hessRow_.size());
  style = C_STYLE;
  cpuStart_ = threadCpuSeconds();
  return true;
}

bool IpoptAdapter::get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu,
                                   Ipopt::Index m, Ipopt::Number* gl, Ipopt::Number* gu) {
  for (Ipopt::Index i = 0; i < n; ++i) {
    xl[i] = clipInf(problem_.lowerBounds()[i]);
    xu[i] = clipInf(problem_.upperBounds()[i]);
  }
  for (Ipopt::Index i = 0; i < m; ++i) {
    gl[i] = i < mEq_ ? 0.0 : -kIpoptInf;
    gu[i] = 0.0;
  }
  return true;
}

bool IpoptAdapter::get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ,
                                      Ipopt::Number* zl, Ipopt::Number* zu, Ipopt::Index m,
                                      bool initLambda, Ipopt::Number* lambda) {
  if (initX)
    for (Ipopt::Index i = 0; i < n; ++i)
      x[i] = std::min(problem_.upperBounds()[i], std::max(problem_.lowerBounds()[i], x0_[i]));
  const bool haveWarm = warm_ && warm_->constraints.size() == m &&
                        warm_->lowerBounds.size() == n && warm_->upperBounds.size() == n;
  if (initZ) {
    if (!haveWarm) return false;
    for (Ipopt::Index i = 0; i < n; ++i) {
      zl[i] = warm_->lowerBounds[i];
      zu[i] = warm_->upperBounds[i];
    }
  }
  if (initLambda) {
    if (!haveWarm) return false;
    for (Ipopt::Index i = 0; i < m; ++i) lambda[i] = warm_->constraints[i];
  }
  return true;
}

bool IpoptAdapter::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) {
  if (!update(x)) return false;
  f = eval_.objective;
  return true;
}

bool IpoptAdapter::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                               Ipopt::Number* grad) {
  if (!update(x)) return false;
  std::fill(grad, grad + n, 0.0);
  const KindStructure& cs = problem_.structure(TermKind::kCost);
  for (size_t e = 0; e < cs.row.size(); ++e)
    grad[cs.col[e]] += 2.0 * eval_.cost.jacobian[e] * eval_.cost.value[cs.row[e]];
  return true;
}

bool IpoptAdapter::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                          Ipopt::Number* g) {
  if (!update(x)) return false;
  for (int i = 0; i < mEq_; ++i) g[i] = eval_.equality.value[i];
  for (int i = 0; i < mIneq_; ++i) g[mEq_ + i] = eval_.inequality.value[i];
  return true;
}

bool IpoptAdapter::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                              Ipopt::Index nele, Ipopt::Index* iRow, Ipopt::Index* jCol,
                              Ipopt::Number* values) {
  if (values == nullptr) {
    for (Ipopt::Index i = 0; i < nele; ++i) {
      iRow[i] = jacRow_[i];
      jCol[i] = jacCol_[i];
    }
    return true;
  }
  if (!update(x)) return false;
  const Eigen::Index ne = eval_.equality.jacobian.size();
  for (Eigen::Index i = 0; i < ne; ++i) values[i] = eval_.equality.jacobian[i];
  for (Eigen::Index i = 0; i < eval_.inequality.jacobian.size(); ++i)
    values[ne + i] = eval_.inequality.jacobian[i];
  return true;
}

bool IpoptAdapter::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number objFactor,
                          Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele,
                          Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    for (Ipopt::Index i = 0; i < nele; ++i) {
      iRow[i] = hessRow_[i];
      jCol[i] = hessCol_[i];
    }
    return true;
  }
  if (!update(x)) return false;
  std::fill(values, values + nele, 0.0);
  // Pairs with a zero Jacobian entry add exactly zero: only the rows' nonzeros are paired.
  const Eigen::VectorXd& J = eval_.cost.jacobian;
  std::vector<int>& nz = nonzeroScratch_;
  for (size_t r = 0; r + 1 < costRowStart_.size(); ++r) {
    const int first = costRowStart_[r], m = costRowStart_[r + 1] - first;
    nz.clear();
    for (int a = 0; a < m; ++a)
      if (J[first + a] != 0.0) nz.push_back(a);
    const std::vector<int>& table = pairTables_[costRowTable_[r]];
    for (size_t i = 0; i < nz.size(); ++i) {
      const int a = nz[i];
      const double ja = 2.0 * objFactor * J[first + a];
      const int base = a * (a + 1) / 2;
      for (size_t k = 0; k <= i; ++k) values[table[base + nz[k]]] += ja * J[first + nz[k]];
    }
  }
  if (options_.cycleDamping) {
    updateDamping(x);
    if (rho_ > 0)
      for (int k : hessDiagonal_) values[k] *= 1.0 + rho_;
  }
  if (lambda == nullptr) return true;
  for (size_t i = 0; i < curvature_.size(); ++i) {
    const CurvatureTerm& ct = curvature_[i];
    const BoundTerm& bt = problem_.terms()[ct.term];
    const int dim = bt.term->dimension();
    Eigen::VectorXd w(dim);
    for (int r = 0; r < dim; ++r) w[r] = bt.scale * lambda[ct.rowStart + r];
    if (w.isZero(0.0)) continue;
    Eigen::MatrixXd& H = curvatureScratch_[i];
    H.setZero();
    try {
      bt.term->addCurvature(cachedX_, w, H);
    } catch (const std::exception&) {
      return false;
    }
    for (size_t k = 0; k < ct.index.size(); ++k) values[ct.index[k]] += H(ct.localA[k], ct.localB[k]);
  }
  return true;
}

void IpoptAdapter::updateDamping(const Ipopt::Number* x) {
  const Eigen::Map<const Eigen::VectorXd> xv(x, n_);
  if (dampHaveX_ && xv == dampX_) return;  // the same iterate again (e.g. restoration)
  if (!dampHaveX_) {
    dampX_ = xv;
    dampHaveX_ = true;
    return;
  }
  const Eigen::VectorXd step = xv - dampX_;
  dampX_ = xv;
  bool reversed = false;
  if (dampHaveStep_) {
    const double denom = step.norm() * dampStep_.norm();
    reversed = denom > 0 && step.dot(dampStep_) < -0.8 * denom;
  }
  dampStep_ = step;
  dampHaveStep_ = true;
  if (options_.longCycleDamping) {
    dampHistory_.push_back(xv);
    dampStepNorms_.push_back(step.norm());
    if (dampHistory_.size() > 13) {
      dampHistory_.erase(dampHistory_.begin());
      dampStepNorms_.erase(dampStepNorms_.begin());
    }
    const int k = static_cast<int>(dampHistory_.size()) - 1;
    double longest = 0;
    for (int j = k - 1; j >= 0 && !reversed; --j) {
      longest = std::max(longest, dampStepNorms_[j + 1]);
      reversed = k - j >= 3 && (xv - dampHistory_[j]).norm() < 0.1 * longest;
    }
  }
  reversals_ = reversed ? reversals_ + 1 : 0;
  if (reversals_ >= 2) {
    rho_ = rho_ > 0 ? std::min(4.0 * rho_, 1e4) : 1.0;
  } else if (!reversed && rho_ > 0) {
    rho_ /= 4.0;
    if (rho_ < 1e-3) rho_ = 0;
  }
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                     const Ipopt::Number* zl, const Ipopt::Number* zu,
                                     Ipopt::Index m, const Ipopt::Number*,
                                     const Ipopt::Number* lambda, Ipopt::Number,
                                     const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  hasFinal_ = true;
  finalX_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  finalMult_.lowerBounds = Eigen::Map<const Eigen::VectorXd>(zl, n);
  finalMult_.upperBounds = Eigen::Map<const Eigen::VectorXd>(zu, n);
  finalMult_.constraints = Eigen::Map<const Eigen::VectorXd>(lambda, m);
}

bool IpoptAdapter::stallSumOk() const {
  if (!(options_.stallViolationSum > 0)) return true;
  // The last evaluated point is the accepted iterate: the line search evaluates its trial
  // points, and the callback follows the acceptance.
  if (!evalOk_) return false;
  const Violation v = violation(eval_);
  return v.equalitySum + v.inequalitySum <= options_.stallViolationSum;
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                                         Ipopt::Number f, Ipopt::Number infPr, Ipopt::Number infDu,
                                         Ipopt::Number mu,
                                         Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                         Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  // The last evaluated point is the accepted iterate (see stallSumOk).
  if (options_.keepFeasibleSum > 0 && evalOk_ && eval_.objective < keptObjective_) {
    const Violation v = violation(eval_);
    if (v.equalitySum + v.inequalitySum <= options_.keepFeasibleSum) {
      keptX_ = cachedX_;
      keptObjective_ = eval_.objective;
      keptIteration_ = iter;
    }
  }
  if (options_.keptPatience > 0 && keptIteration_ >= 0 &&
      iter - keptIteration_ >= options_.keptPatience) {
    keptPatienceOut_ = true;
    return false;
  }
  if (options_.iterationObserver) {
    IterationInfo info;
    info.iteration = iter;
    info.objective = f;
    info.primalInfeasibility = infPr;
    info.dualInfeasibility = infDu;
    info.mu = mu;
    info.restoration = mode == Ipopt::RestorationPhaseMode;
    options_.iterationObserver(info);
  }
  if (options_.stallIterations > 0 && mode == Ipopt::RegularMode) {
    if (infPr <= options_.stallConstraintTolerance && stallSumOk()) {
      objectiveHistory_.push_back(f);
      const int n = static_cast<int>(objectiveHistory_.size());
      if (n > options_.stallIterations) {
        const double before = objectiveHistory_[n - 1 - options_.stallIterations];
        if (before - f <= options_.stallRelativeDecrease * std::max(1.0, std::abs(before))) {
          stalled_ = true;
          return false;
        }
      }
    } else {
      objectiveHistory_.clear();
    }
  }
  if (!options_.violationSchedule.empty()) {
    bestViolation_ = std::min(bestViolation_, static_cast<double>(infPr));
    for (const auto& [from, limit] : options_.violationSchedule)
      if (iter >= from && bestViolation_ > limit) {
        aboveSchedule_ = true;
        return false;
      }
  }
  if (options_.progressIterations > 0) {
    violationHistory_.push_back(infPr);
    const int k = options_.progressIterations;
    const int n = static_cast<int>(violationHistory_.size());
    if (n >= 2 * k) {
      const auto split = violationHistory_.end() - k;
      const double before = *std::min_element(violationHistory_.begin(), split);
      const double recent = *std::min_element(split, violationHistory_.end());
      if (recent > options_.progressViolation && recent >= options_.progressFactor * before) {
        noProgress_ = true;
        return false;
      }
    }
  }
  if (options_.timeLimit > 0) {
    const double s = threadCpuSeconds() - cpuStart_;
    if (s > options_.timeLimit) {
      timedOut_ = true;
      return false;
    }
  }
  return true;
}

}  // namespace corvid::optim::internal
