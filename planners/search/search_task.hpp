#pragma once
/// @file
/// The GroundTask compiled for fast search: states are bit vectors (one bit per fact,
/// derived facts included, packed into 64-bit words), operators carry their effects as
/// word masks, axioms are evaluated by a counter-based fixpoint per stratum, and costs are
/// integers (IPC action costs are whole numbers; fractional costs are scaled, see
/// `costScale`).

#include <cstdint>
#include <limits>
#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::planners {

using Word = std::uint64_t;
using Cost = long long;
using StateId = std::int32_t;
constexpr Cost kInfiniteCost = std::numeric_limits<Cost>::max() / 4;

/// A literal resolved to its word and bit.
struct PackedLiteral {
  std::int32_t word = 0;
  Word mask = 0;
  bool negated = false;
};

inline bool holds(const Word* s, const PackedLiteral& l) {
  return ((s[l.word] & l.mask) != 0) != l.negated;
}
inline bool testFact(const Word* s, task::FactId f) { return (s[f >> 6] >> (f & 63)) & 1u; }
inline void setFact(Word* s, task::FactId f) { s[f >> 6] |= Word(1) << (f & 63); }
inline void clearFact(Word* s, task::FactId f) { s[f >> 6] &= ~(Word(1) << (f & 63)); }

class SearchTask {
 public:
  /// Compiles `task`; it must outlive this object.
  explicit SearchTask(const task::GroundTask& task);

  const task::GroundTask& task() const { return *task_; }
  int numWords() const { return numWords_; }
  int numFacts() const { return task_->numFacts(); }
  int numOperators() const { return task_->numOperators(); }
  /// Integer cost of operator `op` used by searches and heuristics.
  Cost cost(task::OperatorId op) const { return costs_[op]; }
  /// 1 when all costs are whole numbers; otherwise costs were multiplied by this and rounded.
  double costScale() const { return costScale_; }
  bool hasAxioms() const { return !task_->axioms.empty(); }
  bool hasConditionalEffects() const { return hasConditional_; }
  /// True when every operator costs the same (breadth-first is then cost-optimal).
  bool unitCost() const { return unitCost_; }

  /// Writes the initial state (numWords() words), derived facts evaluated.
  void initialState(Word* out) const;
  /// Writes the successor of `s` under `op` (applicable in `s`) to `out`; `out != s`.
  void apply(const Word* s, task::OperatorId op, Word* out) const;
  bool isGoal(const Word* s) const;
  bool applicable(const Word* s, task::OperatorId op) const;
  /// Recomputes every derived fact of `s` from its basic facts.
  void evaluateAxioms(Word* s) const;

 private:
  struct CompiledOp {
    std::vector<PackedLiteral> pre;
    std::vector<std::pair<std::int32_t, Word>> addMasks, delMasks;  // unconditional
    struct Conditional {
      std::vector<PackedLiteral> condition;
      task::FactId fact;
      bool del;
    };
    std::vector<Conditional> conditional;
  };
  struct CompiledAxiom {
    std::vector<PackedLiteral> fixed;  // literals settled before the stratum starts
    int pending = 0;                   // positive same-stratum derived literals
    task::FactId head;
  };

  const task::GroundTask* task_;
  int numWords_ = 0;
  std::vector<Cost> costs_;
  double costScale_ = 1;
  bool hasConditional_ = false;
  bool unitCost_ = true;
  std::vector<CompiledOp> ops_;
  std::vector<PackedLiteral> goal_;
  std::vector<Word> initBasic_;
  std::vector<Word> derivedMask_;
  std::vector<CompiledAxiom> axioms_;
  std::vector<std::pair<int, int>> strata_;              // [begin, end) into axioms_
  std::vector<std::vector<std::int32_t>> axiomTriggers_;  // fact -> axioms (same stratum)
  mutable std::vector<int> counters_;
  mutable std::vector<task::FactId> queue_;
  mutable std::vector<std::pair<task::FactId, bool>> fired_;
};

PackedLiteral packLiteral(const task::Literal& l);

}  // namespace corvid::planners
