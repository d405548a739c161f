#pragma once
// Settings and measures shared by the path-program tests.
#include <Eigen/Core>

#include "optim/problem.hpp"
#include "pathopt/path_options.hpp"
#include "pathopt/path_problem.hpp"

namespace corvid::pathopt::testing {

/// The library's defaults at 10 slices per phase (the tests' P3s stay small).
inline PathOptions testOptions() {
  PathOptions o;
  o.slicesPerPhase = 10;
  return o;
}

/// Sum of |equality rows| of pp's program at x.
inline double equalityViolation(const PathProblem& pp, const Eigen::VectorXd& x) {
  optim::Evaluation e;
  pp.problem().evaluate(x, e);
  return e.equality.value.cwiseAbs().sum();
}

}  // namespace corvid::pathopt::testing
