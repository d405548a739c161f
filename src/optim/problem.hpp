#pragma once
/// @file
/// A nonlinear program as a list of terms over one vector of bounded decision variables.
///
///   min_x  sum over cost terms c of |scale_c * r_c(x)|^2
///   s.t.   h_e(x) = 0 for equality terms, g_i(x) <= 0 for inequality terms, lo <= x <= hi.
///
/// Every term declares the variables it reads and which (row, variable) entries of its
/// Jacobian may be nonzero before any solve, so the sparsity of the whole program is known
/// up front. A Problem is single-threaded: terms may keep scratch memory for one solve.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace corvid::optim {

/// How a term enters the program.
enum class TermKind {
  kCost,        ///< sum-of-squares residual, contributes |r|^2 to the objective
  kEquality,    ///< r(x) = 0
  kInequality,  ///< r(x) <= 0 componentwise
};

const char* termKindName(TermKind kind);

/// A vector function of a subset of the variables, with its Jacobian.
class Term {
 public:
  virtual ~Term() = default;

  /// Human-readable name, used in reports and checker messages.
  virtual std::string name() const = 0;
  /// Number of rows of the value.
  virtual int dimension() const = 0;
  /// Global indices of the variables the term reads (its Jacobian columns, in this order).
  virtual const std::vector<int>& variables() const = 0;
  /// Structurally nonzero Jacobian entries as (row, column into variables()). The default,
  /// an empty list, means dense: every row depends on every variable.
  virtual std::vector<std::pair<int, int>> pattern() const { return {}; }
  /// Evaluates the value (size dimension()) and the dense Jacobian (dimension() x
  /// variables().size(), already sized and zeroed by the caller) at the full vector x.
  /// Entries outside pattern() must be zero.
  virtual void evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> value,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;

  /// Whether addCurvature() contributes (constraint terms only; costs use Gauss-Newton).
  virtual bool hasCurvature() const { return false; }
  /// Adds sum_r weights[r] * (an approximation of) the Hessian of value row r to H
  /// (variables().size() square, symmetric, zero outside the pattern's columns). The Ipopt
  /// adapter calls it with the constraint multipliers when SolverOptions::constraintCurvature
  /// is set: the curvature the Gauss-Newton Hessian otherwise ignores.
  virtual void addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                            Eigen::Ref<Eigen::MatrixXd> H) const {
    (void)x;
    (void)weights;
    (void)H;
  }
};

/// One term in the program: what it computes, how it enters, its scale (multiplies both
/// value and Jacobian; for costs the square root of a precision).
struct BoundTerm {
  std::shared_ptr<const Term> term;
  TermKind kind = TermKind::kCost;
  double scale = 1.0;
};

/// Value and Jacobian entries of all terms of one kind, stacked in term order. Jacobian
/// values follow the order of Problem::structure(kind).
struct KindValues {
  Eigen::VectorXd value;
  Eigen::VectorXd jacobian;
};

/// The sparse structure of one kind: rows, and the (row, variable) of each Jacobian entry.
struct KindStructure {
  int rows = 0;
  std::vector<int> row;
  std::vector<int> col;
};

/// Everything one evaluation produces.
struct Evaluation {
  KindValues cost;
  KindValues equality;
  KindValues inequality;
  double objective = 0.0;  ///< sum of squared scaled cost residuals
};

/// The program: variables with bounds and names, plus bound terms.
class Problem {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// Adds a variable; returns its index. Bounds may be +-kInfinity.
  int addVariable(const std::string& name, double lower = -kInfinity,
                  double upper = kInfinity);
  /// Adds `count` variables with a common name prefix; returns the first index.
  int addVariables(const std::string& prefix, int count, double lower = -kInfinity,
                   double upper = kInfinity);
  void setBounds(int index, double lower, double upper);

  /// Adds a term. Throws std::invalid_argument when it reads variables that do not exist
  /// or declares a pattern outside its dimensions.
  void addTerm(std::shared_ptr<const Term> term, TermKind kind, double scale = 1.0);

  /// Called once per new x before any term is evaluated (e.g. to compute forward kinematics
  /// of every time slice once).
  void setPrepare(std::function<void(const Eigen::VectorXd&)> prepare);

  int numVariables() const { return static_cast<int>(names_.size()); }
  const Eigen::VectorXd& lowerBounds() const { return lowerVec_; }
  const Eigen::VectorXd& upperBounds() const { return upperVec_; }
  const std::string& variableName(int i) const { return names_.at(i); }
  const std::vector<BoundTerm>& terms() const { return terms_; }

  /// Sparse structure of all terms of a kind, in term order.
  const KindStructure& structure(TermKind kind) const;
  /// First row of term `t` within the rows of its kind.
  int termRow(int t) const { return termRow_.at(t); }
  /// First Jacobian entry of term `t` within the entries of its kind.
  int termEntry(int t) const { return termEntry_.at(t); }

  /// Evaluates every term at x (calls the prepare hook first). Precondition: x.size() ==
  /// numVariables(); throws std::invalid_argument naming both sizes otherwise.
  void evaluate(const Eigen::VectorXd& x, Evaluation& out) const;

 private:
  struct TermLayout {
    std::vector<std::pair<int, int>> entries;  // (row, local column)
  };
  KindStructure& mutableStructure(TermKind kind);

  std::vector<std::string> names_;
  Eigen::VectorXd lowerVec_, upperVec_;
  std::vector<BoundTerm> terms_;
  std::vector<TermLayout> layouts_;
  std::vector<int> termRow_, termEntry_;
  KindStructure structures_[3];
  std::function<void(const Eigen::VectorXd&)> prepare_;
  mutable std::vector<Eigen::MatrixXd> scratch_;
};

/// Violation totals of an evaluation: sum of |h| over equalities, sum of max(0, g) over
/// inequalities, and the largest single entry of each.
struct Violation {
  double equalitySum = 0.0;
  double inequalitySum = 0.0;
  double equalityMax = 0.0;
  double inequalityMax = 0.0;
  double total() const { return equalitySum + inequalitySum; }
};

Violation violation(const Evaluation& e);

}  // namespace corvid::optim
