#include "planners/ipc/skeleton_stream.hpp"

#include <chrono>
#include <cmath>

#include "planners/ipc/external_planner.hpp"
#include "planners/ipc/forbid_plans.hpp"
#include "planners/ipc/plan_matching.hpp"
#include "planners/ipc/strips_ground_writer.hpp"
#include "translators/export/ground_writer.hpp"

namespace corvid::external {

SkeletonStream::SkeletonStream(const task::GroundTask& task,
                               std::unique_ptr<planners::TaskPlanner> planner)
    : task_(task), planner_(std::move(planner)) {}

void SkeletonStream::forbidPrefix(const std::vector<task::OperatorId>& prefix) {
  prefixes_.push_back(prefix);
}

std::optional<planners::Plan> SkeletonStream::next(const planners::Limits& limits) {
  std::vector<std::vector<task::OperatorId>> plans;
  for (const auto& p : proposed_) plans.push_back(p.steps);
  ForbidResult f = forbidPlans(task_, plans, prefixes_);

  Call call;
  call.planner = planner_->name();
  call.forbiddenPlans = static_cast<int>(plans.size());
  call.forbiddenPrefixes = static_cast<int>(prefixes_.size());
  auto t0 = std::chrono::steady_clock::now();
  planners::PlanResult r;
  if (auto* ext = dynamic_cast<ExternalPlanner*>(planner_.get())) {
    std::optional<exporter::ExportedTask> exported;
    if (ext->config().stripsProfile) {
      exported = writeStripsGroundTask(f.task, &r.message);
    } else {
      exporter::GroundPddl pddl = exporter::writeGroundTask(f.task);
      exported.emplace();
      exported->domainText = pddl.domainText;
      exported->problemText = pddl.problemText;
    }
    if (exported) r = ext->solveExported(*exported, f.task, limits);
  } else {
    planners::PlanningInput in;
    in.task = &f.task;
    r = planner_->solve(in, limits);
  }
  call.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  call.status = r.status;
  call.message = r.message;
  const planners::Plan* best = r.best();
  if (r.status != planners::PlanStatus::kSolved || !best) {
    calls_.push_back(std::move(call));
    return std::nullopt;
  }
  planners::Plan plan;
  plan.foundAfterSeconds = best->foundAfterSeconds;
  for (auto op : best->steps) plan.steps.push_back(f.origin.at(op));
  // The reformulation must preserve validity; check on the original before handing it out.
  std::vector<bool> state = replayState(task_, {});
  for (auto op : plan.steps) {
    if (!holds(task_.operators[op].precondition, state)) {
      call.status = planners::PlanStatus::kError;
      call.message = "reformulated plan is not applicable on the original task";
      calls_.push_back(std::move(call));
      return std::nullopt;
    }
    applyOperator(task_, op, state);
    plan.cost += task_.operators[op].cost;
  }
  if (!holds(task_.goal, state)) {
    call.status = planners::PlanStatus::kError;
    call.message = "reformulated plan does not reach the original goal";
    calls_.push_back(std::move(call));
    return std::nullopt;
  }
  call.plan = plan.steps;
  call.cost = plan.cost;
  calls_.push_back(std::move(call));
  proposed_.push_back(plan);
  return plan;
}

std::vector<planners::Plan> SkeletonStream::take(int k, const planners::Limits& limits) {
  std::vector<planners::Plan> out;
  auto t0 = std::chrono::steady_clock::now();
  while (static_cast<int>(out.size()) < k) {
    planners::Limits l = limits;
    if (std::isfinite(limits.timeSeconds)) {
      double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      l.timeSeconds = limits.timeSeconds - used;
      if (l.timeSeconds <= 0) break;
    }
    auto p = next(l);
    if (!p) break;
    out.push_back(*p);
  }
  return out;
}

}  // namespace corvid::external
