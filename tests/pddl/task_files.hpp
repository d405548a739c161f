#pragma once
// The IPC sample tasks (CORVID_SHARED_DIR/pddl/ipc-sample) and their optimal costs.

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <dirent.h>

namespace corvid::testing {

inline std::string sampleDir() { return std::string(CORVID_SHARED_DIR) + "/pddl/ipc-sample"; }

struct SampleTask {
  std::string domainName;  ///< folder name, e.g. "gripper"
  std::string problemName; ///< file name, e.g. "prob01.pddl"
  std::string domainFile;
  std::string problemFile;
};

inline std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> out;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') out.push_back(e->d_name);
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Every (domain, problem) pair of the sample, sorted.
inline std::vector<SampleTask> sampleTasks() {
  std::vector<SampleTask> tasks;
  for (const std::string& dom : listDir(sampleDir())) {
    std::string dir = sampleDir() + "/" + dom;
    std::vector<std::string> files = listDir(dir);
    if (std::find(files.begin(), files.end(), "domain.pddl") == files.end()) continue;
    for (const std::string& f : files)
      if (f != "domain.pddl" && f.size() > 5 && f.substr(f.size() - 5) == ".pddl")
        tasks.push_back({dom, f, dir + "/domain.pddl", dir + "/" + f});
  }
  return tasks;
}

/// (domain, problem) -> optimal cost, from optimal-costs.csv.
inline std::map<std::pair<std::string, std::string>, double> optimalCosts() {
  std::map<std::pair<std::string, std::string>, double> out;
  std::ifstream in(sampleDir() + "/optimal-costs.csv");
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string d, p, c;
    if (!std::getline(ss, d, ',') || !std::getline(ss, p, ',') || !std::getline(ss, c)) continue;
    if (d == "domain") continue;
    out[{d, p}] = std::stod(c);
  }
  return out;
}

}  // namespace corvid::testing
