#pragma once
/// @file
/// Internal: the per-solve data of a path problem (one SceneState per slice, refreshed
/// lazily from the decision vector) and PathTerm, the base of every feature: a value over a
/// window of consecutive slices (the prefix slices -1, -2 hold the initial configuration and
/// have no variables) plus optional extra variables, with the sparsity declared up front.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/scene_state.hpp"
#include "optim/problem.hpp"
#include "pathopt/path_layout.hpp"

namespace corvid::pathopt::internal {

class PathContext {
 public:
  PathContext(const SkeletonModel& model, const SliceLayout& layout);
  PathContext(const PathContext&) = delete;
  PathContext& operator=(const PathContext&) = delete;

  const SkeletonModel& model() const { return model_; }
  const SliceLayout& layout() const { return layout_; }
  /// The state of slice t at x (t < 0: the initial configuration, independent of x).
  const geometry::SceneState& state(int t, const Eigen::VectorXd& x);
  /// While probing (finite differences around one x), states of perturbed points go to
  /// separate per-slice states, so the state at the unperturbed x stays cached, and terms
  /// that probe the same entry by the same step share one forward-kinematics pass.
  void setProbing(bool on) { probing_ = on; }
  const geometry::Scene& config(int t) const;
  int epoch(int t) const { return t < 0 ? 0 : layout_.epoch[t]; }
  int numQ(int t) const { return t < 0 ? 0 : config(t).numQ(); }
  int varOffset(int t) const { return t < 0 ? -1 : layout_.varOffset[t]; }
  double time(int t) const { return t < 0 ? (t + 1) * layout_.dt : layout_.time[t]; }

 private:
  const SkeletonModel& model_;
  const SliceLayout& layout_;
  std::vector<std::unique_ptr<geometry::SceneState>> states_;
  std::vector<Eigen::VectorXd> cached_;
  std::vector<bool> valid_;
  // Probe states per slice (lazily made): slot i holds x with only entry i moved from the
  // cached x, slot numQ any other point.
  std::vector<std::vector<std::unique_ptr<geometry::SceneState>>> probeStates_;
  std::vector<std::vector<Eigen::VectorXd>> probeCached_;
  bool probing_ = false;
  std::unique_ptr<geometry::SceneState> prefix_;
};

class PathTerm : public optim::Term {
 public:
  PathTerm(std::string name, std::string group, PathContext& ctx, std::vector<int> slices,
           int dim, std::vector<int> extraVars = {});

  std::string name() const override { return name_; }
  const std::string& group() const { return group_; }
  int dimension() const override { return dim_; }
  const std::vector<int>& variables() const override { return vars_; }
  std::vector<std::pair<int, int>> pattern() const override;
  void evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> value,
                Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

  /// True when no row depends on any variable (the term is a constant).
  bool isConstant() const { return columns_.empty(); }

  /// Enables the constraint curvature by central differences of J^T w over the term's
  /// declared columns (2 evaluations per column).
  void enableNumericCurvature(bool on) { numericCurvature_ = on; }
  bool hasCurvature() const override { return numericCurvature_; }
  bool numericCurvatureEnabled() const { return numericCurvature_; }
  /// True when every row is linear in the variables (no curvature to add).
  virtual bool isLinear() const { return false; }
  void addCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                    Eigen::Ref<Eigen::MatrixXd> H) const override;
  /// With the curvature enabled: true (default) takes the exact second derivatives where
  /// the feature has them (addExactCurvature), the finite differences elsewhere; false
  /// always differences.
  void setAnalyticCurvature(bool on) { analyticCurvature_ = on; }
  bool analyticCurvatureEnabled() const { return analyticCurvature_; }
  /// The numeric curvature (forward differences of J^T w over the declared columns),
  /// whatever the analytic setting; tests compare against it.
  void addNumericCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                           Eigen::Ref<Eigen::MatrixXd> H) const;
  /// Adds sum_r weights[r] * d2 value_r / dx2 exactly into H (variables().size() square,
  /// symmetric). Returns false, H untouched, when the feature has no exact form at x (the
  /// caller then differences). The base has none.
  virtual bool addExactCurvature(const Eigen::VectorXd& x, const Eigen::VectorXd& weights,
                                 Eigen::Ref<Eigen::MatrixXd> H) const;

 protected:
  virtual void compute(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> value,
                       Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;

  /// Declares that every row may depend on the dofs moving `frame` at window slice k.
  void declareFrame(int k, int frame);
  /// Declares q entries (indices into slice k's q) as dependencies.
  void declareQ(int k, const std::vector<int>& q);
  /// Declares extra variable e (index into extraVars).
  void declareExtra(int e);

  const geometry::SceneState& st(int k, const Eigen::VectorXd& x) const {
    return ctx_.state(slices_[k], x);
  }
  const geometry::Scene& cfg(int k) const { return ctx_.config(slices_[k]); }
  int slice(int k) const { return slices_[k]; }
  /// Adds M (rows x numQ of slice k) into the jacobian at row0 and slice k's columns.
  void addBlock(Eigen::Ref<Eigen::MatrixXd> J, int row0, int k, const Eigen::MatrixXd& M) const;
  int colOffset(int k) const { return colOffset_[k]; }
  int numSlices() const { return static_cast<int>(slices_.size()); }
  /// The numQ x numQ diagonal block of window slice k in a local Hessian (k must not be a
  /// prefix slice).
  Eigen::Ref<Eigen::MatrixXd> block(Eigen::Ref<Eigen::MatrixXd>& H, int k) const {
    return block(H, k, k);
  }
  /// The numQ(k) x numQ(l) block of window slices k (rows) and l (columns).
  Eigen::Ref<Eigen::MatrixXd> block(Eigen::Ref<Eigen::MatrixXd>& H, int k, int l) const {
    return H.block(colOffset_[k], colOffset_[l], ctx_.numQ(slices_[k]), ctx_.numQ(slices_[l]));
  }
  int extraCol(int e) const { return extraCol_[e]; }

  PathContext& ctx_;

 private:
  std::string name_, group_;
  std::vector<int> slices_;
  int dim_;
  std::vector<int> vars_;
  std::vector<int> colOffset_;  // per window slice, -1 for prefix slices
  std::vector<int> extraCol_;
  std::vector<int> columns_;    // declared local columns (sorted unique when used)
  bool numericCurvature_ = false;
  bool analyticCurvature_ = true;
};

}  // namespace corvid::pathopt::internal
