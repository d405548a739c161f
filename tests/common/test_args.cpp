#include <gtest/gtest.h>

#include "common/args.hpp"

using corvid::ArgParser;
using corvid::UsageError;

namespace {

struct Opts {
  std::string domain, problem, search = "lazy-gbfs";
  double time = 1800;
  int threads = 1;
  bool quiet = false;
};

ArgParser makeParser(Opts& o) {
  ArgParser p("corvid test", "A test command.");
  p.positional("DOMAIN", &o.domain, "domain file");
  p.positional("PROBLEM", &o.problem, "problem file", false);
  p.option("search", &o.search, "search algorithm", {"astar", "lazy-gbfs"});
  p.option("time-limit", &o.time, "seconds", 0, 1e9);
  p.option("threads", &o.threads, "worker threads", 1, 256);
  p.flag("quiet", &o.quiet, "no progress output");
  return p;
}

}  // namespace

TEST(ArgParser, ParsesPositionalsOptionsAndFlags) {
  Opts o;
  auto p = makeParser(o);
  ASSERT_TRUE(p.parse({"d.pddl", "--time-limit", "5", "p.pddl", "--threads=4", "--quiet",
                       "--search", "astar"}));
  EXPECT_EQ(o.domain, "d.pddl");
  EXPECT_EQ(o.problem, "p.pddl");
  EXPECT_DOUBLE_EQ(o.time, 5);
  EXPECT_EQ(o.threads, 4);
  EXPECT_TRUE(o.quiet);
  EXPECT_EQ(o.search, "astar");
  EXPECT_TRUE(p.given("threads"));
  EXPECT_FALSE(p.given("help"));
}

TEST(ArgParser, SettingsRecordEveryValueIncludingDefaults) {
  Opts o;
  auto p = makeParser(o);
  ASSERT_TRUE(p.parse({"d.pddl"}));
  auto s = p.settings();
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0], (std::pair<std::string, std::string>{"DOMAIN", "d.pddl"}));
  EXPECT_EQ(s[2], (std::pair<std::string, std::string>{"search", "lazy-gbfs"}));
  EXPECT_EQ(s[3], (std::pair<std::string, std::string>{"time-limit", "1800"}));
}

TEST(ArgParser, RejectsWithPreciseMessages) {
  auto expectError = [](std::vector<std::string> args, const std::string& needle) {
    Opts o;
    auto p = makeParser(o);
    try {
      p.parse(args);
      FAIL() << "no error for " << needle;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError({}, "missing argument DOMAIN");
  expectError({"d", "--threads", "0"}, "--threads must lie in [1, 256], got 0");
  expectError({"d", "--threads", "x"}, "--threads expects a whole number, got 'x'");
  expectError({"d", "--time-limit"}, "--time-limit expects a value");
  expectError({"d", "--bogus"}, "unknown option --bogus");
  expectError({"d", "--search", "bfs"}, "--search takes one of astar, lazy-gbfs, got 'bfs'");
  expectError({"d", "p", "q"}, "unexpected argument 'q'");
  expectError({"d", "--quiet=1"}, "--quiet takes no value");
}

TEST(ArgParser, HelpListsOptionsWithDefaultsAndRanges) {
  Opts o;
  auto p = makeParser(o);
  std::string h = p.help();
  EXPECT_NE(h.find("usage: corvid test DOMAIN [PROBLEM] [options]"), std::string::npos) << h;
  EXPECT_NE(h.find("--threads N"), std::string::npos);
  EXPECT_NE(h.find("[1, 256] (default: 1)"), std::string::npos) << h;
  EXPECT_NE(h.find("--search astar|lazy-gbfs"), std::string::npos) << h;
}
