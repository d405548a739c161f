#pragma once
// Helpers of the external-planner tests: is a process still there (zombies count as gone),
// and the pids a fake planner recorded.

#include <fstream>
#include <string>
#include <vector>

namespace corvid::testing {

inline bool processAlive(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  if (!in) return false;
  std::string line;
  std::getline(in, line);
  auto close = line.rfind(')');
  if (close == std::string::npos || close + 2 >= line.size()) return false;
  char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

inline std::vector<int> recordedPids(const std::string& file) {
  std::vector<int> pids;
  std::ifstream in(file);
  int p;
  while (in >> p) pids.push_back(p);
  return pids;
}

}  // namespace corvid::testing
