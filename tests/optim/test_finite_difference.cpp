#include <gtest/gtest.h>

#include "lambda_term.hpp"
#include "optim/finite_difference.hpp"

namespace corvid::optim {
namespace {

using testing::makeTerm;

TEST(FiniteDifference, AcceptsCorrectJacobian) {
  auto t = makeTerm("sincos", 2, {0, 2},
                    [](const Eigen::VectorXd& x, auto v, auto j) {
                      v[0] = std::sin(x[0]) * x[2];
                      v[1] = std::cos(x[2]);
                      j(0, 0) = std::cos(x[0]) * x[2];
                      j(0, 1) = std::sin(x[0]);
                      j(1, 1) = -std::sin(x[2]);
                    },
                    {{0, 0}, {0, 1}, {1, 1}});
  JacobianCheck c = checkTerm(*t, Eigen::Vector3d(0.3, 9.0, -1.1));
  EXPECT_TRUE(c.ok) << c.report();
  EXPECT_LT(c.maxError, 1e-7);
}

TEST(FiniteDifference, CatchesWrongEntry) {
  auto t = makeTerm("wrong", 1, {0},
                    [](const Eigen::VectorXd& x, auto v, auto j) {
                      v[0] = x[0] * x[0];
                      j(0, 0) = x[0];  // should be 2 x
                    });
  JacobianCheck c = checkTerm(*t, Eigen::VectorXd::Constant(1, 1.5));
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.worstNumeric, 3.0, 1e-6);
  EXPECT_NEAR(c.worstAnalytic, 1.5, 1e-12);
}

TEST(FiniteDifference, CatchesUndeclaredDependency) {
  Problem p;
  p.addVariables("x", 2);
  // Declares only column 0 but the value depends on x1 too.
  p.addTerm(makeTerm("hidden", 1, {0, 1},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] + 3 * x[1];
                       j(0, 0) = 1;
                     },
                     {{0, 0}}),
            TermKind::kEquality);
  JacobianCheck c = checkProblem(p, Eigen::Vector2d(0.2, 0.4));
  EXPECT_FALSE(c.ok);
  EXPECT_NEAR(c.maxOutsidePattern, 3.0, 1e-6);
  EXPECT_EQ(c.outsideCol, 1);
}

TEST(FiniteDifference, AssembledProblemMatchesAcrossKindsAndScales) {
  Problem p;
  p.addVariables("x", 3);
  p.addTerm(makeTerm("c", 1, {1, 2},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[1] * x[2];
                       j(0, 0) = x[2];
                       j(0, 1) = x[1];
                     }),
            TermKind::kCost, 3.0);
  p.addTerm(makeTerm("e", 2, {0},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = std::exp(x[0]);
                       v[1] = x[0];
                       j(0, 0) = std::exp(x[0]);
                       j(1, 0) = 1;
                     }),
            TermKind::kEquality, 0.5);
  p.addTerm(makeTerm("i", 1, {0, 2},
                     [](const Eigen::VectorXd& x, auto v, auto j) {
                       v[0] = x[0] * x[0] - x[2];
                       j(0, 0) = 2 * x[0];
                       j(0, 1) = -1;
                     }),
            TermKind::kInequality);
  JacobianCheck c = checkProblem(p, Eigen::Vector3d(0.1, -0.7, 2.0));
  EXPECT_TRUE(c.ok) << c.report();
  EXPECT_EQ(p.structure(TermKind::kEquality).rows, 2);
  EXPECT_EQ(p.structure(TermKind::kCost).row.size(), 2u);
  EXPECT_EQ(p.termRow(2), 0);
}

TEST(Problem, RejectsTermsOverMissingVariables) {
  Problem p;
  p.addVariable("x");
  auto t = makeTerm("bad", 1, {3}, [](const Eigen::VectorXd&, auto, auto) {});
  EXPECT_THROW(p.addTerm(t, TermKind::kCost), std::invalid_argument);
  Evaluation e;
  EXPECT_THROW(p.evaluate(Eigen::Vector2d(0, 0), e), std::invalid_argument);
}

}  // namespace
}  // namespace corvid::optim
