#include "lgp/fixed_skeleton.hpp"

#include <cctype>
#include <chrono>

#include "common/diagnostics.hpp"
#include "lgp/bound_batch.hpp"
#include "lgp/symbolic_state.hpp"

namespace corvid::lgp {

std::vector<task::OperatorId> parseSkeleton(const LgpTask& task, const std::string& text) {
  std::vector<task::OperatorId> ops;
  SymbolicState s = initialState(task.symbolic);
  std::size_t pos = 0;
  while ((pos = text.find('(', pos)) != std::string::npos) {
    std::size_t end = text.find(')', pos);
    if (end == std::string::npos)
      throw InputError(SourceLocation{"--skeleton", 1, static_cast<int>(pos) + 1},
                       "unbalanced '(' in the skeleton");
    std::string step;
    bool space = false;
    for (std::size_t i = pos + 1; i < end; ++i) {
      char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
      if (std::isspace(static_cast<unsigned char>(c))) {
        space = !step.empty();
        continue;
      }
      if (space) step += ' ';
      space = false;
      step += c;
    }
    std::string wanted = "(" + step + ")";
    task::OperatorId found = -1;
    for (task::OperatorId op = 0; op < task.symbolic.numOperators(); ++op) {
      if (task.symbolic.operators[op].str() != wanted) continue;
      if (found < 0) found = op;
      if (applicable(task.symbolic, s, op)) {
        found = op;
        break;
      }
    }
    SourceLocation at{"--skeleton", 1, static_cast<int>(pos) + 1};
    if (found < 0) throw InputError(at, wanted + " is not an action of the task");
    if (!applicable(task.symbolic, s, found))
      throw InputError(at, wanted + " is not applicable after the steps before it");
    s = successor(task.symbolic, s, found);
    ops.push_back(found);
    pos = end + 1;
  }
  if (ops.empty()) throw InputError(SourceLocation{"--skeleton", 1, 1}, "empty skeleton");
  return ops;
}

SearchResult evaluateSkeleton(const LgpTask& task, const BoundEvaluator& evaluator,
                              const std::vector<task::OperatorId>& ops, std::uint64_t seed,
                              double timeLimit, bool* reachesGoal,
                              std::vector<BoundOutcome>* outcomes) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  SymbolicState s = initialState(task.symbolic);
  pathopt::Skeleton sk;
  double symCost = 0;
  for (auto op : ops) {
    s = successor(task.symbolic, s, op);
    sk.steps.push_back(task.steps[op]);
    symCost += task.stepCost[op];
  }
  if (reachesGoal) *reachesGoal = isGoal(task.symbolic, s);

  SearchResult r;
  r.stats.nodes = 1;
  auto worker = evaluator.makeWorker();
  BoundOutcome previous;
  bool havePrevious = false;
  double costs[3] = {0, 0, 0};
  r.status = SearchStatus::kExhausted;
  for (int li = 0; li < 3; ++li) {
    BoundJob job;
    job.skeleton = &sk;
    job.level = static_cast<pathopt::BoundLevel>(li + 1);
    job.seed = skeletonSeed(seed, ops, li);
    job.previous = havePrevious ? &previous : nullptr;
    job.timeLimit = std::max(0.0, timeLimit - elapsed());
    BoundOutcome o = worker->evaluate(job);
    addBoundRecord(r, boundRecord(0, sk, li + 1, o, elapsed()));
    if (outcomes) outcomes->push_back(o);
    if (!o.feasible) break;
    costs[li] = o.cost;
    if (li == 2) {
      r.solutions.push_back(makeSolution(0, ops, sk, symCost, costs, o, r.records.back().time));
      r.status = SearchStatus::kSolutions;
    }
    previous = std::move(o);
    havePrevious = true;
  }
  r.stats.elapsed = elapsed();
  return r;
}

}  // namespace corvid::lgp
