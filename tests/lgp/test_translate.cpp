// PDDL-to-LGP translation: the mode effects of every operator of the physical domain, the
// symbolic state without geometric literals, and misuse reported with file:line:col.
#include <gtest/gtest.h>

#include <string>

#include "common/diagnostics.hpp"
#include "lgp/fixed_skeleton.hpp"
#include "lgp/geometric_predicates.hpp"
#include "lgp/lgp_task.hpp"
#include "lgp/symbolic_state.hpp"
#include "translators/load.hpp"
#include "translators/pddl/parser.hpp"
#include "puzzle_skeletons.hpp"

namespace corvid::lgp {
namespace {

using pathopt::Predicate;

const std::string kDomain = std::string(CORVID_SOURCE_DIR) + "/domains/physical.pddl";
std::string problemPath(int i) {
  return std::string(CORVID_SOURCE_DIR) + "/problems/rss18/p" + std::to_string(i) + "/problem.pddl";
}

LgpTask load(int i, std::vector<std::string> frames = {}) {
  pddl::Domain d = pddl::parseDomainFile(kDomain);
  pddl::Problem p = pddl::parseProblemFile(problemPath(i), d);
  task::GroundTask g = translators::groundTask(d, p);
  TranslateOptions o;
  o.sceneFrames = std::move(frames);
  return translateLgpTask(d, p, g, o);
}

int findOp(const LgpTask& t, const std::string& text) {
  for (int i = 0; i < t.symbolic.numOperators(); ++i)
    if (t.symbolic.operators[i].str() == text) return i;
  return -1;
}

std::string effectsText(const pathopt::SkeletonStep& s) {
  std::string out;
  for (const auto& e : s.effects) {
    out += e.persistent ? "(" : "[";
    out += geometricPredicate(e.predicate).camel;
    for (const auto& f : e.frames) out += " " + f;
    out += e.persistent ? ") " : "] ";
  }
  return out;
}

const std::vector<std::string> kP1Frames = {"gripperR", "gripperL", "table", "redBall", "stick",
                                            "stickTip", "world"};

TEST(Translate, ModeEffectsOfEveryOperator) {
  LgpTask t = load(1, kP1Frames);
  struct Case {
    const char* op;
    const char* action;
    const char* effects;
  };
  const Case cases[] = {
      {"(grasp gripperr stick)", "grasp", "[inside gripperR stick] (staFree gripperR stick) "},
      {"(hitslide sticktip redball table)", "hitSlide",
       "[touch stickTip redBall] [impulse stickTip redBall] (above stickTip redBall)"},
      {"(push sticktip redball table)", "push", "(push stickTip redBall table) "},
  };
  int grasp = findOp(t, "(grasp gripperr stick)");
  ASSERT_GE(grasp, 0);
  EXPECT_EQ(t.steps[grasp].action, cases[0].action);
  EXPECT_EQ((std::vector<std::string>{"gripperR", "stick"}), t.steps[grasp].args);
  EXPECT_EQ(effectsText(t.steps[grasp]), cases[0].effects);

  int hs = findOp(t, "(hitslide sticktip redball table)");
  ASSERT_GE(hs, 0);
  EXPECT_EQ(t.steps[hs].action, "hitSlide");
  EXPECT_EQ(effectsText(t.steps[hs]),
            "[touch stickTip redBall] [impulse stickTip redBall] (above redBall table) "
            "(dynOn table redBall) ");

  int push = findOp(t, "(push sticktip redball table)");
  ASSERT_GE(push, 0);
  EXPECT_EQ(effectsText(t.steps[push]), "(push stickTip redBall table) ");

  int hit = findOp(t, "(hit sticktip redball)");
  ASSERT_GE(hit, 0);
  EXPECT_EQ(effectsText(t.steps[hit]),
            "[touch stickTip redBall] [impulse stickTip redBall] (dynFree redBall) ");

  int place = findOp(t, "(place gripperl stick table)");
  ASSERT_GE(place, 0);
  EXPECT_EQ(effectsText(t.steps[place]), "[above stick table] (staOn table stick) ");

  int handover = findOp(t, "(handover gripperr stick gripperl)");
  ASSERT_GE(handover, 0);
  EXPECT_EQ(effectsText(t.steps[handover]), "[inside gripperL stick] (staFree gripperL stick) ");

  int thr = findOp(t, "(throw gripperr redball)");
  ASSERT_GE(thr, 0);
  EXPECT_EQ(effectsText(t.steps[thr]), "(dynFree redBall) ");

  int sit = findOp(t, "(sit redball table)");
  ASSERT_GE(sit, 0);
  EXPECT_EQ(effectsText(t.steps[sit]), "[above redBall table] (staOn table redBall) ");

  int hss = findOp(t, "(hitslidesit stick redball table)");
  ASSERT_GE(hss, 0);
  EXPECT_EQ(t.steps[hss].action, "hitSlideSit");
  EXPECT_EQ(effectsText(t.steps[hss]),
            "[touch stick redBall] [impulse stick redBall] (above redBall table) "
            "(dynOn table redBall) [above stick table] (staOn table stick) ");

  // Parts are never grasped; the tip strikes only with its body held.
  EXPECT_LT(findOp(t, "(grasp gripperr sticktip)"), 0);
  // Infeasibility scoping: the tip's action relates to the whole hook.
  const auto& rel = t.relatedFrames[hs];
  EXPECT_NE(std::find(rel.begin(), rel.end(), "stick"), rel.end());
  EXPECT_EQ(t.goalText, std::vector<std::string>{"(held redBall)"});
  for (double c : t.stepCost) EXPECT_DOUBLE_EQ(c, 0.1);
}

TEST(Translate, TheRobotsGrippersAreOutsideTheInfeasibilityScope) {
  // A P1 failure of "grasp gripperR redBall" (the ball out of the gripper's reach) holds
  // wherever the ball is untouched: a grasp and release of the stick by the same gripper
  // changes nothing the grasp depends on. Without robot frames the gripper counts.
  pddl::Domain d = pddl::parseDomainFile(kDomain);
  pddl::Problem p = pddl::parseProblemFile(problemPath(1), d);
  const task::GroundTask g = translators::groundTask(d, p);
  TranslateOptions o;
  o.sceneFrames = kP1Frames;
  const LgpTask plain = translateLgpTask(d, p, g, o);
  o.robotFrames = {"gripperR", "gripperL"};
  const LgpTask robot = translateLgpTask(d, p, g, o);
  const int grasp = findOp(robot, "(grasp gripperr redball)");
  const int handover = findOp(robot, "(handover gripperr stick gripperl)");
  ASSERT_GE(grasp, 0);
  ASSERT_GE(handover, 0);
  EXPECT_EQ(robot.relatedFrames[grasp], std::vector<std::string>{"redBall"});
  EXPECT_EQ(robot.relatedFrames[handover], (std::vector<std::string>{"stick", "stickTip"}));
  EXPECT_EQ(plain.relatedFrames[grasp], (std::vector<std::string>{"gripperR", "redBall"}));
}

TEST(Translate, SymbolicStateHasNoGeometricLiterals) {
  LgpTask t = load(1, kP1Frames);
  for (const auto& op : t.symbolic.operators)
    for (const auto& e : op.effects)
      EXPECT_EQ(matchGeometric(t.symbolic.facts[e.fact].predicate).info, nullptr)
          << op.str() << " " << t.symbolic.facts[e.fact].str();
  // The hook-pull skeleton reaches the goal symbolically.
  SymbolicState s = initialState(t.symbolic);
  for (const char* step : {"(grasp gripperr stick)", "(hitslide sticktip redball table)",
                           "(grasp gripperl redball)"}) {
    int op = findOp(t, step);
    ASSERT_GE(op, 0) << step;
    ASSERT_TRUE(applicable(t.symbolic, s, op)) << step;
    EXPECT_FALSE(isGoal(t.symbolic, s));
    s = successor(t.symbolic, s, op);
  }
  EXPECT_TRUE(isGoal(t.symbolic, s));
  // Without the hook held, the tip cannot strike.
  SymbolicState s0 = initialState(t.symbolic);
  EXPECT_FALSE(applicable(t.symbolic, s0, findOp(t, "(hitslide sticktip redball table)")));
}

// A struck hook's tip moves with it, so it may strike in turn (RSS'18 p6's hook for a hook:
// the short hook strikes the long one, whose tip then strikes the ball); a resting hook's
// tip may not.
TEST(Translate, AStruckObjectsPartsMayStrikeInTurn) {
  LgpTask t = load(6);
  SymbolicState s = initialState(t.symbolic);
  const int tipHitsBall = findOp(t, "(hitslide sticktip redball table)");
  ASSERT_GE(tipHitsBall, 0);
  for (const char* step : {"(grasp gripperr stick2)", "(hitslide sticktip2 stick table)"}) {
    EXPECT_FALSE(applicable(t.symbolic, s, tipHitsBall)) << "before " << step;
    const int op = findOp(t, step);
    ASSERT_GE(op, 0) << step;
    ASSERT_TRUE(applicable(t.symbolic, s, op)) << step;
    s = successor(t.symbolic, s, op);
  }
  EXPECT_TRUE(applicable(t.symbolic, s, tipHitsBall));
}

TEST(Translate, AllSixPuzzlesGround) {
  for (int i = 1; i <= 6; ++i) {
    LgpTask t = load(i);
    EXPECT_GT(t.symbolic.numOperators(), 10) << i;
    EXPECT_EQ(t.steps.size(), t.symbolic.operators.size());
    EXPECT_FALSE(isGoal(t.symbolic, initialState(t.symbolic))) << i;
  }
}

TEST(Translate, PuzzleSkeletonsReachTheirGoalsSymbolically) {
  pddl::Domain d = pddl::parseDomainFile(kDomain);
  for (const auto& ps : testing::puzzleSkeletons()) {
    std::string dir = std::string(CORVID_SOURCE_DIR) + "/problems/" + ps.dir;
    pddl::Problem p = pddl::parseProblemFile(dir + "/problem.pddl", d);
    LgpTask t = translateLgpTask(d, p, translators::groundTask(d, p), TranslateOptions{});
    std::vector<task::OperatorId> ops = parseSkeleton(t, ps.skeleton);
    SymbolicState s = initialState(t.symbolic);
    for (std::size_t k = 0; k < ops.size(); ++k) {
      EXPECT_FALSE(isGoal(t.symbolic, s)) << ps.dir << " reaches the goal early";
      s = successor(t.symbolic, s, ops[k]);
    }
    EXPECT_TRUE(isGoal(t.symbolic, s)) << ps.dir;
  }
  // A step that is not applicable is reported with its position.
  pddl::Problem p1 = pddl::parseProblemFile(problemPath(1), d);
  LgpTask t1 = translateLgpTask(d, p1, translators::groundTask(d, p1), TranslateOptions{});
  try {
    parseSkeleton(t1, "(grasp gripperR stick) (grasp gripperR redBall)");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--skeleton:1:24"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not applicable"), std::string::npos) << e.what();
  }
}

