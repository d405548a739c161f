// The spec grammar: canonical forms, defaults, every error a user can make.
#include <gtest/gtest.h>

#include "common/args.hpp"
#include "planners/planner_catalogue.hpp"
#include "planners/task_planner.hpp"

namespace corvid::planners {
namespace {

TEST(PlannerSpecs, CanonicalFormsFillDefaults) {
  EXPECT_EQ(parseSearchSpec("astar(lmcut)").canonical(), "astar(h=lmcut)");
  EXPECT_EQ(parseSearchSpec("wastar(ff,w=3)").canonical(),
            "wastar(h=ff(cost=normal),w=3,preferred=false,boost=1000)");
  EXPECT_EQ(parseSearchSpec(" lazy-gbfs( ff(cost=one) , preferred=false )").canonical(),
            "lazy-gbfs(h=ff(cost=one),preferred=false,boost=1000,preferred_first=false,"
            "randomize=false)");
  EXPECT_EQ(parseSearchSpec("bfs").canonical(), "bfs");
  EXPECT_EQ(parseSearchSpec("BFS()").canonical(), "bfs");
  EXPECT_EQ(parseSearchSpec("anytime(h=hadd)").canonical(),
            "anytime(h=hadd(cost=normal),improve=ff(cost=plusone),preferred=true)");
  EXPECT_EQ(makePlanner(defaultPlannerSpec())->name(),
            "lazy-gbfs(h=ff(cost=one),preferred=true,boost=1000,preferred_first=false,"
            "randomize=false)");
}

TEST(PlannerSpecs, ErrorsNameTheProblem) {
  auto message = [](const std::string& spec) {
    try {
      parseSearchSpec(spec);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("dfs").find("unknown search 'dfs'"), std::string::npos);
  EXPECT_NE(message("astar(lm)").find("unknown heuristic 'lm'"), std::string::npos);
  EXPECT_NE(message("wastar(ff,w=0.5)").find("must lie in [1, 1000]"), std::string::npos);
  EXPECT_NE(message("wastar(ff,x=1)").find("unknown option 'x'"), std::string::npos);
  EXPECT_NE(message("lazy-gbfs(ff,preferred=maybe)").find("true or false"), std::string::npos);
  EXPECT_NE(message("astar(lmcut").find("expected ',' or ')'"), std::string::npos);
  EXPECT_NE(message("astar(lmcut))").find("column 13"), std::string::npos);
  EXPECT_NE(message("astar(lmcut,blind)").find("too many arguments"), std::string::npos);
  EXPECT_NE(message("astar(h=ff,h=ff)").find("given twice"), std::string::npos);
  EXPECT_NE(message("bfs(1)").find("too many arguments"), std::string::npos);
  EXPECT_NE(message("astar(ff(cost=two))").find("normal, one, plusone"), std::string::npos);
  EXPECT_THROW(makePlanner("nonsense("), UsageError);
}

TEST(PlannerSpecs, RegisteredPrefixesReachTheirFactory) {
  std::string seen;
  registerPlannerFactory("test-prefix:", [&](const std::string& rest, unsigned) {
    seen = rest;
    return makePlanner("bfs");
  });
  auto p = makePlanner("test-prefix:whatever --x", 3);
  EXPECT_EQ(seen, "whatever --x");
  EXPECT_EQ(p->name(), "bfs");
}

TEST(PlannerSpecs, HelpListsEveryComponentAndOption) {
  std::string help = plannerCatalogueHelp();
  for (const auto& d : searchDeclarations()) {
    EXPECT_NE(help.find("  " + d.name), std::string::npos) << d.name;
    for (const auto& o : d.options) EXPECT_NE(help.find(o.name + ": "), std::string::npos);
  }
  for (const auto& d : heuristicDeclarations())
    EXPECT_NE(help.find("  " + d.name), std::string::npos) << d.name;
}

}  // namespace
}  // namespace corvid::planners
