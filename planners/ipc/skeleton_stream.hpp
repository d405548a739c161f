#pragma once
/// @file
/// A stream of distinct plans (skeletons) from any TaskPlanner, built-in or external, by
/// iterated forbid-plan reformulation (forbid_plans.hpp): each call re-plans on the task with
/// every plan proposed so far and every prefix reported infeasible forbidden, until k plans
/// or the time limit. The LGP search uses it to get skeletons from an external planner and
/// to feed back the prefixes its geometric bounds found infeasible.
///
/// Usage:
/// \code
///   SkeletonStream stream(groundTask, makePlanner("external:fd-lama-first"));
///   while (auto plan = stream.next(limits)) {
///     ...evaluate plan->steps; if prefix [0, k) is infeasible:
///     stream.forbidPrefix({plan->steps.begin(), plan->steps.begin() + k});
///   }
///   // stream.calls() records which planner proposed what and how long each call took.
/// \endcode
/// Built-in planners solve the reformulated grounded task directly; external ones are given
/// it as propositional PDDL (translators/export/ground_writer.hpp), so any IPC planner works;
/// the `strips` preset gets the npm planner's dialect (strips_ground_writer.hpp).
/// `corvid solve --planner` drives a stream with the geometric bounds: src/lgp/stream_search.hpp.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/task_planner.hpp"

namespace corvid::external {

class SkeletonStream {
 public:
  /// One call of the underlying planner.
  struct Call {
    std::string planner;
    planners::PlanStatus status = planners::PlanStatus::kError;
    double seconds = 0;
    int forbiddenPlans = 0;     ///< plans forbidden in this call's task
    int forbiddenPrefixes = 0;  ///< prefixes forbidden in this call's task
    std::vector<task::OperatorId> plan;  ///< the proposed plan (original operator ids), if any
    double cost = 0;
    std::string message;
  };

  /// `task` must outlive the stream.
  SkeletonStream(const task::GroundTask& task, std::unique_ptr<planners::TaskPlanner> planner);

  /// The next plan distinct from all earlier ones and avoiding every forbidden prefix, or
  /// nullopt when the planner found none (see calls().back() for the status). Each plan is
  /// checked on the original task before it is returned.
  std::optional<planners::Plan> next(const planners::Limits& limits);

  /// Forbids every plan that starts with `prefix` from the next call on.
  void forbidPrefix(const std::vector<task::OperatorId>& prefix);

  /// Up to `k` distinct plans within `limits.timeSeconds` in total (each call gets what is
  /// left); stops early when the planner finds no more.
  std::vector<planners::Plan> take(int k, const planners::Limits& limits);

  const std::vector<planners::Plan>& proposed() const { return proposed_; }
  const std::vector<Call>& calls() const { return calls_; }

 private:
  const task::GroundTask& task_;
  std::unique_ptr<planners::TaskPlanner> planner_;
  std::vector<planners::Plan> proposed_;
  std::vector<std::vector<task::OperatorId>> prefixes_;
  std::vector<Call> calls_;
};

}  // namespace corvid::external
