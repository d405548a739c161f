#include "planners/task_planner.hpp"

#include <cstdio>
#include <map>
#include <mutex>
#include <unistd.h>

#include "common/args.hpp"
#include "planners/builtin_planner.hpp"
#include "planners/planner_catalogue.hpp"

namespace corvid::planners {

const char* planStatusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kUnsolvable: return "unsolvable";
    case PlanStatus::kIncomplete: return "incomplete";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kOutOfMemory: return "out-of-memory";
    case PlanStatus::kError: return "error";
  }
  return "unknown";
}

namespace {

double residentMiB() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long size = 0, resident = 0;
  int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  if (n != 2) return 0;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace

Termination::Termination(const Limits& limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()) {}

double Termination::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Termination::reached(long long expansions) {
  if (limits_.maxExpansions >= 0 && expansions >= limits_.maxExpansions) {
    why_ = PlanStatus::kTimeout;
    return true;
  }
  // The clock costs ~20 ns and /proc/self/statm a few microseconds: poll them every 16th
  // and 1024th call respectively, which is still far finer than any sensible limit.
  ++polls_;
  if (limits_.cancel && (polls_ & 15u) == 0 && limits_.cancel->load(std::memory_order_relaxed)) {
    why_ = PlanStatus::kTimeout;
    return true;
  }
  if ((polls_ & 15u) == 0 && limits_.timeSeconds < std::numeric_limits<double>::infinity() &&
      elapsedSeconds() >= limits_.timeSeconds) {
    why_ = PlanStatus::kTimeout;
    return true;
  }
  if ((polls_ & 1023u) == 0 && limits_.memoryMiB < std::numeric_limits<double>::infinity() &&
      residentMiB() >= limits_.memoryMiB) {
    why_ = PlanStatus::kOutOfMemory;
    return true;
  }
  return false;
}

namespace {

std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::map<std::string, PlannerFactory>& factories() {
  static std::map<std::string, PlannerFactory> f;
  return f;
}

}  // namespace

void registerPlannerFactory(const std::string& prefix, PlannerFactory factory) {
  std::lock_guard<std::mutex> lock(registryMutex());
  factories()[prefix] = std::move(factory);
}

std::unique_ptr<TaskPlanner> makePlanner(const std::string& spec, unsigned seed) {
  PlannerFactory chosen;
  std::string rest;
  {
    std::lock_guard<std::mutex> lock(registryMutex());
    for (const auto& [prefix, factory] : factories())
      if (spec.compare(0, prefix.size(), prefix) == 0) {
        chosen = factory;
        rest = spec.substr(prefix.size());
      }
  }
  // Called outside the lock: a factory may itself build planners.
  if (chosen) return chosen(rest, seed);
  return std::make_unique<BuiltinPlanner>(parseSearchSpec(spec), seed);
}

}  // namespace corvid::planners
