#include "pathopt/ompl_init.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "collision/broad_phase.hpp"
#include "collision/signed_distance.hpp"
#include "geometry/scene_state.hpp"
#include "pathopt/path_layout.hpp"

namespace corvid::pathopt {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* segmentPlanName(SegmentPlan p) {
  switch (p) {
    case SegmentPlan::kStraight: return "straight";
    case SegmentPlan::kPlanned: return "planned";
    case SegmentPlan::kFailed: return "failed";
  }
  return "?";
}

std::string OmplInitReport::summary() const {
  std::ostringstream out;
  out << "OMPL init: " << planned << " of " << segments << " segments re-planned";
  if (failed > 0) out << ", " << failed << " failed";
  out << ", " << seconds << " s";
  return out.str();
}

namespace {

// OMPL seeds every RNG instance from one global sequence; seeding the instances of one query
// locally makes each query repeatable however many ran before it in the process.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, unsigned seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, unsigned seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

/// The collision rule of a query over one SceneState.
class Checker {
 public:
  explicit Checker(const JointPathQuery& q)
      : q_(q), state_(*q.config), broad_(*q.config), moves_(q.config->numFrames(), false) {
    std::vector<bool> robot(q.config->numQ(), false);
    for (int i : q.robotQ) robot.at(i) = true;
    for (int f = 0; f < q.config->numFrames(); ++f)
      for (int d : q.config->dofsOf(f))
        if (robot[d]) moves_[f] = true;
    for (const Eigen::VectorXd* end : {&q.start, &q.goal}) {
      for (const auto& [pair, d] : distances(*end)) {
        if (d >= q.margin) continue;
        auto it = allowance_.find(pair);
        allowance_[pair] = it == allowance_.end() ? d : std::min(it->second, d);
      }
    }
  }

  bool valid(const Eigen::VectorXd& robot) {
    for (const auto& [pair, d] : distances(robot)) {
      auto it = allowance_.find(pair);
      const double limit = it == allowance_.end() ? q_.margin : it->second - 1e-6;
      if (d < limit) return false;
    }
    return true;
  }

 private:
  std::vector<std::pair<std::pair<int, int>, double>> distances(const Eigen::VectorXd& robot) {
    Eigen::VectorXd q = q_.base;
    for (size_t i = 0; i < q_.robotQ.size(); ++i) q[q_.robotQ[i]] = robot[static_cast<Eigen::Index>(i)];
    state_.setQ(q);
    broad_.update(state_);
    std::vector<std::pair<std::pair<int, int>, double>> out;
    for (auto [a, b] : broad_.candidatePairs(std::max(0.0, q_.margin) + 1e-6)) {
      if (!moves_[a] && !moves_[b]) continue;
      out.push_back({{a, b}, collision::frameDistance(state_, a, b).distance});
    }
    return out;
  }

  const JointPathQuery& q_;
  geometry::SceneState state_;
  collision::BroadPhase broad_;
  std::vector<bool> moves_;
  std::map<std::pair<int, int>, double> allowance_;
};

Eigen::VectorXd toEigen(const ob::State* s, int n) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = r->values[i];
  return v;
}

void fromEigen(const Eigen::VectorXd& v, ob::State* s) {
  auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  for (Eigen::Index i = 0; i < v.size(); ++i) r->values[i] = v[i];
}

/// The point at fraction a in [0, 1] of the path's joint-space length.
Eigen::VectorXd pointAt(const std::vector<Eigen::VectorXd>& path, double a) {
  std::vector<double> cum{0.0};
  for (size_t i = 1; i < path.size(); ++i) cum.push_back(cum.back() + (path[i] - path[i - 1]).norm());
  const double s = std::clamp(a, 0.0, 1.0) * cum.back();
  for (size_t i = 1; i < path.size(); ++i) {
    if (s <= cum[i] || i + 1 == path.size()) {
      const double len = cum[i] - cum[i - 1];
      const double u = len > 0 ? std::clamp((s - cum[i - 1]) / len, 0.0, 1.0) : 1.0;
      return (1 - u) * path[i - 1] + u * path[i];
    }
  }
  return path.back();
}

}  // namespace

bool jointStateValid(const JointPathQuery& query, const Eigen::VectorXd& robot) {
  Checker c(query);
  return c.valid(robot);
}

