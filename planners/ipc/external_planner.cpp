#include "planners/ipc/external_planner.hpp"

#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "planners/ipc/plan_file.hpp"
#include "planners/ipc/plan_matching.hpp"
#include "planners/ipc/process_runner.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "translators/validate/validator.hpp"

#ifndef CORVID_SOURCE_DIR
#define CORVID_SOURCE_DIR "."
#endif

namespace corvid::external {
namespace fs = std::filesystem;
using planners::PlanResult;
using planners::PlanStatus;

namespace {

std::string fastDownwardProgram() {
  for (const char* p : {"fast-downward.py", "fast-downward", "downward"})
    if (!findOnPath(p).empty()) return p;
  return "";
}

std::string stripsWrapper() {
  if (const char* env = std::getenv("CORVID_STRIPS_PLANNER"); env && *env) return env;
  std::string onPath = findOnPath("corvid-strips");
  if (!onPath.empty()) return onPath;
  return std::string(CORVID_SOURCE_DIR) + "/scripts/strips-planner/strips-planner.js";
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  std::size_t pos = 0;
  while ((pos = s.find(from, pos)) != std::string::npos) {
    s.replace(pos, from.size(), to);
    pos += to.size();
  }
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t\n");
  if (a == std::string::npos) return "";
  std::size_t b = s.find_last_not_of(" \t\n");
  return s.substr(a, b - a + 1);
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string signalName(int sig) {
  const char* d = ::strsignal(sig);
  return "signal " + std::to_string(sig) + (d ? std::string(" (") + d + ")" : "");
}

bool mentionsMemory(const std::string& text) {
  std::string t = lower(text);
  for (const char* k : {"bad_alloc", "memoryerror", "out of memory", "cannot allocate memory",
                        "heap out of memory", "memory limit", "allocation failed"})
    if (t.find(k) != std::string::npos) return true;
  return false;
}

/// Plan files in the work folder, in the order they were found by anytime planners.
std::vector<fs::path> planFiles(const fs::path& dir) {
  std::vector<std::pair<std::pair<int, long>, fs::path>> found;
  const std::vector<std::string> bases = {"plan", "sas_plan"};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    std::string n = entry.path().filename().string();
    for (int b = 0; b < static_cast<int>(bases.size()); ++b) {
      const std::string& base = bases[b];
      if (n == base) {
        found.push_back({{b, 0}, entry.path()});
      } else if (n.size() > base.size() + 1 && n.compare(0, base.size() + 1, base + ".") == 0) {
        std::string num = n.substr(base.size() + 1);
        if (std::all_of(num.begin(), num.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
            num.size() < 9)
          found.push_back({{b, std::stol(num)}, entry.path()});
      }
    }
    if (n == "problem.pddl.soln" || n == "problem.soln") found.push_back({{2, 0}, entry.path()});
  }
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<fs::path> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string base = (fs::temp_directory_path() / "corvid-external-XXXXXX").string();
    std::vector<char> buf(base.begin(), base.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw std::runtime_error("cannot create a temporary folder");
    path = buf.data();
  }
  ~TempDir() {
    if (std::getenv("CORVID_KEEP_EXTERNAL_DIRS")) return;
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string wholeSeconds(double s) {
  if (!std::isfinite(s)) return "1000000";
  return std::to_string(std::max(1LL, static_cast<long long>(std::floor(s))));
}

std::string wholeMiB(double m) {
  if (!std::isfinite(m)) return "1000000";
  return std::to_string(std::max(1LL, static_cast<long long>(std::floor(m))));
}

}  // namespace

std::vector<std::string> presetNames() {
  return {"fd-ALIAS", "fd-astar-lmcut", "fd-astar-blind", "fd-gbfs-ff", "pyperplan",
          "pyperplan-gbf-hff", "pyperplan-astar-lmcut", "strips"};
}

std::optional<ExternalConfig> presetConfig(const std::string& name) {
  ExternalConfig c;
  c.name = name;
  if (name.rfind("fd-", 0) == 0 && name.size() > 3) {
    std::string prog = fastDownwardProgram();
    if (prog.empty()) prog = "fast-downward.py";
    std::string head = prog + " --overall-time-limit {time}s --overall-memory-limit {memory}M "
                              "--plan-file {plan} ";
    std::string what = name.substr(3);
    c.exits = ExitConvention::kFastDownward;
    if (what == "astar-lmcut") {
      c.commandTemplate = head + "{domain} {problem} --search 'astar(lmcut())'";
      c.optimal = true;
    } else if (what == "astar-blind") {
      c.commandTemplate = head + "{domain} {problem} --search 'astar(blind())'";
      c.optimal = true;
    } else if (what == "gbfs-ff") {
      c.commandTemplate =
          head + "{domain} {problem} --evaluator 'h=ff()' --search 'lazy_greedy([h],preferred=[h])'";
    } else {
      c.commandTemplate = prog + " --alias " + shellQuote(what) +
                          " --overall-time-limit {time}s --overall-memory-limit {memory}M "
                          "--plan-file {plan} {domain} {problem}";
      c.optimal = what.rfind("seq-opt-", 0) == 0;
    }
    return c;
  }
  if (name == "pyperplan" || name == "pyperplan-gbf-hff" || name == "pyperplan-astar-lmcut") {
    std::string opts = name == "pyperplan"           ? ""
                       : name == "pyperplan-gbf-hff" ? "-s gbf -H hff "
                                                     : "-s astar -H lmcut ";
    c.commandTemplate = "pyperplan " + opts + "{domain} {problem}";
    c.exits = ExitConvention::kGeneric;
    c.compat = true;
    c.optimal = name != "pyperplan-gbf-hff";
    return c;
  }
  if (name == "strips") {
    c.commandTemplate = "node " + shellQuote(stripsWrapper()) + " {domain} {problem} {plan}";
    c.exits = ExitConvention::kCorvid;
    c.compat = true;
    c.stripsProfile = true;
    c.optimal = true;
    return c;
  }
  return std::nullopt;
}

ExternalConfig parseExternalSpec(const std::string& specIn) {
  std::string spec = trim(specIn);
  bool compat = false, strips = false;
  if (spec.rfind("compat:", 0) == 0) {
    compat = true;
    spec = trim(spec.substr(7));
  } else if (spec.rfind("strips-compat:", 0) == 0) {
    compat = strips = true;
    spec = trim(spec.substr(14));
  }
  if (spec.empty())
    throw UsageError("empty external planner: use external:PRESET or 'external:COMMAND {domain} "
                     "{problem} {plan}'");
  auto isTemplate = spec.find_first_of(" \t{") != std::string::npos;
  if (!isTemplate) {
    if (auto preset = presetConfig(spec)) {
      std::string prog = preset->commandTemplate.substr(0, preset->commandTemplate.find(' '));
      if (findOnPath(prog).empty())
        throw UsageError("external planner '" + spec + "' needs '" + prog +
                         "' on PATH (see docs/external.md)");
      if (compat) preset->compat = true;
      if (strips) preset->stripsProfile = true;
      return *preset;
    }
    if (findOnPath(spec).empty()) {
      std::string names;
      for (const auto& n : presetNames()) names += " " + n;
      throw UsageError("external planner '" + spec +
                       "' is neither a preset (" + trim(names) + ") nor a program on PATH");
    }
    ExternalConfig c;
    c.name = spec;
    c.commandTemplate = shellQuote(spec) + " {domain} {problem}";
    c.exits = ExitConvention::kGeneric;
    c.compat = compat;
    c.stripsProfile = strips;
    return c;
  }
  ExternalConfig c;
  c.name = specIn;
  c.commandTemplate = spec;
  if (spec.find("{domain}") == std::string::npos && spec.find("{problem}") == std::string::npos)
    c.commandTemplate += " {domain} {problem}";
  c.exits = ExitConvention::kCorvid;
  c.compat = compat;
  c.stripsProfile = strips;
  return c;
}

ExternalPlanner::ExternalPlanner(ExternalConfig config) : config_(std::move(config)) {}

PlanResult ExternalPlanner::solve(const planners::PlanningInput& input,
                                  const planners::Limits& limits) {
  PlanResult r;
  r.settings = {{"planner", name()}, {"command", config_.commandTemplate}};
  if (input.domainFile.empty() || input.problemFile.empty()) {
    r.status = PlanStatus::kError;
    r.message = "external planners need the PDDL domain and problem files";
    return r;
  }
  try {
    pddl::Domain d = pddl::parseDomainFile(input.domainFile);
    pddl::Problem p = pddl::parseProblemFile(input.problemFile, d);
    exporter::ExportOptions eo;
    eo.compat = config_.compat;
    eo.stripsProfile = config_.stripsProfile;
    exporter::ExportedTask exported = exporter::exportTask(d, p, eo);
    if (input.task) return solveExported(exported, *input.task, limits, &d, &p);
    task::GroundTask t = translators::groundTask(d, p);
    return solveExported(exported, t, limits, &d, &p);
  } catch (const InputError& e) {
    r.status = PlanStatus::kError;
    r.message = e.what();
    return r;
  }
}

PlanResult ExternalPlanner::solveExported(const exporter::ExportedTask& exported,
                                          const task::GroundTask& task,
                                          const planners::Limits& limits,
                                          const pddl::Domain* domain,
                                          const pddl::Problem* problem) {
  PlanResult r;
  r.settings = {{"planner", name()},
                {"command", config_.commandTemplate},
                {"compat", config_.stripsProfile ? "strips" : (config_.compat ? "yes" : "no")}};
  TempDir dir;
  const fs::path domainPath = dir.path / "domain.pddl";
  const fs::path problemPath = dir.path / "problem.pddl";
  const fs::path planPath = dir.path / "plan";
  {
    std::ofstream(domainPath) << exported.domainText;
    std::ofstream(problemPath) << exported.problemText;
  }
  std::string cmd = config_.commandTemplate;
  cmd = replaceAll(cmd, "{domain}", shellQuote(domainPath.string()));
  cmd = replaceAll(cmd, "{problem}", shellQuote(problemPath.string()));
  cmd = replaceAll(cmd, "{plan}", shellQuote(planPath.string()));
  cmd = replaceAll(cmd, "{time}", wholeSeconds(limits.timeSeconds));
  cmd = replaceAll(cmd, "{memory}", wholeMiB(limits.memoryMiB));

  ProcessSpec ps;
  ps.argv = {"/bin/sh", "-c", cmd};
  ps.workDir = dir.path.string();
  ps.stdoutFile = (dir.path / "stdout.txt").string();
  ps.stderrFile = (dir.path / "stderr.txt").string();
  ps.timeSeconds = limits.timeSeconds;
  ps.memoryMiB = limits.memoryMiB;
  ps.graceSeconds = config_.graceSeconds;
  ps.cancel = limits.cancel;
  ProcessOutcome out = runProcess(ps);
  r.stats.seconds = out.seconds;
  r.stats.peakMemoryMiB = out.peakMemoryMiB;
  std::string errTail = trim(fileTail(ps.stderrFile, 1500));
  std::string outTail = trim(fileTail(ps.stdoutFile, 600));
  auto withOutput = [&](std::string msg) {
    if (!errTail.empty()) msg += "; planner stderr: " + errTail;
    else if (!outTail.empty()) msg += "; planner stdout: " + outTail;
    return msg;
  };
  if (!out.started) {
    r.status = PlanStatus::kError;
    r.message = out.error;
    return r;
  }
  r.settings.push_back({"exit", out.exited ? std::to_string(out.exitCode) : signalName(out.signal)});

  // Plans first: an anytime planner stopped at the limit still has its plans.
  std::string planProblem;
  for (const auto& file : planFiles(dir.path)) {
    PlanText text;
    try {
      std::ifstream in(file);
      std::stringstream ss;
      ss << in.rdbuf();
      text = parsePlanText(ss.str(), file.filename().string());
    } catch (const InputError& e) {
      if (planProblem.empty()) planProblem = std::string("malformed plan file ") + e.what();
      continue;
    }
    std::vector<PlanStepText> mapped;
    for (const auto& s : text.steps) {
      PlanStepText m;
      m.line = s.line;
      if (exported.mapStepBack(s.name, s.args, &m.name, &m.args)) mapped.push_back(m);
    }
    if (domain && problem) {
      std::vector<validate::PlanStep> steps;
      for (const auto& m : mapped) {
        validate::PlanStep s;
        s.action = m.name;
        s.args = m.args;
        s.where = SourceLocation{file.filename().string(), m.line, 0};
        steps.push_back(std::move(s));
      }
      validate::ValidationResult v = validate::validatePlan(*domain, *problem, steps);
      if (!v.valid) {
        if (planProblem.empty())
          planProblem = "invalid plan in " + file.filename().string() + ": " + v.message;
        continue;
      }
    }
    MatchedPlan match = matchPlan(task, mapped);
    if (!match.valid) {
      if (planProblem.empty())
        planProblem = "invalid plan in " + file.filename().string() + ": " + match.error;
      continue;
    }
    planners::Plan plan;
    plan.steps = match.steps;
    plan.cost = match.cost;
    plan.foundAfterSeconds = out.seconds;
    if (r.plans.empty() || plan.cost < r.plans.back().cost) r.plans.push_back(std::move(plan));
  }
  if (!r.plans.empty()) {
    r.status = PlanStatus::kSolved;
    if (!planProblem.empty()) r.message = planProblem;
    return r;
  }
  if (!planProblem.empty()) {
    r.status = PlanStatus::kError;
    r.message = withOutput(planProblem);
    return r;
  }
  if (out.timedOut || out.cancelled) {
    r.status = PlanStatus::kTimeout;
    std::ostringstream m;
    m << (out.cancelled ? "cancelled" : "time limit") << " after " << out.seconds
      << " s, planner stopped without a plan";
    r.message = withOutput(m.str());
    return r;
  }
  // The command runs under /bin/sh, which reports a child killed by signal N as 128 + N.
  if (out.exited && out.exitCode > 128 && out.exitCode < 128 + 32) {
    out.exited = false;
    out.signal = out.exitCode - 128;
  }
  const bool memoryLimited = std::isfinite(limits.memoryMiB);
  const bool memoryHint = mentionsMemory(errTail) || mentionsMemory(outTail);
  if (!out.exited) {
    if (out.signal == SIGXCPU) {
      r.status = PlanStatus::kTimeout;
      r.message = withOutput("the planner hit its CPU time limit (" + signalName(out.signal) + ")");
    } else if (memoryLimited && (memoryHint || out.signal == SIGKILL ||
                                 out.signal == SIGABRT || out.signal == SIGSEGV)) {
      r.status = PlanStatus::kOutOfMemory;
      r.message = withOutput("the planner died of " + signalName(out.signal) +
                             " under the memory limit of " + wholeMiB(limits.memoryMiB) + " MiB");
    } else {
      r.status = PlanStatus::kError;
      r.message = withOutput("the planner crashed: " + signalName(out.signal) + ", no plan");
    }
    return r;
  }
  const int code = out.exitCode;
  auto exitStatus = [&]() -> std::optional<PlanStatus> {
    switch (config_.exits) {
      case ExitConvention::kCorvid:
        if (code == 10) return PlanStatus::kUnsolvable;
        if (code == 11) return PlanStatus::kIncomplete;
        if (code == 12) return PlanStatus::kTimeout;
        if (code == 13) return PlanStatus::kOutOfMemory;
        return std::nullopt;
      case ExitConvention::kFastDownward:
        if (code == 10 || code == 11) return PlanStatus::kUnsolvable;
        if (code == 12) return PlanStatus::kIncomplete;
        if (code == 20 || code == 22) return PlanStatus::kOutOfMemory;
        if (code == 21 || code == 23 || code == 24) return PlanStatus::kTimeout;
        return std::nullopt;
      case ExitConvention::kGeneric: return std::nullopt;
    }
    return std::nullopt;
  }();
  if (exitStatus) {
    r.status = *exitStatus;
    r.message = withOutput(std::string("the planner reports ") + planners::planStatusName(*exitStatus) +
                           " (exit code " + std::to_string(code) + ")");
    return r;
  }
  if (memoryLimited && memoryHint) {
    r.status = PlanStatus::kOutOfMemory;
    r.message = withOutput("the planner ran out of memory (exit code " + std::to_string(code) +
                           ", limit " + wholeMiB(limits.memoryMiB) + " MiB)");
    return r;
  }
  r.status = PlanStatus::kError;
  r.message = withOutput(code == 0 ? std::string("the planner exited normally but wrote no plan")
                                   : "the planner failed with exit code " + std::to_string(code) +
                                         " and wrote no plan");
  return r;
}

void registerExternalPlanners() {
  planners::registerPlannerFactory("external:", [](const std::string& rest, unsigned) {
    return std::unique_ptr<planners::TaskPlanner>(new ExternalPlanner(parseExternalSpec(rest)));
  });
}

}  // namespace corvid::external