std::string errorOf(const std::string& domainText, const std::string& problemText,
                    std::vector<std::string> frames = {}) {
  try {
    pddl::Domain d = pddl::parseDomain(domainText, "d.pddl");
    pddl::Problem p = pddl::parseProblem(problemText, "p.pddl");
    pddl::checkProblem(d, p);
    task::GroundTask g = translators::groundTask(d, p);
    TranslateOptions o;
    o.sceneFrames = frames;
    translateLgpTask(d, p, g, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kProblem =
    "(define (problem q) (:domain m) (:objects g b)\n"
    "  (:init (gripper g)) (:goal (held b)))\n";

std::string domainWith(const std::string& predicates, const std::string& action) {
  return "(define (domain m)\n"
         "  (:predicates (gripper ?x) (held ?x) " + predicates + ")\n" + action + "\n";
}

TEST(Translate, GeometricPredicateInPreconditionIsAnError) {
  std::string e = errorOf(domainWith("(touch ?x ?y)",
                                     "  (:action a :parameters (?x ?y)\n"
                                     "    :precondition (and (gripper ?x) (touch ?x ?y))\n"
                                     "    :effect (held ?y)))"),
                          kProblem);
  EXPECT_NE(e.find("d.pddl:4:37"), std::string::npos) << e;
  EXPECT_NE(e.find("precondition"), std::string::npos) << e;
}

TEST(Translate, WrongArityOfAGeometricPredicateIsAnError) {
  std::string e = errorOf(domainWith("(dynFree ?x ?y)",
                                     "  (:action a :parameters (?x ?y) :effect (held ?y)))"),
                          kProblem);
  EXPECT_NE(e.find("d.pddl:2:39"), std::string::npos) << e;
  EXPECT_NE(e.find("gives it 1"), std::string::npos) << e;
}

TEST(Translate, DeletedOrConditionalGeometricEffectsAreErrors) {
  std::string del = errorOf(domainWith("(staFree ?x ?y)",
                                       "  (:action a :parameters (?x ?y)\n"
                                       "    :effect (and (held ?y) (not (staFree ?x ?y)))))"),
                            kProblem);
  EXPECT_NE(del.find("d.pddl:4:33"), std::string::npos) << del;
  EXPECT_NE(del.find("deleted"), std::string::npos) << del;
  std::string when = errorOf(domainWith("(staFree ?x ?y)",
                                        "  (:action a :parameters (?x ?y)\n"
                                        "    :effect (when (gripper ?x) (staFree ?x ?y))))"),
                             kProblem);
  EXPECT_NE(when.find("d.pddl:4:32"), std::string::npos) << when;
  std::string during = errorOf(domainWith("(staFree-during ?x ?y)",
                                          "  (:action a :parameters (?x ?y)\n"
                                          "    :effect (staFree-during ?x ?y)))"),
                               kProblem);
  EXPECT_NE(during.find("-during form is for constraints"), std::string::npos) << during;
}

TEST(Translate, ObjectWithoutSceneFrameIsAnError) {
  std::string e = errorOf(domainWith("(staFree ?x ?y)",
                                     "  (:action a :parameters (?x ?y)\n"
                                     "    :precondition (gripper ?x) :effect (staFree ?x ?y)))"),
                          kProblem, {"g", "table"});
  EXPECT_NE(e.find("p.pddl:1:45"), std::string::npos) << e;
  EXPECT_NE(e.find("object 'b' has no frame"), std::string::npos) << e;
  // Scene names match case-insensitively and keep the scene's spelling.
  std::string ok = errorOf(domainWith("(staFree ?x ?y)",
                                      "  (:action a :parameters (?x ?y)\n"
                                      "    :precondition (gripper ?x) :effect (staFree ?x ?y)))"),
                           kProblem, {"G", "B"});
  EXPECT_EQ(ok, "no error");
}

}  // namespace
}  // namespace corvid::lgp