SegmentPlan planJointPath(const JointPathQuery& query, std::vector<Eigen::VectorXd>& path) {
  if (!query.config) throw std::invalid_argument("planJointPath: no configuration");
  const int n = static_cast<int>(query.robotQ.size());
  if (query.start.size() != n || query.goal.size() != n ||
      query.base.size() != query.config->numQ() || n == 0)
    throw std::invalid_argument("planJointPath: start, goal or base has the wrong size");
  if (!(query.resolution > 0) || !(query.timeLimit > 0))
    throw std::invalid_argument("planJointPath: resolution and timeLimit must be positive");
  path = {query.start, query.goal};
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  const Eigen::VectorXd lo = query.config->qLower(), hi = query.config->qUpper();
  for (int i = 0; i < n; ++i) {
    const int k = query.robotQ[i];
    const double reach = std::max(std::abs(query.start[i]), std::abs(query.goal[i])) + 3.141592653589793;
    bounds.setLow(i, std::isfinite(lo[k]) ? std::min(lo[k], std::min(query.start[i], query.goal[i])) : -reach);
    bounds.setHigh(i, std::isfinite(hi[k]) ? std::max(hi[k], std::max(query.start[i], query.goal[i])) : reach);
  }
  space->setBounds(bounds);
  const unsigned seed = query.seed * 2654435761u + 1u;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto checker = std::make_shared<Checker>(query);
  si->setStateValidityChecker([checker, n](const ob::State* s) {
    return checker->valid(toEigen(s, n));
  });
  si->setStateValidityCheckingResolution(
      std::min(1.0, query.resolution / std::max(1e-9, space->getMaximumExtent())));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  fromEigen(query.start, start.get());
  fromEigen(query.goal, goal.get());
  if (!si->isValid(start.get()) || !si->isValid(goal.get())) return SegmentPlan::kFailed;
  if (si->checkMotion(start.get(), goal.get())) return SegmentPlan::kStraight;

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  SeededRRTConnect planner(si, seed + 1);
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ob::PlannerStatus status = planner.ob::Planner::solve(query.timeLimit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return SegmentPlan::kFailed;
  auto* geometric = pdef->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(si, seed + 2);
  simplifier.reduceVertices(*geometric);
  simplifier.shortcutPath(*geometric);
  simplifier.collapseCloseVertices(*geometric);
  // Smoothed corners: a polyline with sharp turns costs P3 many iterations of accelerations.
  simplifier.smoothBSpline(*geometric, 3);
  if (!geometric->check()) return SegmentPlan::kFailed;
  path.clear();
  for (const ob::State* s : geometric->getStates()) path.push_back(toEigen(s, n));
  path.front() = query.start;
  path.back() = query.goal;
  return SegmentPlan::kPlanned;
}

Eigen::VectorXd omplInitialGuess(const geometry::Scene& scene, const Skeleton& skeleton,
                                 const PathOptions& options, const Eigen::VectorXd& coarseX,
                                 const Eigen::VectorXd& x0, OmplInitReport* report) {
  const auto begin = std::chrono::steady_clock::now();
  const internal::SkeletonModel model = internal::buildSkeletonModel(scene, skeleton);
  const internal::SliceLayout fine = internal::buildSliceLayout(model, BoundLevel::kPath, options);
  const internal::SliceLayout coarse =
      internal::buildSliceLayout(model, BoundLevel::kSequence, options);
  if (x0.size() < fine.numSliceVars || coarseX.size() < coarse.numSliceVars)
    throw std::invalid_argument("omplInitialGuess: the P2 or P3 vector does not fit the skeleton");
  OmplInitReport rep;
  Eigen::VectorXd x = x0;
  const auto& rq = model.robotQ;
  for (int e = 0; e <= model.numSteps; ++e) {
    const geometry::Scene& cfg = model.configs[e];
    const int nq = cfg.numQ();
    // The keyframes of the epoch, exactly those that PathProblem::interpolateFrom uses.
    std::vector<std::pair<double, Eigen::VectorXd>> keys;
    if (e == 0) keys.push_back({0.0, model.configQ0[0]});
    for (int c = 0; c < coarse.numSlices; ++c)
      if (coarse.epoch[c] == e) keys.push_back({coarse.time[c], coarseX.segment(coarse.varOffset[c], nq)});
    if (keys.size() < 2) continue;
    JointPathQuery q;
    q.config = &cfg;
    q.base = keys.front().second;
    q.robotQ = rq;
    q.start.resize(static_cast<Eigen::Index>(rq.size()));
    q.goal.resize(q.start.size());
    for (size_t i = 0; i < rq.size(); ++i) {
      q.start[static_cast<Eigen::Index>(i)] = keys.front().second[rq[i]];
      q.goal[static_cast<Eigen::Index>(i)] = keys.back().second[rq[i]];
    }
    if ((q.start - q.goal).norm() < 1e-9) continue;
    ++rep.segments;
    q.margin = options.collisionMargin;
    q.resolution = options.omplResolution;
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    q.timeLimit = options.timeLimit > 0
                      ? std::max(1e-3, std::min(options.omplTimeLimit, 0.5 * options.timeLimit - used))
                      : options.omplTimeLimit;
    q.seed = options.seed * 131u + static_cast<unsigned>(e);
    std::vector<Eigen::VectorXd> path;
    const SegmentPlan plan = planJointPath(q, path);
    if (plan == SegmentPlan::kFailed) ++rep.failed;
    if (plan != SegmentPlan::kPlanned) continue;
    ++rep.planned;
    const double t0 = keys.front().first, t1 = keys.back().first;
    for (int t = 0; t < fine.numSlices; ++t) {
      if (fine.epoch[t] != e) continue;
      const double a = t1 > t0 ? std::clamp((fine.time[t] - t0) / (t1 - t0), 0.0, 1.0) : 1.0;
      const Eigen::VectorXd r = pointAt(path, a);
      for (size_t i = 0; i < rq.size(); ++i) x[fine.varOffset[t] + rq[i]] = r[static_cast<Eigen::Index>(i)];
    }
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (report) *report = rep;
  return x;
}

}  // namespace corvid::pathopt
