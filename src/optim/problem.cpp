#include "optim/problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace corvid::optim {

const char* termKindName(TermKind kind) {
  switch (kind) {
    case TermKind::kCost: return "cost";
    case TermKind::kEquality: return "equality";
    case TermKind::kInequality: return "inequality";
  }
  return "?";
}

int Problem::addVariable(const std::string& name, double lower, double upper) {
  if (lower > upper) throw std::invalid_argument("variable " + name + ": lower bound above upper");
  const int n = numVariables();
  names_.push_back(name);
  lowerVec_.conservativeResize(n + 1);
  upperVec_.conservativeResize(n + 1);
  lowerVec_[n] = lower;
  upperVec_[n] = upper;
  return n;
}

int Problem::addVariables(const std::string& prefix, int count, double lower, double upper) {
  const int first = numVariables();
  for (int i = 0; i < count; ++i) addVariable(prefix + "[" + std::to_string(i) + "]", lower, upper);
  return first;
}

void Problem::setBounds(int index, double lower, double upper) {
  if (index < 0 || index >= numVariables())
    throw std::invalid_argument("setBounds: variable " + std::to_string(index) + " of " +
                                std::to_string(numVariables()));
  lowerVec_[index] = lower;
  upperVec_[index] = upper;
}

KindStructure& Problem::mutableStructure(TermKind kind) {
  return structures_[static_cast<int>(kind)];
}

const KindStructure& Problem::structure(TermKind kind) const {
  return structures_[static_cast<int>(kind)];
}

void Problem::addTerm(std::shared_ptr<const Term> term, TermKind kind, double scale) {
  if (!term) throw std::invalid_argument("addTerm: null term");
  const int dim = term->dimension();
  const auto& vars = term->variables();
  const int nv = static_cast<int>(vars.size());
  for (int v : vars)
    if (v < 0 || v >= numVariables())
      throw std::invalid_argument("term " + term->name() + " reads variable " + std::to_string(v) +
                                  " but the problem has " + std::to_string(numVariables()));
  TermLayout layout;
  layout.entries = term->pattern();
  if (layout.entries.empty()) {
    for (int r = 0; r < dim; ++r)
      for (int c = 0; c < nv; ++c) layout.entries.emplace_back(r, c);
  }
  for (auto [r, c] : layout.entries)
    if (r < 0 || r >= dim || c < 0 || c >= nv)
      throw std::invalid_argument("term " + term->name() + " declares entry (" + std::to_string(r) +
                                  "," + std::to_string(c) + ") outside " + std::to_string(dim) +
                                  "x" + std::to_string(nv));
  std::sort(layout.entries.begin(), layout.entries.end());
  layout.entries.erase(std::unique(layout.entries.begin(), layout.entries.end()),
                       layout.entries.end());
  KindStructure& s = mutableStructure(kind);
  termRow_.push_back(s.rows);
  termEntry_.push_back(static_cast<int>(s.row.size()));
  for (auto [r, c] : layout.entries) {
    s.row.push_back(s.rows + r);
    s.col.push_back(vars[c]);
  }
  s.rows += dim;
  terms_.push_back({std::move(term), kind, scale});
  layouts_.push_back(std::move(layout));
  scratch_.emplace_back(dim, nv);
}

void Problem::setPrepare(std::function<void(const Eigen::VectorXd&)> prepare) {
  prepare_ = std::move(prepare);
}

void Problem::evaluate(const Eigen::VectorXd& x, Evaluation& out) const {
  if (x.size() != numVariables())
    throw std::invalid_argument("Problem::evaluate: x has " + std::to_string(x.size()) +
                                " entries, the problem " + std::to_string(numVariables()));
  if (prepare_) prepare_(x);
  KindValues* values[3] = {&out.cost, &out.equality, &out.inequality};
  for (int k = 0; k < 3; ++k) {
    values[k]->value.resize(structures_[k].rows);
    values[k]->jacobian.resize(static_cast<Eigen::Index>(structures_[k].row.size()));
  }
  for (size_t t = 0; t < terms_.size(); ++t) {
    const BoundTerm& bt = terms_[t];
    KindValues& kv = *values[static_cast<int>(bt.kind)];
    const int dim = bt.term->dimension();
    Eigen::MatrixXd& jac = scratch_[t];
    jac.setZero();
    auto seg = kv.value.segment(termRow_[t], dim);
    bt.term->evaluate(x, seg, jac);
    seg *= bt.scale;
    int e = termEntry_[t];
    for (auto [r, c] : layouts_[t].entries) kv.jacobian[e++] = bt.scale * jac(r, c);
  }
  out.objective = out.cost.value.squaredNorm();
}

Violation violation(const Evaluation& e) {
  Violation v;
  for (Eigen::Index i = 0; i < e.equality.value.size(); ++i) {
    const double a = std::abs(e.equality.value[i]);
    v.equalitySum += a;
    v.equalityMax = std::max(v.equalityMax, a);
  }
  for (Eigen::Index i = 0; i < e.inequality.value.size(); ++i) {
    const double a = std::max(0.0, e.inequality.value[i]);
    v.inequalitySum += a;
    v.inequalityMax = std::max(v.inequalityMax, a);
  }
  return v;
}

}  // namespace corvid::optim
