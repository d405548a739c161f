// Round trip of the export: parsing and grounding the exported PDDL gives the same grounded
// task as the original (exactly for the plain export; the same transitions on every explored
// state for the compat export, whose compiled facts and copies of actions map back).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "common/diagnostics.hpp"
#include "task_equivalence.hpp"
#include "translators/export/exporter.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"

namespace fs = std::filesystem;
using corvid::exporter::ExportedTask;
using corvid::exporter::ExportOptions;

namespace {

struct TaskFiles {
  std::string name, domain, problem;
};
void PrintTo(const TaskFiles& t, std::ostream* os) { *os << t.problem; }

std::vector<TaskFiles> sampleTasks() {
  std::vector<TaskFiles> out;
  fs::path root = fs::path(CORVID_SHARED_DIR) / "pddl" / "ipc-sample";
  if (!fs::exists(root)) return out;
  std::vector<fs::path> dirs;
  for (const auto& d : fs::directory_iterator(root))
    if (d.is_directory()) dirs.push_back(d.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) {
    std::vector<fs::path> probs;
    for (const auto& f : fs::directory_iterator(d))
      if (f.path().extension() == ".pddl" && f.path().filename() != "domain.pddl")
        probs.push_back(f.path());
    std::sort(probs.begin(), probs.end());
    for (const auto& p : probs) {
      std::string n = d.filename().string() + "_" + p.stem().string();
      std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
      out.push_back({n, (d / "domain.pddl").string(), p.string()});
    }
  }
  return out;
}

std::vector<TaskFiles> physicalTasks() {
  std::vector<TaskFiles> out;
  fs::path domain = fs::path(CORVID_SOURCE_DIR) / "domains" / "physical.pddl";
  fs::path root = fs::path(CORVID_SOURCE_DIR) / "problems" / "rss18";
  if (!fs::exists(domain) || !fs::exists(root)) return out;
  for (const auto& d : fs::directory_iterator(root))
    if (fs::exists(d.path() / "problem.pddl"))
      out.push_back({"rss18_" + d.path().filename().string(), domain.string(),
                     (d.path() / "problem.pddl").string()});
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

corvid::task::GroundTask groundText(const ExportedTask& t) {
  auto d = corvid::pddl::parseDomain(t.domainText, "exported-domain.pddl");
  auto p = corvid::pddl::parseProblem(t.problemText, "exported-problem.pddl");
  corvid::pddl::checkProblem(d, p);
  return corvid::translators::groundTask(d, p);
}

class ExportRoundTrip : public ::testing::TestWithParam<TaskFiles> {};

TEST_P(ExportRoundTrip, PlainExportGroundsToTheSameTask) {
  const auto& f = GetParam();
  auto d = corvid::pddl::parseDomainFile(f.domain);
  auto p = corvid::pddl::parseProblemFile(f.problem, d);
  auto original = corvid::translators::groundTask(d, p);
  ExportedTask e = corvid::exporter::exportTask(d, p, ExportOptions{});
  EXPECT_TRUE(e.droppedPredicates.empty()) << "classical tasks keep every predicate";
  auto again = groundText(e);
  EXPECT_EQ(corvid::testing::compareExactly(original, again), "") << e.domainText;
  // Exporting the export is a fixpoint of the text.
  ExportedTask e2 = corvid::exporter::exportTask(
      corvid::pddl::parseDomain(e.domainText, "d"),
      [&] {
        auto dd = corvid::pddl::parseDomain(e.domainText, "d");
        auto pp = corvid::pddl::parseProblem(e.problemText, "p");
        corvid::pddl::checkProblem(dd, pp);
        return pp;
      }(),
      ExportOptions{});
  EXPECT_EQ(e2.domainText, e.domainText);
  EXPECT_EQ(e2.problemText, e.problemText);
}

void checkCompat(const TaskFiles& f, bool strips) {
  auto d = corvid::pddl::parseDomainFile(f.domain);
  auto p = corvid::pddl::parseProblemFile(f.problem, d);
  auto original = corvid::translators::groundTask(d, p);
  ExportOptions o;
  o.compat = true;
  o.stripsProfile = strips;
  o.keepCosts = !strips;
  if (strips && !d.derived.empty()) {
    try {
      corvid::exporter::exportTask(d, p, o);
      FAIL() << "derived predicates must be rejected by the strips profile";
    } catch (const corvid::InputError& err) {
      EXPECT_EQ(err.code(), corvid::ExitCode::kUnsupported);
      EXPECT_NE(std::string(err.what()).find("derived"), std::string::npos);
    }
    return;
  }
  ExportedTask e = corvid::exporter::exportTask(d, p, o);
  auto compiled = groundText(e);
  if (strips) {
    EXPECT_EQ(e.domainText.find("(and (not"), std::string::npos) << "a not opens an and";
    for (const auto& a : e.domain.actions) {
      EXPECT_EQ(a.name.find('-'), std::string::npos) << a.name;
      EXPECT_FALSE(a.params.empty()) << a.name;
    }
    for (const auto& o2 : e.problem.objects) EXPECT_EQ(o2.name.find('-'), std::string::npos);
    EXPECT_EQ(e.domainText.find(":negative-preconditions"), std::string::npos);
  }
  EXPECT_EQ(e.domainText.find("(when"), std::string::npos);
  if (d.derived.empty()) {
    EXPECT_EQ(e.domainText.find("(forall"), std::string::npos);
  }
  EXPECT_EQ(e.domainText.find("(either"), std::string::npos);
  int states = 0;
  EXPECT_EQ(corvid::testing::compareBehaviour(original, compiled, e, !strips, 300, &states), "")
      << e.domainText << e.problemText;
  EXPECT_GT(states, 0);
}

TEST_P(ExportRoundTrip, CompatExportBehavesTheSame) { checkCompat(GetParam(), false); }

TEST_P(ExportRoundTrip, StripsProfileBehavesTheSame) { checkCompat(GetParam(), true); }

INSTANTIATE_TEST_SUITE_P(IpcSample, ExportRoundTrip, ::testing::ValuesIn(sampleTasks()),
                         [](const auto& info) { return info.param.name; });

class PhysicalExport : public ::testing::TestWithParam<TaskFiles> {};

TEST_P(PhysicalExport, SymbolicPartGroundsToTheOriginalWithoutGeometry) {
  const auto& f = GetParam();
  auto d = corvid::pddl::parseDomainFile(f.domain);
  auto p = corvid::pddl::parseProblemFile(f.problem, d);
  auto original = corvid::translators::groundTask(d, p);
  ExportedTask e = corvid::exporter::exportTask(d, p, ExportOptions{});
  for (const char* g : {"touch", "impulse", "stafree", "staon", "dynfree", "dynon", "inside", "push"})
    EXPECT_EQ(e.domainText.find(std::string("(") + g + " "), std::string::npos) << g;
  EXPECT_TRUE(e.droppedPredicates.count("touch"));
  auto again = groundText(e);
  EXPECT_EQ(corvid::testing::compareExactly(original, again, e.droppedPredicates), "");
  ExportOptions c;
  c.stripsProfile = true;
  ExportedTask s = corvid::exporter::exportTask(d, p, c);
  auto compiled = groundText(s);
  int states = 0;
  // The original's geometric facts are invisible to the comparison: they are never read.
  EXPECT_EQ(corvid::testing::compareBehaviour(original, compiled, s, false, 200, &states,
                                              s.droppedPredicates),
            "");
  EXPECT_GT(states, 1);
}

INSTANTIATE_TEST_SUITE_P(Rss18, PhysicalExport, ::testing::ValuesIn(physicalTasks()),
                         [](const auto& info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PhysicalExport);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ExportRoundTrip);

}  // namespace
