// Parser tests: every IPC sample task parses and grounds with the expected sizes; the
// lifted AST of the supported PDDL subset is what the text says.

#include <gtest/gtest.h>

#include "task_files.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"

namespace corvid {
namespace {

using testing::sampleTasks;

TEST(PddlSample, EveryTaskParsesAndGrounds) {
  auto tasks = sampleTasks();
  ASSERT_EQ(tasks.size(), 37u) << "sample folder " << testing::sampleDir();
  for (const auto& t : tasks) {
    SCOPED_TRACE(t.problemFile);
    pddl::Domain d = pddl::parseDomainFile(t.domainFile);
    pddl::Problem p = pddl::parseProblemFile(t.problemFile, d);
    EXPECT_FALSE(d.actions.empty());
    EXPECT_FALSE(p.objects.empty());
    task::GroundTask g = translators::groundTask(d, p);
    EXPECT_GT(g.numFacts(), 0);
    EXPECT_GT(g.numOperators(), 0);
    EXPECT_TRUE(g.goalRelaxedReachable);
    EXPECT_FALSE(g.goal.empty());
  }
}

// gripper with b balls, 2 rooms, 2 grippers: facts at-robby 2 + at 2b + free 2 + carry 2b;
// operators move 2*2 (no inequality in the domain) + pick 4b + drop 4b.
TEST(PddlSample, GripperSizesByHand) {
  for (int k = 1; k <= 5; ++k) {
    int balls = 2 * k + 2;
    std::string dir = testing::sampleDir() + "/gripper/";
    task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + "prob0" + std::to_string(k) + ".pddl");
    EXPECT_EQ(g.numFacts(), 4 * balls + 4) << k;
    EXPECT_EQ(g.numOperators(), 8 * balls + 4) << k;
    EXPECT_EQ(g.init.size(), static_cast<std::size_t>(balls + 3));
    EXPECT_EQ(g.goal.size(), static_cast<std::size_t>(balls));
  }
}

// blocks with n blocks: on n*n (stack ?x ?x is relaxed-reachable), ontable, clear, holding n
// each, handempty; operators pick-up n, put-down n, stack n*n, unstack n*n.
TEST(PddlSample, BlocksSizesByHand) {
  const std::pair<const char*, int> probs[] = {{"probBLOCKS-4-0.pddl", 4}, {"probBLOCKS-6-0.pddl", 6},
                                               {"probBLOCKS-8-0.pddl", 8}};
  for (auto [file, n] : probs) {
    std::string dir = testing::sampleDir() + "/blocks/";
    task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + file);
    EXPECT_EQ(g.numFacts(), n * n + 3 * n + 1) << file;
    EXPECT_EQ(g.numOperators(), 2 * n * n + 2 * n) << file;
  }
}

// miconic (STRIPS) with p passengers and f floors: boarded p, served p, lift-at f; board and
// depart once per passenger (static origin/destin), up and down once per ordered floor pair.
TEST(PddlSample, MiconicSizesByHand) {
  const std::pair<int, int> sizes[] = {{1, 2}, {2, 4}, {3, 6}, {4, 8}, {5, 10}};
  for (int i = 0; i < 5; ++i) {
    auto [p, f] = sizes[i];
    std::string dir = testing::sampleDir() + "/miconic/";
    task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + "s" + std::to_string(i + 1) + "-0.pddl");
    EXPECT_EQ(g.numFacts(), 2 * p + f);
    EXPECT_EQ(g.numOperators(), 2 * p + f * (f - 1));
  }
}

const char* kTypedDomain = R"(
; a comment before everything
(DEFINE (DOMAIN Typed)            ; names are case-insensitive
  (:predicates (at ?x - (either truck package) ?l - place) (road ?a ?b - place)
               (fuel ?t - truck))
  (:action Drive :parameters (?t - truck ?from ?to - place)
     :effect (and (at ?t ?to) (not (at ?t ?from)))
     :precondition (and (at ?t ?from) (road ?from ?to) (fuel ?t)))
  (:types truck package - movable movable place - object)
  (:constants depot - place)
  (:requirements :strips :typing)
  (:action refuel :parameters (?t - truck) :precondition (at ?t depot) :effect (fuel ?t))
  (:action noop :parameters () :precondition () :effect (and)))
)";

