#pragma once
// The IPC sample tasks with their proven optimal costs (optimal-costs.csv), loaded once.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tests/pddl/task_files.hpp"
#include "translators/load.hpp"

namespace corvid::planners::testing {

struct SampleTask {
  std::string domain, problem;  // folder and file name, as in the CSV
  std::string domainFile, problemFile;
  double optimalCost = -1;      // -1 when not listed
};

// The sample folder and the optimal-cost table are read by the front end's tests too.
using corvid::testing::optimalCosts;
using corvid::testing::sampleDir;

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
