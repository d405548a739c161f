#pragma once
/// @file
/// Finds the operators applicable in a state without testing each one: a decision tree
/// over precondition literals (each operator's literals sorted by fact). A node lists the
/// operators whose preconditions are exhausted and, for each fact some remaining operator
/// tests next, the subtrees for "fact true" and "fact false".

#include <vector>

#include "planners/search/search_task.hpp"

namespace corvid::planners {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const task::GroundTask& task);
  /// Appends the operators applicable in `s` to `out`, in increasing id order within a
  /// node (deterministic for a given task).
  void applicable(const Word* s, std::vector<task::OperatorId>& out) const;

 private:
  struct Branch {
    std::int32_t word;
    Word mask;
    std::int32_t ifTrue = -1, ifFalse = -1;
  };
  struct Node {
    std::int32_t firstOp = 0, numOps = 0;
    std::int32_t firstBranch = 0, numBranches = 0;
  };
  int build(std::vector<task::OperatorId>& ops, size_t depth);
  void visit(int node, const Word* s, std::vector<task::OperatorId>& out) const;

  std::vector<std::vector<task::Literal>> pre_;
  std::vector<Node> nodes_;
  std::vector<Branch> branches_;
  std::vector<task::OperatorId> ops_;
  int root_ = -1;
};

}  // namespace corvid::planners
