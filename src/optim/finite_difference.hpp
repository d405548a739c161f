#pragma once
/// @file
/// Finite-difference checks of Jacobians: of one term, and of a whole Problem against its
/// declared sparsity. Central differences with step h; an entry is wrong when
/// |analytic - numeric| > tolerance * max(1, |numeric|).

#include <Eigen/Core>
#include <string>

#include "optim/problem.hpp"

namespace corvid::optim {

struct JacobianCheck {
  double maxError = 0.0;       ///< largest relative-or-absolute entry error
  int worstRow = -1, worstCol = -1;
  double worstAnalytic = 0.0, worstNumeric = 0.0;
  /// Largest |numeric| entry outside the declared pattern (should be ~0).
  double maxOutsidePattern = 0.0;
  int outsideRow = -1, outsideCol = -1;
  bool ok = true;
  std::string report() const;
};

/// Numeric Jacobian (rows x x.size()) of the term value by central differences.
Eigen::MatrixXd numericJacobian(const Term& term, const Eigen::VectorXd& x, double step);

/// Checks term.evaluate's Jacobian (columns are term.variables()) and that no structurally
/// undeclared entry is nonzero.
JacobianCheck checkTerm(const Term& term, const Eigen::VectorXd& x, double step = 1e-6,
                        double tolerance = 1e-4);

/// Checks the assembled sparse Jacobian of every kind of `problem` at x against central
/// differences of the assembled values (including term scales), and that every nonzero of
/// the numeric Jacobian lies in the declared structure.
JacobianCheck checkProblem(const Problem& problem, const Eigen::VectorXd& x, double step = 1e-6,
                           double tolerance = 1e-4);

}  // namespace corvid::optim
