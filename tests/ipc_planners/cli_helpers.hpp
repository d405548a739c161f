#pragma once
// Helpers of the tests that run the corvid binary: a temporary folder per test case, the
// binary run in it (stdout and stderr to files there), and whole-file reads.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "planners/ipc/process_runner.hpp"

namespace corvid::testing {

inline const std::string& corvidBinary() {
  static const std::string path = std::string(CORVID_BINARY_DIR) + "/bin/corvid";
  return path;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh folder under the system temporary folder, named after `prefix`, the process and
/// the running test case; removed at destruction.
class TestDir {
 public:
  explicit TestDir(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() /
              (prefix + "-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(path_);
  }
  ~TestDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Runs `corvid ARGS...` in `dir` with stdout and stderr in dir/stdout.txt and dir/stderr.txt.
inline external::ProcessOutcome runCorvid(const std::vector<std::string>& args,
                                          const std::filesystem::path& dir, double seconds = 60) {
  external::ProcessSpec s;
  s.argv = {corvidBinary()};
  s.argv.insert(s.argv.end(), args.begin(), args.end());
  s.workDir = dir.string();
  s.stderrFile = (dir / "stderr.txt").string();
  s.stdoutFile = (dir / "stdout.txt").string();
  s.timeSeconds = seconds;
  return external::runProcess(s);
}

}  // namespace corvid::testing
