// Normalisation and grounding: relaxed reachability, static facts compiled away, quantifiers,
// disjunctions, equality, conditional effects, derived predicates in strata, action costs.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "ground_search.hpp"
#include "task_files.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"

namespace corvid {
namespace {

task::GroundTask ground(const std::string& domain, const std::string& problem) {
  pddl::Domain d = pddl::parseDomain(domain, "d.pddl");
  pddl::Problem p = pddl::parseProblem(problem, "p.pddl");
  pddl::checkProblem(d, p);
  return translators::groundTask(d, p);
}

std::string lit(const task::GroundTask& t, const task::Literal& l) {
  return l.negated ? "(not " + t.facts[l.fact].str() + ")" : t.facts[l.fact].str();
}

std::string lits(const task::GroundTask& t, const std::vector<task::Literal>& ls) {
  std::vector<std::string> s;
  for (const auto& l : ls) s.push_back(lit(t, l));
  std::sort(s.begin(), s.end());
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : " ") + x;
  return out;
}

std::string effects(const task::GroundTask& t, const task::Operator& o) {
  std::vector<std::string> s;
  for (const auto& e : o.effects) {
    std::string x = e.condition.empty() ? "" : "when " + lits(t, e.condition) + " -> ";
    s.push_back(x + (e.del ? "del " : "add ") + t.facts[e.fact].str());
  }
  std::sort(s.begin(), s.end());
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : "; ") + x;
  return out;
}

const task::Operator* findOp(const task::GroundTask& t, const std::string& s) {
  for (const auto& o : t.operators)
    if (o.str() == s) return &o;
  return nullptr;
}

std::set<std::string> opNames(const task::GroundTask& t) {
  std::set<std::string> s;
  for (const auto& o : t.operators) s.insert(o.str());
  return s;
}

TEST(PddlGround, MiconicSimpleAdlConditionalEffects) {
  std::string dir = testing::sampleDir() + "/miconic-simpleadl/";
  task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + "s1-0.pddl");
  // origin, destin and above are static and vanish; one passenger p0 from f1 to f0.
  EXPECT_EQ(g.numFacts(), 4);
  ASSERT_EQ(opNames(g), (std::set<std::string>{"(down f1 f0)", "(stop f0)", "(stop f1)", "(up f0 f1)"}));
  const auto* stop0 = findOp(g, "(stop f0)");
  EXPECT_EQ(lits(g, stop0->precondition), "(lift-at f0)");
  EXPECT_EQ(effects(g, *stop0), "when (boarded p0) -> add (served p0); when (boarded p0) -> del (boarded p0)");
  const auto* stop1 = findOp(g, "(stop f1)");
  EXPECT_EQ(effects(g, *stop1), "when (not (served p0)) -> add (boarded p0)");
  EXPECT_EQ(lits(g, g.goal), "(served p0)");
}

TEST(PddlGround, PhilosophersDerivedPredicatesInStrata) {
  std::string dir = testing::sampleDir() + "/philosophers/";
  task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + "p01-phil2.pddl");
  ASSERT_FALSE(g.axioms.empty());
  std::set<std::string> heads;
  for (std::size_t i = 0; i < g.axioms.size(); ++i) {
    const auto& a = g.axioms[i];
    EXPECT_TRUE(g.facts[a.head].derived);
    heads.insert(g.facts[a.head].predicate);
    if (i > 0) {
      EXPECT_LE(g.axioms[i - 1].stratum, a.stratum);
    }
    for (const auto& l : a.body)
      if (l.negated && g.facts[l.fact].derived) {
        // negated derived facts come from strictly lower strata
        for (const auto& b : g.axioms)
          if (b.head == l.fact) {
            EXPECT_LT(b.stratum, a.stratum);
          }
      }
  }
  EXPECT_TRUE(heads.count("blocked"));
  EXPECT_TRUE(heads.count("blocked-trans"));
  for (const auto& o : g.operators)
    for (const auto& e : o.effects) EXPECT_FALSE(g.facts[e.fact].derived) << o.str();
  // The goal (deadlock) is a conjunction of derived (blocked ...) facts.
  for (const auto& l : g.goal) EXPECT_TRUE(g.facts[l.fact].derived);
}