TEST(PddlParser, SectionsInAnyOrderTypesConstantsCase) {
  pddl::Domain d = pddl::parseDomain(kTypedDomain, "typed.pddl");
  EXPECT_EQ(d.name, "typed");
  ASSERT_EQ(d.actions.size(), 3u);
  const pddl::Action& drive = d.actions[0];
  EXPECT_EQ(drive.name, "drive");
  ASSERT_EQ(drive.params.size(), 3u);
  EXPECT_EQ(drive.params[1].name, "?from");
  EXPECT_EQ(drive.params[1].types, std::vector<std::string>{"place"});
  EXPECT_EQ(drive.precondition.kind, pddl::Formula::Kind::kAnd);
  EXPECT_EQ(drive.precondition.children.size(), 3u);
  EXPECT_EQ(drive.loc.line, 6);  // the raw string starts with a newline
  EXPECT_EQ(drive.loc.column, 3);
  EXPECT_EQ(d.predicates[0].params[0].types, (std::vector<std::string>{"truck", "package"}));
  EXPECT_EQ(d.constants[0].name, "depot");
  EXPECT_EQ(d.types.size(), 4u);
  // Single literal precondition, degenerate () and (and).
  EXPECT_EQ(d.actions[1].precondition.kind, pddl::Formula::Kind::kAtom);
  EXPECT_EQ(d.actions[2].precondition.kind, pddl::Formula::Kind::kTrue);
  EXPECT_EQ(d.actions[2].effect.kind, pddl::Effect::Kind::kAnd);
  EXPECT_TRUE(d.actions[2].effect.children.empty());

  pddl::Problem p = pddl::parseProblem(R"(
    (define (problem P1) (:domain TYPED)
      (:goal (at t1 b))
      (:objects t1 - truck a b - place)
      (:init (at t1 a) (fuel t1) (road a b) (road depot a) (road a depot) (at t1 a)))
  )", "p1.pddl");
  pddl::checkProblem(d, p);
  task::GroundTask g = translators::groundTask(d, p);
  // drive needs fuel, fuel needs t1 at depot: drive a depot, refuel, drive depot a, drive a b,
  // drive depot ... every drive from a reachable place.
  std::vector<std::string> ops;
  for (const auto& o : g.operators) ops.push_back(o.str());
  std::sort(ops.begin(), ops.end());
  EXPECT_EQ(ops, (std::vector<std::string>{"(drive t1 a b)", "(drive t1 a depot)", "(drive t1 depot a)",
                                           "(noop)", "(refuel t1)"}));
}

TEST(PddlParser, AdlFormulasAndEffects) {
  pddl::Domain d = pddl::parseDomain(R"(
    (define (domain adl) (:requirements :adl :derived-predicates)
      (:types item)
      (:predicates (p ?x - item) (q ?x - item) (r) (s ?x ?y - item) (d ?x - item))
      (:derived (d ?x - item) (or (p ?x) (exists (?y - item) (s ?x ?y))))
      (:action a :parameters (?x - item)
        :precondition (and (imply (p ?x) (q ?x)) (forall (?y - item) (not (s ?y ?y)))
                           (not (= ?x ?x)))
        :effect (and (forall (?y - item) (when (p ?y) (not (p ?y)))) (r))))
  )", "adl.pddl");
  ASSERT_EQ(d.derived.size(), 1u);
  EXPECT_EQ(d.derived[0].body.kind, pddl::Formula::Kind::kOr);
  EXPECT_EQ(d.derived[0].body.children[1].kind, pddl::Formula::Kind::kExists);
  const auto& pre = d.actions[0].precondition;
  EXPECT_EQ(pre.children[0].kind, pddl::Formula::Kind::kImply);
  EXPECT_EQ(pre.children[1].kind, pddl::Formula::Kind::kForall);
  EXPECT_EQ(pre.children[2].children[0].atom.predicate, "=");
  const auto& eff = d.actions[0].effect;
  EXPECT_EQ(eff.children[0].kind, pddl::Effect::Kind::kForall);
  EXPECT_EQ(eff.children[0].children[0].kind, pddl::Effect::Kind::kWhen);
  EXPECT_EQ(eff.children[0].children[0].children[0].kind, pddl::Effect::Kind::kDelete);
  EXPECT_TRUE(d.isDerived("d"));
  EXPECT_FALSE(d.isDerived("p"));
}

TEST(PddlParser, ActionCostsAndMetric) {
  std::string dir = testing::sampleDir() + "/elevators-sat08-strips/";
  pddl::Domain d = pddl::parseDomainFile(dir + "domain.pddl");
  pddl::Problem p = pddl::parseProblemFile(dir + "p01.pddl", d);
  EXPECT_TRUE(p.hasMetric);
  EXPECT_EQ(d.functions.size(), 3u);
  const auto& inc = d.actions[0].effect.children[2];
  EXPECT_EQ(inc.kind, pddl::Effect::Kind::kIncrease);
  EXPECT_EQ(inc.value.kind, pddl::NumericExpr::Kind::kFunction);
  EXPECT_EQ(inc.value.function.predicate, "travel-slow");
  EXPECT_FALSE(p.initValues.empty());
}

}  // namespace
}  // namespace corvid
