// `corvid bench SUITE.yaml [options]`: runs the competition harness, scripts/corvid-bench
// (Python, Debian's python3 with python3-yaml and python3-matplotlib), with this corvid
// executable as the planner unless the suite names another. See docs/bench.md.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

std::string harnessScript() {
  if (const char* env = std::getenv("CORVID_BENCH")) return env;
  return std::string(CORVID_SOURCE_DIR) + "/scripts/corvid-bench";
}

int run(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty())
    throw corvid::UsageError("expects a suite file: corvid bench SUITE.yaml [options] "
                             "(corvid bench --help lists the options)");
  const std::string script = harnessScript();
  if (!std::filesystem::exists(script))
    throw std::runtime_error("the harness " + script +
                             " is missing (set CORVID_BENCH to its path)");
  // The harness takes its corvid from the suite's `corvid:` first, then $CORVID: running
  // `corvid bench` means "benchmark this corvid" unless the suite names another one.
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) setenv("CORVID", self.c_str(), 1);
  std::vector<std::string> full = {"/usr/bin/python3", script};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& s : full) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  execv(cargv[0], cargv.data());
  throw std::runtime_error("cannot run /usr/bin/python3: " + std::string(std::strerror(errno)));
}

}  // namespace

CORVID_COMMAND(bench, "run a benchmark suite (parallel, limited, resumable; docs/bench.md)",
               run);
