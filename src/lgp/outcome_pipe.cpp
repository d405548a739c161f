#include "lgp/outcome_pipe.hpp"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

namespace corvid::lgp {

using nlohmann::json;

std::string outcomeToText(const BoundOutcome& o) {
  json j = {{"feasible", o.feasible},   {"cost", o.cost},
            {"eq", o.eqViolation},      {"ineq", o.ineqViolation},
            {"iterations", o.iterations}, {"seconds", o.seconds},
            {"status", o.status}};
  if (o.trajectory) j["trajectory"] = trajectoryToJson(*o.trajectory);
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
  if (j.contains("trajectory"))
    o.trajectory = std::make_shared<Trajectory>(
        parseTrajectory(j.at("trajectory").get<std::string>(), "child process"));
  return o;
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

}  // namespace corvid::lgp
