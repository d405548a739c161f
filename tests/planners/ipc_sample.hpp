#pragma once
// The IPC sample tasks with their proven optimal costs (optimal-costs.csv), loaded once.

#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "translators/load.hpp"

namespace corvid::planners::testing {

struct SampleTask {
  std::string domain, problem;  // folder and file name, as in the CSV
  std::string domainFile, problemFile;
  double optimalCost = -1;      // -1 when not listed
};

inline std::string sampleDir() { return std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample"; }

inline std::map<std::pair<std::string, std::string>, double> optimalCosts() {
  std::map<std::pair<std::string, std::string>, double> costs;
  std::ifstream in(sampleDir() + "/optimal-costs.csv");
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string d, p, c;
    if (!std::getline(ss, d, ',') || !std::getline(ss, p, ',') || !std::getline(ss, c)) continue;
    if (d == "domain") continue;
    costs[{d, p}] = std::stod(c);
  }
  return costs;
}

inline SampleTask sampleTask(const std::string& domain, const std::string& problem) {
  static const auto costs = optimalCosts();
  SampleTask t;
  t.domain = domain;
  t.problem = problem;
  t.domainFile = sampleDir() + "/" + domain + "/domain.pddl";
  t.problemFile = sampleDir() + "/" + domain + "/" + problem;
  auto it = costs.find({domain, problem});
  if (it != costs.end()) t.optimalCost = it->second;
  return t;
}

/// Grounded tasks are cached: several tests plan on the same ones.
inline const task::GroundTask& grounded(const SampleTask& t) {
  static std::map<std::string, std::unique_ptr<task::GroundTask>> cache;
  auto& slot = cache[t.problemFile];
  if (!slot)
    slot = std::make_unique<task::GroundTask>(translators::loadTask(t.domainFile, t.problemFile));
  return *slot;
}

}  // namespace corvid::planners::testing
