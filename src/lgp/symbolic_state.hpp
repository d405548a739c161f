#pragma once
/// @file
/// States and successors of the symbolic part of an LGP task: one bit per fact, derived facts
/// recomputed by the task's stratified axioms after every transition.

#include <vector>

#include "translators/task/ground_task.hpp"

namespace corvid::lgp {

using SymbolicState = std::vector<bool>;

/// The initial state (init facts, then axioms).
SymbolicState initialState(const task::GroundTask& t);
/// True when every literal holds in `s`.
bool holds(const SymbolicState& s, const std::vector<task::Literal>& lits);
bool applicable(const task::GroundTask& t, const SymbolicState& s, task::OperatorId op);
/// The successor of `s` under `op` (PDDL semantics: conditions in the old state, add wins).
/// Precondition: applicable(t, s, op).
SymbolicState successor(const task::GroundTask& t, const SymbolicState& s, task::OperatorId op);
bool isGoal(const task::GroundTask& t, const SymbolicState& s);

}  // namespace corvid::lgp
