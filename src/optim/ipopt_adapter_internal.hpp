#pragma once
// Internal: the Ipopt TNLP over an optim::Problem. Not installed, not included by public
// headers. The triplet structure (Jacobian, Gauss-Newton Hessian) is built once in the
// constructor; values are cached by x so one evaluation serves f, grad f, g and Jacobian.

#include <IpTNLP.hpp>
#include <chrono>
#include <limits>
#include <vector>

#include "optim/problem.hpp"
#include "optim/solver.hpp"

namespace corvid::optim::internal {

class IpoptAdapter : public Ipopt::TNLP {
 public:
  IpoptAdapter(const Problem& problem, const Eigen::VectorXd& x0, const SolverOptions& options,
               const Multipliers* warm);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJac,
                    Ipopt::Index& nnzHess, IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override;
  bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ,
                          Ipopt::Number* zl, Ipopt::Number* zu, Ipopt::Index m, bool initLambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number& f) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool newX,
                   Ipopt::Number* grad) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Index m,
                  Ipopt::Index nele, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool newX, Ipopt::Number objFactor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool newLambda, Ipopt::Index nele,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* zl, const Ipopt::Number* zu, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number f, const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number f,
                             Ipopt::Number infPr, Ipopt::Number infDu, Ipopt::Number mu,
                             Ipopt::Number dNorm, Ipopt::Number regSize, Ipopt::Number alphaDu,
                             Ipopt::Number alphaPr, Ipopt::Index lsTrials,
                             const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities* cq) override;

  int hessianNonzeros() const { return static_cast<int>(hessRow_.size()); }
  int jacobianNonzeros() const { return static_cast<int>(jacRow_.size()); }
  bool timedOut() const { return timedOut_; }
  bool stalled() const { return stalled_; }
  /// The stall stop's summed-violation condition (SolverOptions::stallViolationSum).
  bool stallSumOk() const;
  bool noProgress() const { return noProgress_; }
  bool aboveSchedule() const { return aboveSchedule_; }
  bool keptPatienceOut() const { return keptPatienceOut_; }
  int iterations() const { return iterations_; }
  bool hasFinal() const { return hasFinal_; }
  const Eigen::VectorXd& finalX() const { return finalX_; }
  const Multipliers& finalMultipliers() const { return finalMult_; }
  /// SolverOptions::keepFeasibleSum: the best iterate within it, and its iteration (-1: none).
  const Eigen::VectorXd& keptX() const { return keptX_; }
  int keptIteration() const { return keptIteration_; }

 private:
  bool update(const Ipopt::Number* x);


  struct CurvatureTerm {
    int term;      // index into problem.terms()
    int rowStart;  // first Ipopt constraint row of the term
    std::vector<int> localA, localB, index;  // lower-triangle pairs of its columns
  };
  std::vector<CurvatureTerm> curvature_;
  std::vector<Eigen::MatrixXd> curvatureScratch_;

  const Problem& problem_;
  Eigen::VectorXd x0_;
  SolverOptions options_;
  const Multipliers* warm_;
  int n_ = 0, mEq_ = 0, mIneq_ = 0;
  std::vector<int> jacRow_, jacCol_;
  std::vector<int> hessRow_, hessCol_;
  // Gauss-Newton Hessian of the costs: per cost row its first entry (size rows + 1) and its
  // table of Hessian slots for the local pairs (a, b <= a) at a (a + 1) / 2 + b.
  std::vector<int> costRowStart_, costRowTable_;
  std::vector<std::vector<int>> pairTables_;
  std::vector<int> nonzeroScratch_;
  std::vector<int> hessDiagonal_;  // Hessian entries on the diagonal
  // Cycle damping: the last two Hessian points, the step between them, the state.
  Eigen::VectorXd dampX_, dampStep_;
  std::vector<Eigen::VectorXd> dampHistory_;
  std::vector<double> dampStepNorms_;
  bool dampHaveX_ = false, dampHaveStep_ = false;
  int reversals_ = 0;
  double rho_ = 0.0;
  void updateDamping(const Ipopt::Number* x);
  Eigen::VectorXd cachedX_;
  bool cacheValid_ = false;
  bool evalOk_ = false;
  Evaluation eval_;
  double cpuStart_ = 0;  // CPU seconds of this thread when the solve started
  bool timedOut_ = false;
  bool stalled_ = false;
  bool noProgress_ = false;
  bool aboveSchedule_ = false;
  bool keptPatienceOut_ = false;
  double bestViolation_ = std::numeric_limits<double>::infinity();
  std::vector<double> violationHistory_;  // inf_pr of consecutive regular-mode iterations
  std::vector<double> objectiveHistory_;  // objective of consecutive feasible iterations
  int iterations_ = 0;
  Eigen::VectorXd keptX_;
  double keptObjective_ = std::numeric_limits<double>::infinity();
  int keptIteration_ = -1;
  bool hasFinal_ = false;
  Eigen::VectorXd finalX_;
  Multipliers finalMult_;
};

}  // namespace corvid::optim::internal
