// `corvid solve --help` against docs/lgp.md: every option the command accepts is in the
// documented synopsis, so that a user reading the docs sees each switch the search has.
// (Session 19 found five missing: --finer-path, --finer-path-violation,
// --no-swept-collisions, --push-cone and --slide-spin.)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "common/diagnostics.hpp"

namespace {

TEST(SolveDocs, EveryOptionOfCorvidSolveIsInTheSynopsisOfDocsLgp) {
  const std::string out = ::testing::TempDir() + "corvid_solve_help_" + std::to_string(::getpid());
  const std::string corvid = std::string(CORVID_BINARY_DIR) + "/bin/corvid";
  const int status = std::system((corvid + " solve --help > " + out + " 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << status;
  const std::string help = corvid::readFile(out);
  std::remove(out.c_str());
  const std::string docs = corvid::readFile(std::string(CORVID_SOURCE_DIR) + "/docs/lgp.md");
  // The synopsis: the fenced block at the top of docs/lgp.md.
  const std::size_t open = docs.find("```");
  ASSERT_NE(open, std::string::npos);
  const std::size_t close = docs.find("```", open + 3);
  ASSERT_NE(close, std::string::npos);
  const std::string synopsis = docs.substr(open, close - open);
  const std::regex option(R"(\n  (--[a-z0-9-]+))");
  int options = 0;
  for (auto it = std::sregex_iterator(help.begin(), help.end(), option); it != std::sregex_iterator();
       ++it) {
    const std::string name = (*it)[1];
    if (name == "--help") continue;
    ++options;
    const std::regex word("[\\[ ]" + name + "[ \\]\n]");
    EXPECT_TRUE(std::regex_search(synopsis, word)) << name << " is not in docs/lgp.md's synopsis";
  }
  EXPECT_GT(options, 40) << help;
}

}  // namespace
