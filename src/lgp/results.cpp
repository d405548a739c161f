#include "lgp/results.hpp"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "common/diagnostics.hpp"
#include "lgp/outcome_pipe.hpp"

namespace corvid::lgp {

using nlohmann::json;

std::string planText(const pathopt::Skeleton& skeleton, double cost) {
  std::string out;
  for (const auto& s : skeleton.steps) {
    out += "(" + s.action;
    for (const auto& a : s.args) out += " " + a;
    out += ")\n";
  }
  char line[64];
  std::snprintf(line, sizeof line, "; cost = %.6g (general cost)\n", cost);
  return out + line;
}

namespace {

json skeletonJson(const pathopt::Skeleton& s) {
  json a = json::array();
  for (const auto& st : s.steps) a.push_back({{"action", st.action}, {"args", st.args}});
  return a;
}

}  // namespace

std::string summaryJson(const SearchResult& r, const SummaryInfo& info, bool finished) {
  json j;
  j["format"] = "corvid-lgp-summary/1";
  j["domain"] = info.domainFile;
  j["problem"] = info.problemFile;
  j["scene"] = info.sceneFile;
  json settings = json::object();
  for (const auto& kv : info.settings) settings[kv.first] = kv.second;
  j["settings"] = settings;
  j["goal"] = info.goal;
  j["finished"] = finished;
  j["status"] = finished ? searchStatusName(r.status) : "running";
  const auto& s = r.stats;
  j["stats"] = {{"nodes", s.nodes},
                {"expanded", s.expanded},
                {"bounds", {s.bounds[0], s.bounds[1], s.bounds[2]}},
                {"infeasible", {s.infeasible[0], s.infeasible[1], s.infeasible[2]}},
                {"boundSeconds", {s.boundSeconds[0], s.boundSeconds[1], s.boundSeconds[2]}},
                {"generalisedPruned", s.generalisedPruned},
                {"distancePruned", s.distancePruned},
                {"symbolicStates", s.symbolicStates},
                {"elapsed", s.elapsed}};
  if (s.cpuSeconds >= 0) j["stats"]["cpuSeconds"] = s.cpuSeconds;
  json evals = json::array();
  for (const auto& e : r.records) {
    json ev = {{"node", e.node},
                     {"skeleton", e.skeleton},
                     {"level", e.level},
                     {"feasible", e.feasible},
                     {"cost", e.cost},
                     {"violation", {{"eq", e.eqViolation}, {"ineq", e.ineqViolation}}},
                     {"iterations", e.iterations},
                     {"seconds", e.seconds},
                     {"time", e.time},
                     {"status", e.status}};
    if (e.started >= 0) ev["started"] = e.started;
    if (e.finished >= 0) ev["finished"] = e.finished;
    if (!e.traces.empty()) ev["traces"] = tracesToJson(e.traces);
    if (!e.attempts.empty()) ev["attempts"] = e.attempts;
    evals.push_back(std::move(ev));
  }
  j["evaluations"] = evals;
  json sols = json::array();
  for (std::size_t k = 0; k < r.solutions.size(); ++k) {
    const auto& sol = r.solutions[k];
    sols.push_back({{"index", k + 1},
                    {"dir", "solution-" + std::to_string(k + 1)},
                    {"time", sol.time},
                    {"cost", sol.cost},
                    {"symbolicCost", sol.symbolicCost},
                    {"boundCosts", {sol.boundCost[0], sol.boundCost[1], sol.boundCost[2]}},
                    {"skeleton", skeletonJson(sol.skeleton)},
                    {"plan", skeletonText(sol.skeleton)}});
    if (sol.cpuTime >= 0) sols.back()["cpuTime"] = sol.cpuTime;
  }
  j["solutions"] = sols;
  json ranking = json::array();
  for (int k : r.ranking()) ranking.push_back(k + 1);
  j["ranking"] = ranking;
  if (info.plannerCalls) {
    json calls = json::array();
    for (const auto& c : *info.plannerCalls)
      calls.push_back({{"index", c.index},
                       {"planner", c.planner},
                       {"status", c.status},
                       {"seconds", c.seconds},
                       {"time", c.time},
                       {"forbiddenPlans", c.forbiddenPlans},
                       {"forbiddenPrefixes", c.forbiddenPrefixes},
                       {"skeleton", c.skeleton},
                       {"symbolicCost", c.symbolicCost},
                       {"verdict", c.verdict},
                       {"forbidden", c.forbidden},
                       {"message", c.message}});
    j["planner_calls"] = calls;
  }
  return j.dump(1) + "\n";
}

void writeSolution(const std::string& dir, const SearchResult& r, int k) {
  const Solution& s = r.solutions.at(static_cast<std::size_t>(k));
  std::filesystem::path sub = std::filesystem::path(dir) / ("solution-" + std::to_string(k + 1));
  std::filesystem::create_directories(sub);
  writeFileAtomic((sub / "plan.txt").string(), planText(s.skeleton, s.cost));
  if (s.trajectory) writeFileAtomic((sub / "trajectory.json").string(), trajectoryToJson(*s.trajectory));
}

void writeSummary(const std::string& dir, const SearchResult& r, const SummaryInfo& info,
                  bool finished) {
  std::filesystem::create_directories(dir);
  writeFileAtomic((std::filesystem::path(dir) / "summary.json").string(),
                  summaryJson(r, info, finished));
}

}  // namespace corvid::lgp
