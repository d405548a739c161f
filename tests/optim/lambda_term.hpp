#pragma once
// A Term defined by a lambda, for small test programs.

#include <functional>

#include "optim/problem.hpp"

namespace corvid::optim::testing {

class LambdaTerm : public Term {
 public:
  using Fn = std::function<void(const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>,
                                Eigen::Ref<Eigen::MatrixXd>)>;
  LambdaTerm(std::string name, int dim, std::vector<int> vars, Fn fn,
             std::vector<std::pair<int, int>> pattern = {})
      : name_(std::move(name)), dim_(dim), vars_(std::move(vars)), fn_(std::move(fn)),
        pattern_(std::move(pattern)) {}
  std::string name() const override { return name_; }
  int dimension() const override { return dim_; }
  const std::vector<int>& variables() const override { return vars_; }
  std::vector<std::pair<int, int>> pattern() const override { return pattern_; }
  void evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> v,
                Eigen::Ref<Eigen::MatrixXd> j) const override {
    fn_(x, v, j);
  }

 private:
  std::string name_;
  int dim_;
  std::vector<int> vars_;
  Fn fn_;
  std::vector<std::pair<int, int>> pattern_;
};

inline std::shared_ptr<LambdaTerm> makeTerm(std::string name, int dim, std::vector<int> vars,
                                            LambdaTerm::Fn fn,
                                            std::vector<std::pair<int, int>> pattern = {}) {
  return std::make_shared<LambdaTerm>(std::move(name), dim, std::move(vars), std::move(fn),
                                      std::move(pattern));
}

}  // namespace corvid::optim::testing
