#include "lgp/outcome_pipe.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace corvid::lgp {

using nlohmann::json;

json tracesToJson(const std::vector<SolveTrace>& traces) {
  json a = json::array();
  for (const auto& t : traces) a.push_back({{"violation", t.violation}, {"objective", t.objective}});
  return a;
}

std::vector<SolveTrace> tracesFromJson(const json& a) {
  std::vector<SolveTrace> traces;
  for (const auto& t : a) {
    SolveTrace s;
    s.violation = t.at("violation").get<std::vector<double>>();
    s.objective = t.at("objective").get<std::vector<double>>();
    traces.push_back(std::move(s));
  }
  return traces;
}

std::string outcomeToText(const BoundOutcome& o) {
  json j = {{"feasible", o.feasible},   {"cost", o.cost},
            {"eq", o.eqViolation},      {"ineq", o.ineqViolation},
            {"iterations", o.iterations}, {"seconds", o.seconds},
            {"status", o.status}, {"moreStarts", o.moreStarts}};
  if (o.trajectory) j["trajectory"] = trajectoryToJson(*o.trajectory);
  if (!o.traces.empty()) j["traces"] = tracesToJson(o.traces);
  if (!o.attempts.empty()) j["attempts"] = o.attempts;
  return j.dump();
}

BoundOutcome outcomeFromText(const std::string& text) {
  json j = json::parse(text);
  BoundOutcome o;
  o.feasible = j.at("feasible").get<bool>();
  o.cost = j.at("cost").get<double>();
  o.eqViolation = j.at("eq").get<double>();
  o.ineqViolation = j.at("ineq").get<double>();
  o.iterations = j.at("iterations").get<int>();
  o.seconds = j.at("seconds").get<double>();
  o.status = j.at("status").get<std::string>();
  o.moreStarts = j.value("moreStarts", false);
  if (j.contains("traces")) o.traces = tracesFromJson(j.at("traces"));
  if (j.contains("attempts")) o.attempts = j.at("attempts").get<std::vector<std::string>>();
  if (j.contains("trajectory"))
    o.trajectory = std::make_shared<Trajectory>(
        parseTrajectory(j.at("trajectory").get<std::string>(), "child process"));
  return o;
}

std::string frameText(const std::string& payload) {
  return std::to_string(payload.size()) + "\n" + payload;
}

void takeFrames(std::string& buffer, std::vector<std::string>& payloads) {
  std::size_t at = 0;
  for (;;) {
    const std::size_t eol = buffer.find('\n', at);
    if (eol == std::string::npos) break;
    std::size_t length = 0;
    if (eol == at) throw std::runtime_error("empty frame header");
    for (std::size_t i = at; i < eol; ++i) {
      if (buffer[i] < '0' || buffer[i] > '9') throw std::runtime_error("bad frame header");
      length = length * 10 + static_cast<std::size_t>(buffer[i] - '0');
    }
    if (buffer.size() - (eol + 1) < length) break;
    payloads.push_back(buffer.substr(eol + 1, length));
    at = eol + 1 + length;
  }
  buffer.erase(0, at);
}

namespace {

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t job = 0;
  std::string text;
};

void writeAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

BoundOutcome failed(const std::string& why) {
  BoundOutcome o;
  o.status = "error: " + why;
  return o;
}

}  // namespace

