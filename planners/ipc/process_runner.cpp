#include "planners/ipc/process_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <cctype>
#include <fstream>
#include <sstream>
#include <thread>

namespace corvid::external {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

int openOutput(const std::string& path) {
  if (path.empty()) return ::open("/dev/null", O_WRONLY);
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
}

// Runs in the forked child: only async-signal-safe calls until exec.
[[noreturn]] void childMain(const ProcessSpec& spec, char** argv, int errPipe) {
  ::setpgid(0, 0);
  struct rlimit core {0, 0};
  ::setrlimit(RLIMIT_CORE, &core);
  if (std::isfinite(spec.memoryMiB) && spec.memoryMiB > 0) {
    rlim_t bytes = static_cast<rlim_t>(spec.memoryMiB * 1024.0 * 1024.0);
    struct rlimit as {bytes, bytes};
    ::setrlimit(RLIMIT_AS, &as);
  }
  int in = ::open("/dev/null", O_RDONLY);
  int out = openOutput(spec.stdoutFile);
  int err = openOutput(spec.stderrFile);
  if (in >= 0) ::dup2(in, 0);
  if (out >= 0) ::dup2(out, 1);
  if (err >= 0) ::dup2(err, 2);
  if (!spec.workDir.empty() && ::chdir(spec.workDir.c_str()) != 0) {
    int e = errno;
    ssize_t ignored = ::write(errPipe, &e, sizeof e);
    (void)ignored;
    ::_exit(127);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::execvp(argv[0], argv);
  int e = errno;
  ssize_t ignored = ::write(errPipe, &e, sizeof e);
  (void)ignored;
  ::_exit(127);
}

// True while some process of the group is alive; zombies (whose parent is gone and which
// wait for a reaper) do not count.
bool groupAlive(pid_t pgid) {
  if (::kill(-pgid, 0) != 0 && errno != EPERM) return false;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    std::ifstream in(entry.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;
    auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 1));
    char state = 0;
    long ppid = 0, pgrp = 0;
    rest >> state >> ppid >> pgrp;
    if (pgrp == pgid && state != 'Z' && state != 'X') return true;
  }
  return false;
}

}  // namespace

ProcessOutcome runProcess(const ProcessSpec& spec) {
  ProcessOutcome result;
  if (spec.argv.empty()) {
    result.error = "empty command";
    return result;
  }
  std::vector<std::string> args = spec.argv;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
    result.error = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  auto t0 = Clock::now();
  pid_t pid = ::fork();
  if (pid < 0) {
    result.error = std::string("fork: ") + std::strerror(errno);
    ::close(pipeFds[0]);
    ::close(pipeFds[1]);
    return result;
  }
  if (pid == 0) {
    ::close(pipeFds[0]);
    childMain(spec, argv.data(), pipeFds[1]);
  }
  // Set the group from the parent too, so that a kill right after fork reaches the child.
  ::setpgid(pid, pid);
  ::close(pipeFds[1]);
  int childErrno = 0;
  ssize_t n = ::read(pipeFds[0], &childErrno, sizeof childErrno);
  ::close(pipeFds[0]);

  int status = 0;
  struct rusage usage {};
  bool reaped = false;
  if (n == static_cast<ssize_t>(sizeof childErrno)) {
    ::wait4(pid, &status, 0, &usage);
    result.error = "cannot run '" + spec.argv[0] + "': " + std::strerror(childErrno);
    result.seconds = since(t0);
    return result;
  }
  result.started = true;

  bool termSent = false;
  double termAt = 0;
  auto sleepFor = std::chrono::microseconds(500);
  while (!reaped) {
    pid_t r = ::wait4(pid, &status, WNOHANG, &usage);
    if (r == pid) {
      reaped = true;
      break;
    }
    if (r < 0 && errno != EINTR) break;
    double t = since(t0);
    bool cancel = spec.cancel && spec.cancel->load();
    if (!termSent && (t >= spec.timeSeconds || cancel)) {
      result.timedOut = !cancel;
      result.cancelled = cancel;
      ::kill(-pid, SIGTERM);
      termSent = true;
      termAt = t;
    } else if (termSent && t - termAt >= spec.graceSeconds) {
      ::kill(-pid, SIGKILL);
    }
    std::this_thread::sleep_for(sleepFor);
    if (sleepFor < std::chrono::milliseconds(10)) sleepFor *= 2;
  }
  result.seconds = since(t0);
  // Whatever the leader did, its group must not outlive the call.
  ::kill(-pid, SIGKILL);
  for (int i = 0; i < 200 && groupAlive(pid); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));

  result.peakMemoryMiB = static_cast<double>(usage.ru_maxrss) / 1024.0;
  if (WIFEXITED(status)) {
    result.exited = true;
    result.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal = WTERMSIG(status);
  }
  return result;
}

std::string fileTail(const std::string& path, std::size_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() <= maxBytes) return s;
  std::string tail = s.substr(s.size() - maxBytes);
  auto nl = tail.find('\n');
  if (nl != std::string::npos && nl + 1 < tail.size()) tail = tail.substr(nl + 1);
  return tail;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

std::string findOnPath(const std::string& program) {
  if (program.empty()) return "";
  if (program.find('/') != std::string::npos)
    return ::access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    std::string dir = p.substr(start, end - start);
    if (dir.empty()) dir = ".";
    std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

}  // namespace corvid::external
