#include "task_equivalence.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

#include "planners/ipc/plan_matching.hpp"

namespace corvid::testing {
namespace {

std::string lit(const task::GroundTask& t, const task::Literal& l) {
  return (l.negated ? "-" : "+") + t.facts[l.fact].str();
}

std::vector<std::string> lits(const task::GroundTask& t, const std::vector<task::Literal>& ls,
                              const std::set<std::string>& ignored) {
  std::vector<std::string> out;
  for (const auto& l : ls)
    if (!ignored.count(t.facts[l.fact].predicate)) out.push_back(lit(t, l));
  std::sort(out.begin(), out.end());
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + " ";
  return s;
}

std::multiset<std::string> operators(const task::GroundTask& t, const std::set<std::string>& ig) {
  std::multiset<std::string> out;
  for (const auto& o : t.operators) {
    std::ostringstream s;
    s << o.str() << " cost " << o.cost << " pre " << join(lits(t, o.precondition, ig)) << " eff ";
    std::vector<std::string> effs;
    for (const auto& e : o.effects) {
      if (ig.count(t.facts[e.fact].predicate)) continue;
      effs.push_back("[" + join(lits(t, e.condition, ig)) + "]" + (e.del ? "del " : "add ") +
                     t.facts[e.fact].str());
    }
    std::sort(effs.begin(), effs.end());
    s << join(effs);
    out.insert(s.str());
  }
  return out;
}

template <class C>
std::string firstDiff(const C& a, const C& b, const std::string& what) {
  for (const auto& x : a)
    if (!b.count(x)) return what + " only in the first task: " + x;
  for (const auto& x : b)
    if (!a.count(x)) return what + " only in the second task: " + x;
  if (a.size() != b.size()) return what + ": different multiplicities";
  return "";
}

}  // namespace

std::string compareExactly(const task::GroundTask& a, const task::GroundTask& b,
                           const std::set<std::string>& ig) {
  auto facts = [&](const task::GroundTask& t) {
    std::set<std::string> s;
    for (const auto& f : t.facts)
      if (!ig.count(f.predicate)) s.insert(f.str() + (f.derived ? " derived" : ""));
    return s;
  };
  auto init = [&](const task::GroundTask& t) {
    std::set<std::string> s;
    for (auto f : t.init)
      if (!ig.count(t.facts[f].predicate)) s.insert(t.facts[f].str());
    return s;
  };
  auto goal = [&](const task::GroundTask& t) {
    auto v = lits(t, t.goal, ig);
    return std::set<std::string>(v.begin(), v.end());
  };
  auto axioms = [&](const task::GroundTask& t) {
    std::multiset<std::string> s;
    for (const auto& x : t.axioms)
      s.insert(t.facts[x.head].str() + " <- " + join(lits(t, x.body, ig)) + " @" +
               std::to_string(x.stratum));
    return s;
  };
  std::string d;
  if (!(d = firstDiff(facts(a), facts(b), "fact")).empty()) return d;
  if (!(d = firstDiff(init(a), init(b), "initial fact")).empty()) return d;
  if (!(d = firstDiff(goal(a), goal(b), "goal literal")).empty()) return d;
  if (!(d = firstDiff(operators(a, ig), operators(b, ig), "operator")).empty()) return d;
  if (!(d = firstDiff(axioms(a), axioms(b), "axiom")).empty()) return d;
  if (a.hasActionCosts != b.hasActionCosts) return "hasActionCosts differs";
  return "";
}

std::string compareBehaviour(const task::GroundTask& orig, const task::GroundTask& comp,
                             const exporter::ExportedTask& map, bool compareCosts, int maxStates,
                             int* statesChecked, const std::set<std::string>& ignored) {
  using State = std::vector<bool>;
  const exporter::CompatTask& ct = *map.compat;
  std::unordered_map<std::string, int> origFact;
  for (int f = 0; f < orig.numFacts(); ++f) origFact[orig.facts[f].str()] = f;
  auto objectBack = [&](const std::string& o) {
    auto it = ct.objects.find(o);
    return it == ct.objects.end() ? o : it->second;
  };
  // For each compiled fact: kind and the original fact it mirrors (-1: none in the original).
  struct Role {
    exporter::PredicateOrigin::Kind kind;
    int orig;
  };
  std::vector<Role> role(comp.facts.size());
  for (int f = 0; f < comp.numFacts(); ++f) {
    const auto& fact = comp.facts[f];
    auto it = ct.predicates.find(fact.predicate);
    exporter::PredicateOrigin po;
    if (it != ct.predicates.end()) po = it->second;
    else po.predicate = fact.predicate;
    task::Fact back;
    back.predicate = po.predicate;
    for (const auto& a : fact.args) back.args.push_back(objectBack(a));
    auto of = origFact.find(back.str());
    role[f] = {po.kind, of == origFact.end() ? -1 : of->second};
  }
  std::set<int> compInit(comp.init.begin(), comp.init.end());
  auto lift = [&](const State& s) {
    State c(comp.facts.size(), false);
    for (int f = 0; f < comp.numFacts(); ++f) {
      switch (role[f].kind) {
        case exporter::PredicateOrigin::Kind::kSame: c[f] = role[f].orig >= 0 && s[role[f].orig]; break;
        case exporter::PredicateOrigin::Kind::kComplement: c[f] = role[f].orig < 0 || !s[role[f].orig]; break;
        case exporter::PredicateOrigin::Kind::kStatic: c[f] = compInit.count(f) > 0; break;
        case exporter::PredicateOrigin::Kind::kGoal: c[f] = false; break;
      }
    }
    external::evaluateAxioms(comp, c);
    return c;
  };
  auto lower = [&](const State& c, std::string* err) {
    State s(orig.facts.size(), false);
    for (int f = 0; f < comp.numFacts(); ++f) {
      if (role[f].kind != exporter::PredicateOrigin::Kind::kSame || comp.facts[f].derived) continue;
      if (role[f].orig < 0) {
        if (c[f]) *err = "fact " + comp.facts[f].str() + " unknown to the original became true";
        continue;
      }
      s[role[f].orig] = c[f];
    }
    for (int f = 0; f < comp.numFacts(); ++f)
      if (role[f].kind == exporter::PredicateOrigin::Kind::kComplement && role[f].orig >= 0 &&
          c[f] == s[role[f].orig])
        *err = "complement " + comp.facts[f].str() + " out of step";
    external::evaluateAxioms(orig, s);
    return s;
  };
  auto key = [&](const State& s) {
    std::string k;
    for (int f = 0; f < orig.numFacts(); ++f)
      if (!orig.facts[f].derived && s[f] && !ignored.count(orig.facts[f].predicate))
        k += orig.facts[f].str();
    return k;
  };

  State init = external::replayState(orig, {});
  {
    std::string err;
    State c(comp.facts.size(), false);
    for (auto f : comp.init) c[f] = true;
    external::evaluateAxioms(comp, c);
    State back = lower(c, &err);
    if (!err.empty()) return "initial state: " + err;
    if (key(back) != key(init)) return "initial states differ";
  }
  std::deque<State> queue{init};
  std::set<std::string> seen{key(init)};
  int checked = 0;
  while (!queue.empty() && checked < maxStates) {
    State s = queue.front();
    queue.pop_front();
    ++checked;
    std::set<std::string> a, b;
    for (int o = 0; o < orig.numOperators(); ++o) {
      if (!external::holds(orig.operators[o].precondition, s)) continue;
      State n = s;
      external::applyOperator(orig, o, n);
      std::string cost = compareCosts ? " " + std::to_string(orig.operators[o].cost) : "";
      a.insert(orig.operators[o].str() + cost + " -> " + key(n));
      if (seen.insert(key(n)).second) queue.push_back(n);
    }
    State c = lift(s);
    bool auxGoal = false;
    for (int o = 0; o < comp.numOperators(); ++o) {
      const auto& op = comp.operators[o];
      if (!external::holds(op.precondition, c)) continue;
      std::string name;
      std::vector<std::string> args;
      if (!ct.mapStepBack(op.name, op.args, &name, &args)) {
        auxGoal = true;
        continue;
      }
      State n = c;
      external::applyOperator(comp, o, n);
      std::string err;
      State back = lower(n, &err);
      if (!err.empty()) return "after " + op.str() + ": " + err;
      task::Operator shown;
      shown.name = name;
      shown.args = args;
      std::string cost = compareCosts ? " " + std::to_string(op.cost) : "";
      b.insert(shown.str() + cost + " -> " + key(back));
    }
    std::string d = firstDiff(a, b, "transition (original vs exported) in state {" + key(s) + "}");
    if (!d.empty()) return d;
    bool g1 = external::holds(orig.goal, s);
    bool g2 = external::holds(comp.goal, c) || auxGoal;
    if (g1 != g2) return "goal differs in state {" + key(s) + "}";
  }
  if (statesChecked) *statesChecked = checked;
  return "";
}

}  // namespace corvid::testing
