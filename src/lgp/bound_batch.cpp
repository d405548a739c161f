#include "lgp/bound_batch.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "lgp/outcome_pipe.hpp"

namespace corvid::lgp {

void evaluateBoundJobs(const std::vector<std::unique_ptr<BoundWorker>>& workers,
                       const std::vector<BoundJob>& jobs, std::vector<BoundOutcome>& outcomes,
                       bool processes) {
  outcomes.assign(jobs.size(), BoundOutcome{});
  if (jobs.empty()) return;
  if (processes) {
    evaluateInChildProcesses(*workers[0], jobs, outcomes, workers.size());
    return;
  }
  // Job i goes to worker i mod n: which worker solves a job never changes its outcome.
  const std::size_t n = std::min(workers.size(), jobs.size());
  auto stride = [&](std::size_t first) {
    for (std::size_t i = first; i < jobs.size(); i += n) {
      try {
        outcomes[i] = workers[first]->evaluate(jobs[i]);
      } catch (const std::exception& e) {
        outcomes[i].feasible = false;
        outcomes[i].status = std::string("error: ") + e.what();
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n; ++t) threads.emplace_back(stride, t);
  stride(0);
  for (auto& t : threads) t.join();
}

BoundRecord boundRecord(int node, const pathopt::Skeleton& sk, int level, const BoundOutcome& o,
                        double time) {
  BoundRecord r;
  r.node = node;
  r.skeleton = skeletonText(sk);
  r.level = level;
  r.feasible = o.feasible;
  r.cost = o.cost;
  r.eqViolation = o.eqViolation;
  r.ineqViolation = o.ineqViolation;
  r.iterations = o.iterations;
  r.seconds = o.seconds;
  r.time = time;
  r.status = o.status;
  r.traces = o.traces;
  r.attempts = o.attempts;
  return r;
}

void addBoundRecord(SearchResult& result, const BoundRecord& record) {
  const int li = record.level - 1;
  ++result.stats.bounds[li];
  result.stats.boundSeconds[li] += record.seconds;
  if (!record.feasible) ++result.stats.infeasible[li];
  result.records.push_back(record);
}

Solution makeSolution(int node, const std::vector<task::OperatorId>& operators,
                      const pathopt::Skeleton& sk, double symbolicCost, const double boundCost[3],
                      const BoundOutcome& p3, double time) {
  Solution s;
  s.node = node;
  s.time = time;
  s.cost = p3.cost;
  s.symbolicCost = symbolicCost;
  for (int k = 0; k < 3; ++k) s.boundCost[k] = boundCost[k];
  s.operators = operators;
  s.skeleton = sk;
  s.trajectory = p3.trajectory;
  return s;
}

double processCpuSeconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (::getrusage(who, &u) != 0) continue;
    total += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return total;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {

BoundOutcome evaluateSafely(BoundWorker& worker, const BoundJob& job) {
  try {
    return worker.evaluate(job);
  } catch (const std::exception& e) {
    BoundOutcome o;
    o.status = std::string("error: ") + e.what();
    return o;
  }
}

/// `limit` (0 = none) clipped to the time left before `deadline` (0 = none); at least 1 ms,
/// as 0 would mean no limit.
double clipToDeadline(double limit, double deadline) {
  if (deadline <= 0) return limit;
  const double left = std::max(1e-3, deadline - steadySeconds());
  return limit > 0 ? std::min(limit, left) : left;
}

}  // namespace

const char* const kNotStartedStatus = "not started: the search's time limit came first";

void runPoolTask(BoundWorker& worker, const PoolTask& task,
                 const std::function<void(int, const BoundOutcome&)>& emit) {
  BoundJob first;
  first.skeleton = &task.skeleton;
  first.level = task.level;
  first.seed = task.seed;
  first.previous = task.previous.get();
  first.timeLimit = clipToDeadline(task.timeLimit, task.deadline);
  first.effort = task.effort;
  const BoundOutcome o = evaluateSafely(worker, first);
  emit(0, o);
  if (!task.chained || !o.feasible) return;
  if (task.deadline > 0 && steadySeconds() >= task.deadline) {
    BoundOutcome late;
    late.status = kNotStartedStatus;
    emit(1, late);
    return;
  }
  BoundJob next;
  next.skeleton = &task.skeleton;
  next.level = task.chainedLevel;
  next.seed = task.chainedSeed;
  next.previous = &o;
  next.timeLimit = clipToDeadline(task.chainedTimeLimit, task.deadline);
  emit(1, evaluateSafely(worker, next));
}

/// Threads: one std::thread per running task, each with a worker of its own; outcomes go
/// through a queue under a mutex. Processes: ChildProcesses, with worker 0 in every child.
struct BoundPool::Impl {
  const std::vector<std::unique_ptr<BoundWorker>>& workers;
  bool processes;
  ChildProcesses children;
  std::map<int, int> stagesLeft;  ///< ticket -> outcomes still owed (processes)

  std::mutex mutex;
  std::condition_variable ready;
  std::deque<std::pair<Event, bool>> events;  ///< with "the task's last outcome"
  std::vector<int> freeWorkers;
  struct Running {
    std::thread thread;
    int worker = 0;
    bool done = false;
  };
  std::map<int, Running> threads;  ///< by ticket
  std::size_t unfinished = 0;      ///< tasks whose last outcome the caller has not received

  Impl(const std::vector<std::unique_ptr<BoundWorker>>& w, bool p) : workers(w), processes(p) {
    for (int i = static_cast<int>(w.size()); i-- > 0;) freeWorkers.push_back(i);
  }

  void joinFinished() {
    std::vector<int> doneTickets;
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (auto& kv : threads)
        if (kv.second.done) doneTickets.push_back(kv.first);
    }
    for (int t : doneTickets) {
      auto it = threads.find(t);
      it->second.thread.join();
      std::lock_guard<std::mutex> lock(mutex);
      freeWorkers.push_back(it->second.worker);
      threads.erase(it);
    }
  }
};

BoundPool::BoundPool(const std::vector<std::unique_ptr<BoundWorker>>& workers, bool processes)
    : impl_(std::make_unique<Impl>(workers, processes)) {}

BoundPool::~BoundPool() { stop(); }

std::size_t BoundPool::slots() const { return impl_->workers.size(); }

std::size_t BoundPool::busy() const { return impl_->unfinished; }

void BoundPool::start(int ticket, PoolTask task) {
  Impl& m = *impl_;
  ++m.unfinished;
  if (m.processes) {
    m.stagesLeft[ticket] = task.chained ? 2 : 1;
    auto shared = std::make_shared<PoolTask>(std::move(task));
    BoundWorker& worker = *m.workers[0];
    m.children.start(ticket, shared->chained ? 2 : 1,
                     [shared, &worker](const std::function<void(int, const BoundOutcome&)>& emit) {
                       runPoolTask(worker, *shared, emit);
                     });
    return;
  }
  m.joinFinished();
  std::lock_guard<std::mutex> lock(m.mutex);
  const int w = m.freeWorkers.back();
  m.freeWorkers.pop_back();
  Impl::Running& r = m.threads[ticket];
  r.worker = w;
  r.thread = std::thread([&m, ticket, w, t = std::move(task)] {
    runPoolTask(*m.workers[static_cast<std::size_t>(w)], t, [&](int stage, const BoundOutcome& o) {
      const bool last = stage == 1 || !t.chained || !o.feasible;
      std::lock_guard<std::mutex> lock(m.mutex);
      m.events.push_back({Event{ticket, stage, o, steadySeconds()}, last});
      if (last) m.threads[ticket].done = true;
      m.ready.notify_all();
    });
  });
}

std::vector<BoundPool::Event> BoundPool::wait(double timeout) {
  Impl& m = *impl_;
  std::vector<Event> out;
  if (m.processes) {
    for (auto& msg : m.children.poll(m.unfinished == 0 ? 0 : timeout)) {
      const double now = steadySeconds();
      auto it = m.stagesLeft.find(msg.ticket);
      if (it == m.stagesLeft.end()) continue;
      // A first outcome that is infeasible ends a chained task: nothing more is owed.
      const bool last = --it->second == 0 || (msg.stage == 0 && !msg.outcome.feasible);
      if (last) {
        m.stagesLeft.erase(it);
        --m.unfinished;
      }
      out.push_back({msg.ticket, msg.stage, std::move(msg.outcome), now});
    }
    return out;
  }
  {
    std::unique_lock<std::mutex> lock(m.mutex);
    auto have = [&] { return !m.events.empty() || m.unfinished == 0; };
    if (timeout < 0)
      m.ready.wait(lock, have);
    else
      m.ready.wait_for(lock, std::chrono::duration<double>(timeout), have);
    while (!m.events.empty()) {
      if (m.events.front().second) --m.unfinished;
      out.push_back(std::move(m.events.front().first));
      m.events.pop_front();
    }
  }
  m.joinFinished();
  return out;
}

double BoundPool::runningCpuSeconds() const {
  return impl_->processes ? impl_->children.runningCpuSeconds() : 0.0;
}

void BoundPool::stop() {
  Impl& m = *impl_;
  m.children.killAll();
  m.stagesLeft.clear();
  for (auto& kv : m.threads)
    if (kv.second.thread.joinable()) kv.second.thread.join();
  m.threads.clear();
  m.events.clear();
  m.freeWorkers.clear();
  for (int i = static_cast<int>(m.workers.size()); i-- > 0;) m.freeWorkers.push_back(i);
  m.unfinished = 0;
}

std::uint64_t mixSeed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t skeletonSeed(std::uint64_t seed, const std::vector<task::OperatorId>& ops,
                           int levelIndex) {
  std::uint64_t h = mixSeed(seed + 0x5eed);
  for (auto op : ops) h = mixSeed(h ^ static_cast<std::uint64_t>(op + 1));
  return mixSeed(h ^ static_cast<std::uint64_t>(levelIndex + 1));
}

}  // namespace corvid::lgp
