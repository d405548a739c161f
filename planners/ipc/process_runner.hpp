#pragma once
/// @file
/// Runs one external program under a time and a memory limit, in its own process group,
/// and makes sure nothing of it survives the call.
///
/// The child gets `setrlimit(RLIMIT_AS)` for the memory limit and no core dumps; a watchdog
/// in the caller polls the child and, at the time limit (or when the cancel flag is raised),
/// sends SIGTERM to the whole process group, then SIGKILL after a grace period. When the
/// child exits on its own, the group is still sent SIGKILL so that background processes it
/// started are not left behind.

#include <atomic>
#include <limits>
#include <string>
#include <vector>

namespace corvid::external {

struct ProcessSpec {
  /// Program and arguments; argv[0] is looked up on PATH when it contains no '/'.
  std::vector<std::string> argv;
  std::string workDir;     ///< the child's working directory (must exist)
  std::string stdoutFile;  ///< where the child's stdout goes (truncated); empty: /dev/null
  std::string stderrFile;  ///< where the child's stderr goes (truncated); empty: /dev/null
  double timeSeconds = std::numeric_limits<double>::infinity();  ///< wall clock
  double memoryMiB = std::numeric_limits<double>::infinity();    ///< address space
  double graceSeconds = 1.0;  ///< between SIGTERM and SIGKILL at the time limit
  const std::atomic<bool>* cancel = nullptr;
};

struct ProcessOutcome {
  bool started = false;      ///< false: fork/exec failed, see `error`
  bool timedOut = false;     ///< the watchdog stopped it at the time limit
  bool cancelled = false;    ///< the watchdog stopped it because `cancel` was raised
  bool exited = false;       ///< normal exit, `exitCode` valid
  int exitCode = -1;
  int signal = 0;            ///< the terminating signal when not `exited`
  double seconds = 0;        ///< wall clock from start to reaping
  double peakMemoryMiB = 0;  ///< max resident set of the child (from wait4)
  std::string error;         ///< why it could not be started
};

/// Runs the process to completion or until a limit. Never throws for a misbehaving child.
ProcessOutcome runProcess(const ProcessSpec& spec);

/// The last `maxBytes` bytes of a file ("" when it cannot be read), starting at a line break.
std::string fileTail(const std::string& path, std::size_t maxBytes = 2000);

/// Quotes `s` for /bin/sh (single quotes).
std::string shellQuote(const std::string& s);

/// Resolves a program name on PATH; returns "" when not found. Names containing '/' are
/// returned when they are executable.
std::string findOnPath(const std::string& program);

}  // namespace corvid::external
