#include "optim/finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace corvid::optim {

std::string JacobianCheck::report() const {
  std::ostringstream out;
  out << (ok ? "ok" : "FAILED") << ": max error " << maxError << " at (" << worstRow << ","
      << worstCol << ") analytic " << worstAnalytic << " numeric " << worstNumeric
      << "; max outside pattern " << maxOutsidePattern << " at (" << outsideRow << ","
      << outsideCol << ")";
  return out.str();
}

namespace {
void record(JacobianCheck& c, int r, int col, double a, double n, double tol) {
  const double err = std::abs(a - n) / std::max(1.0, std::abs(n));
  if (err > c.maxError) {
    c.maxError = err;
    c.worstRow = r;
    c.worstCol = col;
    c.worstAnalytic = a;
    c.worstNumeric = n;
  }
  if (err > tol) c.ok = false;
}
}  // namespace

Eigen::MatrixXd numericJacobian(const Term& term, const Eigen::VectorXd& x, double step) {
  const auto& vars = term.variables();
  const int dim = term.dimension();
  Eigen::MatrixXd numeric(dim, vars.size());
  Eigen::VectorXd vp(dim), vm(dim);
  Eigen::MatrixXd scratch(dim, vars.size());
  Eigen::VectorXd xp = x;
  for (size_t c = 0; c < vars.size(); ++c) {
    const int v = vars[c];
    xp[v] = x[v] + step;
    scratch.setZero();
    term.evaluate(xp, vp, scratch);
    xp[v] = x[v] - step;
    scratch.setZero();
    term.evaluate(xp, vm, scratch);
    xp[v] = x[v];
    numeric.col(c) = (vp - vm) / (2 * step);
  }
  return numeric;
}

JacobianCheck checkTerm(const Term& term, const Eigen::VectorXd& x, double step,
                        double tolerance) {
  const int dim = term.dimension();
  const int nv = static_cast<int>(term.variables().size());
  Eigen::VectorXd value(dim);
  Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(dim, nv);
  term.evaluate(x, value, analytic);
  const Eigen::MatrixXd numeric = numericJacobian(term, x, step);
  auto pat = term.pattern();
  std::set<std::pair<int, int>> declared(pat.begin(), pat.end());
  JacobianCheck c;
  for (int r = 0; r < dim; ++r) {
    for (int col = 0; col < nv; ++col) {
      record(c, r, col, analytic(r, col), numeric(r, col), tolerance);
      if (!declared.empty() && !declared.count({r, col})) {
        const double a = std::max(std::abs(numeric(r, col)), std::abs(analytic(r, col)));
        if (a > c.maxOutsidePattern) {
          c.maxOutsidePattern = a;
          c.outsideRow = r;
          c.outsideCol = col;
        }
      }
    }
  }
  if (c.maxOutsidePattern > tolerance) c.ok = false;
  return c;
}

JacobianCheck checkProblem(const Problem& problem, const Eigen::VectorXd& x, double step,
                           double tolerance) {
  JacobianCheck c;
  const int n = problem.numVariables();
  Evaluation base, plus, minus;
  problem.evaluate(x, base);
  const TermKind kinds[3] = {TermKind::kCost, TermKind::kEquality, TermKind::kInequality};
  const KindValues* bv[3] = {&base.cost, &base.equality, &base.inequality};
  const KindValues* pv[3] = {&plus.cost, &plus.equality, &plus.inequality};
  const KindValues* mv[3] = {&minus.cost, &minus.equality, &minus.inequality};
  int rowOffset[3] = {0, 0, 0};
  rowOffset[1] = problem.structure(TermKind::kCost).rows;
  rowOffset[2] = rowOffset[1] + problem.structure(TermKind::kEquality).rows;
  std::vector<Eigen::MatrixXd> analytic(3), numeric(3);
  for (int k = 0; k < 3; ++k) {
    const KindStructure& s = problem.structure(kinds[k]);
    analytic[k] = Eigen::MatrixXd::Zero(s.rows, n);
    for (size_t e = 0; e < s.row.size(); ++e) analytic[k](s.row[e], s.col[e]) += bv[k]->jacobian[e];
    numeric[k].resize(s.rows, n);
  }
  Eigen::VectorXd xp = x;
  for (int v = 0; v < n; ++v) {
    xp[v] = x[v] + step;
    problem.evaluate(xp, plus);
    xp[v] = x[v] - step;
    problem.evaluate(xp, minus);
    xp[v] = x[v];
    for (int k = 0; k < 3; ++k) numeric[k].col(v) = (pv[k]->value - mv[k]->value) / (2 * step);
  }
  for (int k = 0; k < 3; ++k) {
    const KindStructure& s = problem.structure(kinds[k]);
    std::set<std::pair<int, int>> declared;
    for (size_t e = 0; e < s.row.size(); ++e) declared.insert({s.row[e], s.col[e]});
    for (int r = 0; r < s.rows; ++r) {
      for (int v = 0; v < n; ++v) {
        record(c, rowOffset[k] + r, v, analytic[k](r, v), numeric[k](r, v), tolerance);
        if (!declared.count({r, v}) && std::abs(numeric[k](r, v)) > c.maxOutsidePattern) {
          c.maxOutsidePattern = std::abs(numeric[k](r, v));
          c.outsideRow = rowOffset[k] + r;
          c.outsideCol = v;
        }
      }
    }
  }
  if (c.maxOutsidePattern > tolerance) c.ok = false;
  return c;
}

}  // namespace corvid::optim
