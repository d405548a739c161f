#include "lgp/pathopt_evaluator.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "lgp/verify.hpp"
#include "pathopt/bound.hpp"

namespace corvid::lgp {

namespace {

class PathoptWorker : public BoundWorker {
 public:
  explicit PathoptWorker(const PathoptEvaluator::Settings& settings) : s_(settings) {}

  BoundOutcome evaluate(const BoundJob& job) override {
    pathopt::PathOptions o = s_.options;
    o.seed = static_cast<unsigned>(job.seed & 0xffffffffu);
    if (job.timeLimit > 0) o.timeLimit = std::min(o.timeLimit, job.timeLimit);
    if (job.level == pathopt::BoundLevel::kPose && s_.poseRestarts >= 0) o.restarts = s_.poseRestarts;
    if (job.level != pathopt::BoundLevel::kPath)
      o.starts = job.effort == BoundEffort::kFirst  ? pathopt::PathOptions::Starts::kFirst
                 : job.effort == BoundEffort::kRest ? pathopt::PathOptions::Starts::kRest
                                                    : pathopt::PathOptions::Starts::kAll;
    std::vector<SolveTrace> traces;
    if (s_.traceLevels & (1u << (static_cast<unsigned>(job.level) - 1))) {
      // One entry per iteration: leaving the restoration phase, Ipopt reports its last
      // iteration again in regular mode, and that report is kept.
      o.solver.iterationObserver = [&traces](const optim::IterationInfo& it) {
        if (it.iteration == 0 || traces.empty()) traces.emplace_back();
        SolveTrace& t = traces.back();
        if (static_cast<int>(t.violation.size()) == it.iteration + 1) {
          t.violation.pop_back();
          t.objective.pop_back();
        }
        t.violation.push_back(it.primalInfeasibility);
        t.objective.push_back(it.objective);
      };
    }
    const pathopt::BoundResult* init = nullptr;
    if (job.level == pathopt::BoundLevel::kPath && job.previous && job.previous->warmStart)
      init = static_cast<const pathopt::BoundResult*>(job.previous->warmStart.get());
    auto r = std::make_shared<pathopt::BoundResult>(
        pathopt::solveBound(s_.scene, *job.skeleton, job.level, o, init));
    BoundOutcome out;
    out.traces = std::move(traces);
    out.attempts = r->attempts;
    out.feasible = r->feasible;
    out.cost = r->cost;
    out.eqViolation = r->equalityViolation;
    out.ineqViolation = r->inequalityViolation;
    out.iterations = r->iterations;
    out.seconds = r->seconds;
    out.status = pathopt::boundStatusName(r->status);
    // Also for feasible bounds: which restart, contact side or fallback found the point.
    if (!r->message.empty()) out.status += ": " + r->message;
    if (!r->feasible && !r->worstTerms.empty()) {
      // What to look at first when a skeleton one expected to work fails.
      out.status += "; worst:";
      for (std::size_t i = 0; i < r->worstTerms.size() && i < 3; ++i) {
        char v[32];
        std::snprintf(v, sizeof v, " %.3g", r->worstTerms[i].second);
        out.status += " " + r->worstTerms[i].first + v;
      }
    }
    if (s_.boundPaths || (job.level == pathopt::BoundLevel::kPath && r->feasible))
      out.trajectory = std::make_shared<Trajectory>(
          makeTrajectory(s_.scene, *job.skeleton, *r, s_.task, o.gravity));
    if (job.level == pathopt::BoundLevel::kPath && r->feasible) {
      // A solution must pass `corvid verify`: the checks a user runs on the file alone
      // (free flight, rigidity, slides, momentum, interpenetration, the goal). A path that
      // satisfies the program within its tolerance but not these is not a solution.
      // A search under the linear switch rule (the model until session 12) is verified
      // against that model: its grasped objects may start to turn with the hand.
      VerifyTolerances tolerances;
      if (!o.angularSwitchRule)
        tolerances.switchAngularVelocity = std::numeric_limits<double>::infinity();
      // Likewise its pushes against the search's push cone.
      tolerances.pushAngle = o.pushNormalCone + 0.05;
      std::string failed;
      for (const auto& c : verifyTrajectory(*out.trajectory, tolerances))
        if (!c.ok()) failed += (failed.empty() ? "" : ", ") + c.name + " " + c.where;
      if (!failed.empty()) {
        out.feasible = false;
        if (!s_.boundPaths) out.trajectory.reset();
        out.status = "verify-failed: " + failed;
      }
    }
    if (job.level == pathopt::BoundLevel::kSequence && r->feasible) out.warmStart = r;
    const bool fallback = job.level == pathopt::BoundLevel::kPose ||
                          job.level == pathopt::BoundLevel::kSequence
                              ? o.curvatureFallback
                              : false;
    out.moreStarts = !r->feasible && job.effort == BoundEffort::kFirst &&
                     (o.restarts > 0 || fallback ||
                      (job.level == pathopt::BoundLevel::kSequence && o.contactSides > 0));
    return out;
  }

