#pragma once
// Tiny tasks with optimal costs worked out by hand (see the comments).

#include "task_builder.hpp"

namespace corvid::planners::testing {

struct HandTask {
  std::string name;
  task::GroundTask task;
  double optimalCost;  // < 0: unsolvable
};

// o1 then o3 then o4 costs 4; o2 first costs more. h_max 4, h_add 6, h_FF 4, LM-cut 4.
inline task::GroundTask chainTask() {
  TaskBuilder b;
  b.op("o1", {"p0"}, {"p1", "-p0"}, 2);
  b.op("o2", {"p0"}, {"p2"}, 5);
  b.op("o3", {"p1"}, {"p2"}, 1);
  b.op("o4", {"p1", "p2"}, {"g"}, 1);
  b.init({"p0"});
  b.goal({"g"});
  return b.task();
}

// Two goals, each cheap alone (3, 4) or both at once by c (6). h_max 4, h_add 7, h_FF 7,
// LM-cut 6 = optimal.
inline task::GroundTask sharedTask() {
  TaskBuilder b;
  b.op("a", {"s"}, {"g1"}, 3);
  b.op("b", {"s"}, {"g2"}, 4);
  b.op("c", {"s"}, {"g1", "g2"}, 6);
  b.init({"s"});
  b.goal({"g1", "g2"});
  return b.task();
}

// A one-passenger elevator whose stops board and serve by conditional effects:
// up, stop-f1 (boards), down, stop-f0 (serves) = 4.
inline task::GroundTask elevatorTask() {
  TaskBuilder b;
  b.op("up", {"at0"}, {"at1", "-at0"});
  b.op("down", {"at1"}, {"at0", "-at1"});
  auto s1 = b.op("stop-f1", {"at1"}, {});
  b.conditional(s1, {"waiting"}, "boarded");
  b.conditional(s1, {"waiting"}, "-waiting");
  auto s0 = b.op("stop-f0", {"at0"}, {});
  b.conditional(s0, {"boarded"}, "served");
  b.conditional(s0, {"boarded"}, "-boarded");
  b.init({"at0", "waiting"});
  b.goal({"served"});
  return b.task();
}

// Negative precondition: unblock (1) then go (1) = 2 beats go-around (5).
inline task::GroundTask blockedTask() {
  TaskBuilder b;
  b.op("unblock", {"blocked"}, {"-blocked"});
  b.op("go", {"!blocked"}, {"g"});
  b.op("go-around", {"blocked"}, {"g"}, 5);
  b.init({"blocked"});
  b.goal({"g"});
  return b.task();
}

// Axioms: d <- a, b (stratum 0); nd <- not d (stratum 1). The goal g, a, not nd needs d:
// seta, setb, finish = 3 (the shortcut through nd deletes a and costs 4 in total).
inline task::GroundTask axiomTask() {
  TaskBuilder b;
  b.fact("d", true);
  b.fact("nd", true);
  b.op("seta", {}, {"a"});
  b.op("setb", {}, {"b"});
  b.op("finish", {"d"}, {"g"});
  b.op("shortcut", {"nd", "a"}, {"g", "-a"}, 1);  // leaves a false: goal needs a again
  b.axiom("d", {"a", "b"}, 0);
  b.axiom("nd", {"!d"}, 1);
  b.init({});
  b.goal({"g", "a", "!nd"});
  return b.task();
}

// Relaxed-reachable but unsolvable: both goals need the single token.
inline task::GroundTask tokenTask() {
  TaskBuilder b;
  b.op("use1", {"token"}, {"-token", "g1"});
  b.op("use2", {"token"}, {"-token", "g2"});
  b.init({"token"});
  b.goal({"g1", "g2"});
  return b.task();
}

// `n` bits to switch on, each on/off at will: 2^n states; finish needs them all.
inline task::GroundTask bitsTask(int n) {
  TaskBuilder b;
  std::vector<std::string> all;
  for (int i = 0; i < n; ++i) {
    std::string bit = "b" + std::to_string(i);
    b.op("on" + std::to_string(i), {"!" + bit}, {bit});
    b.op("off" + std::to_string(i), {bit}, {"-" + bit});
    all.push_back(bit);
  }
  b.op("finish", all, {"done"});
  b.init({});
  b.goal({"done"});
  return b.task();
}

inline std::vector<HandTask> handTasks() {
  return {{"chain", chainTask(), 4},     {"shared", sharedTask(), 6},
          {"elevator", elevatorTask(), 4}, {"blocked", blockedTask(), 2},
          {"axiom", axiomTask(), 3},     {"token", tokenTask(), -1},
          {"bits6", bitsTask(6), 7}};
}

}  // namespace corvid::planners::testing