TEST(PddlGround, ElevatorsCostsFromStaticFunctions) {
  std::string dir = testing::sampleDir() + "/elevators-sat08-strips/";
  task::GroundTask g = translators::loadTask(dir + "domain.pddl", dir + "p01.pddl");
  EXPECT_TRUE(g.hasActionCosts);
  ASSERT_NE(findOp(g, "(move-down-slow slow0-0 n4 n1)"), nullptr);
  EXPECT_EQ(findOp(g, "(move-down-slow slow0-0 n4 n1)")->cost, 8);  // (travel-slow n1 n4)
  EXPECT_EQ(findOp(g, "(move-up-fast fast0 n0 n8)")->cost, 25);
  EXPECT_EQ(findOp(g, "(board p0 slow0-0 n3 n0 n1)")->cost, 0);     // no increase: cost 0
  // slow0-0 serves floors n0..n4 only: no operator moves it to n5.
  EXPECT_EQ(findOp(g, "(move-up-slow slow0-0 n4 n5)"), nullptr);
}

const char* kLogic = R"(
(define (domain logic)
  (:requirements :adl :derived-predicates)
  (:types obj)
  (:constants k - obj)
  (:predicates (p ?x - obj) (q ?x - obj) (r ?x ?y - obj) (s) (link ?x ?y - obj)
               (reach ?x ?y - obj) (lonely ?x - obj) (never ?x - obj))
  (:derived (reach ?x ?y - obj) (link ?x ?y))
  (:derived (reach ?x ?y - obj) (exists (?z - obj) (and (link ?x ?z) (reach ?z ?y))))
  (:derived (lonely ?x - obj) (forall (?y - obj) (not (reach ?x ?y))))
  (:action or-action :parameters (?x - obj)
     :precondition (or (p ?x) (q ?x)) :effect (s))
  (:action exists-action :parameters (?x - obj)
     :precondition (exists (?y - obj) (r ?x ?y)) :effect (q ?x))
  (:action forall-action :parameters ()
     :precondition (forall (?y - obj) (p ?y)) :effect (not (s)))
  (:action neq-action :parameters (?x ?y - obj)
     :precondition (and (p ?x) (p ?y) (not (= ?x ?y)) (not (never ?x)) (not (link ?x ?y)))
     :effect (r ?x ?y))
  (:action const-action :parameters (?x - obj)
     :precondition (and (p ?x) (= ?x k)) :effect (not (p ?x)))
  (:action dead-action :parameters (?x - obj)
     :precondition (never ?x) :effect (p ?x)))
)";

const char* kLogicProblem = R"(
(define (problem l1) (:domain logic)
  (:objects a b - obj)
  (:init (p a) (p k) (link a b) (link b k))
  (:goal (or (s) (lonely a))))
)";

TEST(PddlGround, QuantifiersDisjunctionEqualityAndStatics) {
  task::GroundTask g = ground(kLogic, kLogicProblem);
  // Static predicates (link, never) have no facts; never is never true, so dead-action is
  // unreachable and its negation is dropped from preconditions.
  for (const auto& f : g.facts) {
    EXPECT_NE(f.predicate, "link");
    EXPECT_NE(f.predicate, "never");
  }
  EXPECT_EQ(findOp(g, "(dead-action a)"), nullptr);
  // or-action: one copy per reachable disjunct, same name and args.
  int copiesA = 0;
  for (const auto& o : g.operators) copiesA += o.str() == "(or-action a)" ? 1 : 0;
  EXPECT_EQ(copiesA, 2);
  // neq-action: the diagonal is removed by (not (= ?x ?y)); (link a b) is static, so
  // (neq-action a b) is not applicable, (neq-action b a) needs (p b), reachable? no: nothing
  // adds p, so only a and k carry p.
  EXPECT_EQ(findOp(g, "(neq-action a a)"), nullptr);
  EXPECT_EQ(findOp(g, "(neq-action a b)"), nullptr);
  ASSERT_NE(findOp(g, "(neq-action a k)"), nullptr);
  EXPECT_EQ(lits(g, findOp(g, "(neq-action a k)")->precondition), "(p a) (p k)");
  EXPECT_NE(findOp(g, "(neq-action k a)"), nullptr);
  // exists-action binds ?y by the join; the args are only the parameters.
  ASSERT_NE(findOp(g, "(exists-action a)"), nullptr);
  EXPECT_EQ(lits(g, findOp(g, "(exists-action a)")->precondition), "(r a k)");
  // forall expands over a, b, k; (p b) is never reachable, so the operator is unreachable.
  EXPECT_EQ(findOp(g, "(forall-action)"), nullptr);
  // = with a constant.
  EXPECT_NE(findOp(g, "(const-action k)"), nullptr);
  EXPECT_EQ(findOp(g, "(const-action a)"), nullptr);
  // The disjunctive goal became one derived fact.
  ASSERT_EQ(g.goal.size(), 1u);
  EXPECT_TRUE(g.facts[g.goal[0].fact].derived);
  EXPECT_TRUE(g.goalRelaxedReachable);
  // lonely uses not reach: a higher stratum than reach.
  int reachStratum = -1, lonelyStratum = -1;
  for (const auto& a : g.axioms) {
    if (g.facts[a.head].predicate == "reach") reachStratum = a.stratum;
    if (g.facts[a.head].predicate == "lonely") lonelyStratum = a.stratum;
  }
  EXPECT_GE(reachStratum, 0);
  EXPECT_GT(lonelyStratum, reachStratum);
  // Transitive closure: reach a k via b.
  testing::State s(g.numFacts(), false);
  for (auto f : g.init) s[f] = true;
  testing::evaluateAxioms(g, s);
  std::set<std::string> derived;
  for (int f = 0; f < g.numFacts(); ++f)
    if (s[f] && g.facts[f].derived) derived.insert(g.facts[f].str());
  EXPECT_TRUE(derived.count("(reach a b)"));
  EXPECT_TRUE(derived.count("(reach a k)"));
  EXPECT_TRUE(derived.count("(reach b k)"));
  EXPECT_FALSE(derived.count("(reach k a)"));
  // Only (lonely a) is needed (by the goal); the other lonely facts are pruned as irrelevant.
  int lonelyFacts = 0;
  for (const auto& f : g.facts) lonelyFacts += f.predicate == "lonely" ? 1 : 0;
  EXPECT_EQ(lonelyFacts, 1);
  EXPECT_FALSE(derived.count("(lonely a)"));
}