 private:
  const PathoptEvaluator::Settings s_;
};

}  // namespace

PathoptEvaluator::PathoptEvaluator(const geometry::Scene& scene, const LgpTask& task,
                                   const pathopt::PathOptions& options, int poseRestarts,
                                   unsigned traceLevels, bool boundPaths)
    : settings_{scene, task, options, poseRestarts, traceLevels, boundPaths} {}

std::unique_ptr<BoundWorker> PathoptEvaluator::makeWorker() const {
  return std::make_unique<PathoptWorker>(settings_);
}

Trajectory makeTrajectory(const geometry::Scene& scene, const pathopt::Skeleton& skeleton,
                          const pathopt::BoundResult& r, const LgpTask& task, double gravity) {
  Trajectory t;
  t.dt = r.dt;
  t.gravity = {0.0, 0.0, -gravity};
  t.slices = static_cast<int>(r.slices.size());
  if (r.level != pathopt::BoundLevel::kPath)
    for (const auto& s : r.slices) t.times.push_back(s.time);
  for (std::size_t k = 0; k < skeleton.steps.size(); ++k) {
    const auto& st = skeleton.steps[k];
    int slice = k < r.switchSlices.size() ? r.switchSlices[k] : -1;
    t.skeleton.push_back({st.action, st.args, slice, st.effects});
  }
  for (int f = 0; f < scene.numFrames(); ++f) {
    const geometry::Frame& fr = scene.frame(f);
    bool gripper = fr.hasRole(geometry::kRoleGripper);
    bool robot = !gripper && fr.hasRole(geometry::kRoleRobot);
    // Robot links with a shape are kept (role "robot") so that viewers can draw the arms.
    if (!gripper && !fr.shape.hasGeometry()) continue;
    TrajectoryFrame out;
    out.name = fr.name;
    out.shape = fr.shape.hasGeometry() ? geometry::shapeTypeName(fr.shape.type) : "sphere";
    out.size = {fr.shape.size.x(), fr.shape.size.y(), fr.shape.size.z()};
    out.radius = fr.shape.radius;
    out.mass = fr.mass;
    out.color = {fr.colour[0], fr.colour[1], fr.colour[2], fr.colour[3]};
    out.role = gripper                              ? "gripper"
               : robot                              ? "robot"
               : fr.hasRole(geometry::kRoleObject) ? "object"
                                                   : "fixed";
    bool hasModes = false;
    for (const auto& s : r.slices) {
      const geometry::Pose& p = s.poses.at(static_cast<std::size_t>(f));
      out.poses.push_back({p.pos.x(), p.pos.y(), p.pos.z(), p.rot.w(), p.rot.x(), p.rot.y(),
                           p.rot.z()});
      std::string m = static_cast<std::size_t>(f) < s.modes.size() ? s.modes[f] : "";
      hasModes = hasModes || !m.empty();
      out.modes.push_back(m);
    }
    if (!hasModes || gripper || robot) out.modes.clear();
    // Gripper frames are points for collision purposes; keep their geometry if any.
    t.frames.push_back(std::move(out));
  }
  t.cost = r.cost;
  t.eqViolation = r.equalityViolation;
  t.ineqViolation = r.inequalityViolation;
  for (std::size_t i = 0; i < task.goal.size(); ++i)
    t.goal.push_back({task.goalText[i], task.goal[i].predicate, task.goal[i].frames,
                      task.goal[i].negated});
  return t;
}

}  // namespace corvid::lgp