void evaluateInChildProcesses(BoundWorker& worker, const std::vector<BoundJob>& jobs,
                              std::vector<BoundOutcome>& outcomes, std::size_t parallel) {
  outcomes.assign(jobs.size(), BoundOutcome{});
  std::vector<Child> running;
  std::size_t next = 0;
  auto reap = [&](Child& c) {
    const std::string& text = c.text;
    ::close(c.fd);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
      outcomes[c.job] = failed("bound solve process ended abnormally (status " +
                               std::to_string(status) + ")");
      return;
    }
    try {
      outcomes[c.job] = outcomeFromText(text);
    } catch (const std::exception& e) {
      outcomes[c.job] = failed(std::string("unreadable outcome: ") + e.what());
    }
  };
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && running.size() < std::max<std::size_t>(1, parallel)) {
      int fds[2];
      if (::pipe(fds) != 0) {
        outcomes[next] = failed(std::string("pipe: ") + std::strerror(errno));
        ++next;
        continue;
      }
      pid_t pid = ::fork();
      if (pid == 0) {
        ::close(fds[0]);
        BoundOutcome o;
        try {
          o = worker.evaluate(jobs[next]);
        } catch (const std::exception& e) {
          o = failed(e.what());
        }
        writeAll(fds[1], outcomeToText(o));
        ::close(fds[1]);
        ::_exit(0);
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        outcomes[next] = failed(std::string("fork: ") + std::strerror(errno));
        ++next;
        continue;
      }
      running.push_back({pid, fds[0], next, std::string()});
      ++next;
    }
    // Read whatever any child has written; a child is reaped at end of file, so a slot
    // frees as soon as its job is done, in whatever order the jobs finish.
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const auto& c : running) fds.push_back({c.fd, POLLIN, 0});
    if (::poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) break;
    for (std::size_t i = running.size(); i-- > 0;) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[65536];
      ssize_t n = ::read(running[i].fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        running[i].text.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      reap(running[i]);
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

struct ChildProcesses::Child {
  pid_t pid = -1;
  int fd = -1;
  int ticket = 0;
  int stages = 1;
  int received = 0;
  bool chainExpected = true;  ///< stage 1 is owed only after a feasible stage 0
  std::string buffer;
};

ChildProcesses::ChildProcesses() = default;

ChildProcesses::~ChildProcesses() { killAll(); }

std::size_t ChildProcesses::running() const { return children_.size(); }

void ChildProcesses::start(int ticket, int stages, Body body) {
  int fds[2];
  if (::pipe(fds) != 0) {
    pending_.push_back({ticket, 0, failed(std::string("pipe: ") + std::strerror(errno))});
    return;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    for (const auto& c : children_) ::close(c->fd);
    const int out = fds[1];
    try {
      body([out](int stage, const BoundOutcome& o) {
        (void)stage;
        writeAll(out, frameText(outcomeToText(o)));
      });
    } catch (const std::exception& e) {
      writeAll(out, frameText(outcomeToText(failed(e.what()))));
    }
    ::close(out);
    ::_exit(0);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    pending_.push_back({ticket, 0, failed(std::string("fork: ") + std::strerror(errno))});
    return;
  }
  auto c = std::make_unique<Child>();
  c->pid = pid;
  c->fd = fds[0];
  c->ticket = ticket;
  c->stages = std::max(1, std::min(2, stages));
  children_.push_back(std::move(c));
}

std::vector<ChildProcesses::Message> ChildProcesses::poll(double timeout) {
  std::vector<Message> out;
  out.swap(pending_);
  if (children_.empty() || !out.empty()) timeout = 0;
  std::vector<pollfd> fds;
  for (const auto& c : children_) fds.push_back({c->fd, POLLIN, 0});
  if (fds.empty()) return out;
  const int ms = timeout < 0 ? -1 : static_cast<int>(std::ceil(timeout * 1e3));
  if (::poll(fds.data(), fds.size(), ms) < 0) return out;
  for (std::size_t i = children_.size(); i-- > 0;) {
    if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    Child& c = *children_[i];
    char buf[65536];
    const ssize_t n = ::read(c.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    bool ended = n <= 0;
    if (n > 0) {
      c.buffer.append(buf, static_cast<std::size_t>(n));
      std::vector<std::string> payloads;
      try {
        takeFrames(c.buffer, payloads);
      } catch (const std::exception& e) {
        out.push_back({c.ticket, c.received, failed(std::string("unreadable outcome: ") + e.what())});
        c.received = c.stages;
        ended = true;
      }
      for (const auto& p : payloads) {
        if (c.received >= c.stages) break;
        Message m{c.ticket, c.received, BoundOutcome{}};
        try {
          m.outcome = outcomeFromText(p);
        } catch (const std::exception& e) {
          m.outcome = failed(std::string("unreadable outcome: ") + e.what());
        }
        if (c.received == 0 && !m.outcome.feasible) c.chainExpected = false;
        ++c.received;
        out.push_back(std::move(m));
      }
    }
    // Reaped as soon as it has sent what it owes, so that its CPU time counts at once.
    const int owed = c.chainExpected ? c.stages : 1;
    if (!ended && c.received < owed) continue;
    if (n <= 0 || !ended) {
      ::close(c.fd);
      int status = 0;
      ::waitpid(c.pid, &status, 0);
      for (int s = c.received; s < owed; ++s)
        out.push_back({c.ticket, s,
                       failed("bound solve process ended abnormally (status " +
                              std::to_string(status) + ")")});
    } else {
      ::kill(c.pid, SIGKILL);
      ::close(c.fd);
      ::waitpid(c.pid, nullptr, 0);
    }
    children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return out;
}

double ChildProcesses::runningCpuSeconds() const {
  static const double ticks = static_cast<double>(::sysconf(_SC_CLK_TCK));
  double total = 0;
  for (const auto& c : children_) {
    std::ifstream in("/proc/" + std::to_string(c->pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // Fields after the command name (which may hold spaces, so start after its ')'):
    // state is field 3, utime and stime are fields 14 and 15.
    const std::size_t close = text.rfind(')');
    if (close == std::string::npos || ticks <= 0) continue;
    std::istringstream fields(text.substr(close + 1));
    std::string skip;
    for (int f = 3; f < 14 && fields >> skip; ++f) {
    }
    double utime = 0, stime = 0;
    if (fields >> utime >> stime) total += (utime + stime) / ticks;
  }
  return total;
}

void ChildProcesses::killAll() {
  for (const auto& c : children_) ::kill(c->pid, SIGKILL);
  for (const auto& c : children_) {
    ::close(c->fd);
    ::waitpid(c->pid, nullptr, 0);
  }
  children_.clear();
  pending_.clear();
}

}  // namespace corvid::lgp