TEST(PddlGround, UnreachableGoalIsReported) {
  task::GroundTask g = ground(kLogic, R"(
    (define (problem l2) (:domain logic) (:objects a b - obj) (:init (p a))
      (:goal (and (p b) (s)))))");
  EXPECT_FALSE(g.goalRelaxedReachable);
  EXPECT_EQ(testing::uniformCostSearch(g, 1000).solved, false);
}

TEST(PddlGround, StaticallyFalseGoal) {
  task::GroundTask g = ground(kLogic, R"(
    (define (problem l3) (:domain logic) (:objects a b - obj) (:init (p a))
      (:goal (link a b))))");
  EXPECT_FALSE(g.goalRelaxedReachable);
  EXPECT_FALSE(g.goal.empty());
}

TEST(PddlGround, ForallAndWhenEffectsWithNegatedFluentPreconditions) {
  task::GroundTask g = ground(R"(
    (define (domain fx) (:requirements :adl)
      (:predicates (on ?x) (lit ?x) (switch ?x) (done))
      (:action flip :parameters (?s)
        :precondition (and (switch ?s) (not (on ?s)))
        :effect (and (on ?s) (forall (?y) (when (switch ?y) (lit ?y))) (done))))
  )", R"(
    (define (problem f1) (:domain fx) (:objects s1 s2 x) (:init (switch s1) (switch s2))
      (:goal (and (lit s1) (lit s2) (on s2))))
  )");
  const auto* flip = findOp(g, "(flip s1)");
  ASSERT_NE(flip, nullptr);
  EXPECT_EQ(lits(g, flip->precondition), "(not (on s1))");
  // The when-conditions are static and true for s1, s2, false for x: unconditional adds.
  EXPECT_EQ(effects(g, *flip), "add (done); add (lit s1); add (lit s2); add (on s1)");
  EXPECT_EQ(findOp(g, "(flip x)"), nullptr);
  auto r = testing::uniformCostSearch(g, 100);
  ASSERT_TRUE(r.solved);
  EXPECT_EQ(r.cost, 1);
}

TEST(PddlGround, AddWinsOverDeleteOfTheSameFact) {
  task::GroundTask g = ground(R"(
    (define (domain aw) (:predicates (p ?x) (q))
      (:action a :parameters (?x ?y) :precondition (and (p ?x) (p ?y))
         :effect (and (not (p ?x)) (p ?y) (q))))
  )", R"((define (problem aw1) (:domain aw) (:objects o1 o2) (:init (p o1) (p o2)) (:goal (q))))");
  const auto* same = findOp(g, "(a o1 o1)");
  ASSERT_NE(same, nullptr);
  EXPECT_EQ(effects(g, *same), "add (p o1); add (q)");
  EXPECT_EQ(effects(g, *findOp(g, "(a o1 o2)")), "add (p o2); add (q); del (p o1)");
}

}  // namespace
}  // namespace corvid
