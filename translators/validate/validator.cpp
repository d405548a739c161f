#include "translators/validate/validator.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "translators/pddl/parser.hpp"
#include "translators/pddl/universe.hpp"

namespace corvid::validate {

namespace {

using pddl::Effect;
using pddl::Formula;

struct TupleHash {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(x + 1)) * 1099511628211ull;
    return h;
  }
};

using AtomSet = std::unordered_set<std::vector<int>, TupleHash>;
using Binding = std::vector<std::pair<std::string, int>>;

/// Thrown inside an evaluation for a value the task leaves undefined (a missing cost).
struct PlanError {
  std::string message;
};

class Replayer {
 public:
  Replayer(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p), u_(d, &p) {
    for (std::size_t i = 0; i < d.predicates.size(); ++i) predIds_[d.predicates[i].name] = static_cast<int>(i);
    state_.resize(d.predicates.size());
    for (const auto& a : p.init) state_[predIds_.at(a.predicate)].insert(objects(a.args, {}));
    for (const auto& v : p.initValues) {
      if (v.function.predicate == "total-cost") {
        cost_ = v.value;
        continue;
      }
      values_[{v.function.predicate, objects(v.function.args, {})}] = v.value;
    }
    computeStrata();
  }

  ValidationResult run(const std::vector<PlanStep>& steps) {
    ValidationResult r;
    updateDerived();
    for (std::size_t i = 0; i < steps.size(); ++i) {
      std::string why = step(steps[i]);
      if (!why.empty()) {
        r.failedStep = static_cast<int>(i) + 1;
        r.message = steps[i].where.str() + ": Plan failed to execute: step " +
                    std::to_string(i + 1) + " " + steps[i].str() + ": " + why;
        return r;
      }
    }
    Binding none;
    if (!eval(p_.goal, none)) {
      r.message = "Goal not satisfied: " + explain(p_.goal, none);
      return r;
    }
    r.valid = true;
    r.cost = p_.hasMetric ? cost_ : static_cast<double>(steps.size());
    r.message = "Plan valid, cost " + formatCost(r.cost);
    return r;
  }

 private:
  int lookup(const Binding& b, const std::string& name) const {
    for (auto it = b.rbegin(); it != b.rend(); ++it)
      if (it->first == name) return it->second;
    return -1;
  }

  std::vector<int> objects(const std::vector<pddl::Term>& args, const Binding& b) const {
    std::vector<int> out;
    out.reserve(args.size());
    for (const auto& t : args) out.push_back(t.isVariable() ? lookup(b, t.name) : u_.findObject(t.name));
    return out;
  }

  bool holds(const pddl::Atom& a, const Binding& b) const {
    std::vector<int> tup = objects(a.args, b);
    if (a.predicate == "=") return tup[0] == tup[1];
    return state_[predIds_.at(a.predicate)].count(tup) > 0;
  }

  /// Calls `f` for every binding of `vars` over their typed objects until it returns true.
  template <class F>
  bool anyBinding(const std::vector<pddl::TypedName>& vars, std::size_t k, Binding& b, F&& f) const {
    if (k == vars.size()) return f();
    for (int o : u_.objectsOf(vars[k].types)) {
      b.push_back({vars[k].name, o});
      bool done = anyBinding(vars, k + 1, b, f);
      b.pop_back();
      if (done) return true;
    }
    return false;
  }

  bool eval(const Formula& f, Binding& b) const {
    switch (f.kind) {
      case Formula::Kind::kTrue: return true;
      case Formula::Kind::kAtom: return holds(f.atom, b);
      case Formula::Kind::kNot: return !eval(f.children[0], b);
      case Formula::Kind::kAnd:
        for (const auto& c : f.children)
          if (!eval(c, b)) return false;
        return true;
      case Formula::Kind::kOr:
        for (const auto& c : f.children)
          if (eval(c, b)) return true;
        return false;
      case Formula::Kind::kImply: return !eval(f.children[0], b) || eval(f.children[1], b);
      case Formula::Kind::kExists:
        return anyBinding(f.vars, 0, b, [&] { return eval(f.children[0], b); });
      case Formula::Kind::kForall:
        return !anyBinding(f.vars, 0, b, [&] { return !eval(f.children[0], b); });
    }
    return false;
  }

  std::string text(const Formula& f, const Binding& b) const {
    auto list = [&](const char* head) {
      std::string s = std::string("(") + head;
      for (const auto& c : f.children) s += " " + text(c, b);
      return s + ")";
    };
    switch (f.kind) {
      case Formula::Kind::kTrue: return "(and)";
      case Formula::Kind::kAtom: {
        std::string s = "(" + f.atom.predicate;
        for (const auto& t : f.atom.args) {
          int o = t.isVariable() ? lookup(b, t.name) : u_.findObject(t.name);
          s += " " + (o >= 0 ? u_.objectName(o) : t.name);
        }
        return s + ")";
      }
      case Formula::Kind::kNot: return "(not " + text(f.children[0], b) + ")";
      case Formula::Kind::kAnd: return list("and");
      case Formula::Kind::kOr: return list("or");
      case Formula::Kind::kImply: return list("imply");
      case Formula::Kind::kExists:
      case Formula::Kind::kForall: {
        std::string s = f.kind == Formula::Kind::kExists ? "(exists (" : "(forall (";
        for (std::size_t i = 0; i < f.vars.size(); ++i) {
          s += (i ? " " : "") + f.vars[i].name;
          if (!f.vars[i].types.empty()) s += " - " + f.vars[i].types[0];
        }
        Binding inner = b;
        for (const auto& v : f.vars) inner.push_back({v.name, -1});
        return s + ") " + text(f.children[0], inner) + ")";
      }
    }
    return "";
  }

  /// The smallest failing part of a formula that evaluates to false, as text.
  std::string explain(const Formula& f, Binding& b) const {
    switch (f.kind) {
      case Formula::Kind::kAnd:
        for (const auto& c : f.children)
          if (!eval(c, b)) return explain(c, b);
        break;
      case Formula::Kind::kImply: return explain(f.children[1], b);
      case Formula::Kind::kForall: {
        std::string out;
        anyBinding(f.vars, 0, b, [&] {
          if (eval(f.children[0], b)) return false;
          out = explain(f.children[0], b);
          return true;
        });
        if (!out.empty()) return out;
        break;
      }
      default: break;
    }
    return text(f, b);
  }

  /// Polarity-aware dependencies of derived predicates, for the stratified fixpoint.
  void collectDeps(const Formula& f, bool positive, int head, std::vector<std::pair<int, bool>>* out) const {
    switch (f.kind) {
      case Formula::Kind::kAtom:
        if (f.atom.predicate != "=" && d_.isDerived(f.atom.predicate))
          out->push_back({predIds_.at(f.atom.predicate), positive});
        return;
      case Formula::Kind::kNot: collectDeps(f.children[0], !positive, head, out); return;
      case Formula::Kind::kImply:
        collectDeps(f.children[0], !positive, head, out);
        collectDeps(f.children[1], positive, head, out);
        return;
      default:
        for (const auto& c : f.children) collectDeps(c, positive, head, out);
    }
  }

  void computeStrata() {
    const int n = static_cast<int>(d_.predicates.size());
    stratum_.assign(n, 0);
    std::vector<std::vector<std::pair<int, bool>>> deps(d_.derived.size());
    for (std::size_t r = 0; r < d_.derived.size(); ++r)
      collectDeps(d_.derived[r].body, true, predIds_.at(d_.derived[r].predicate), &deps[r]);
    const int limit = static_cast<int>(d_.derived.size()) + 1;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t r = 0; r < d_.derived.size(); ++r) {
        int head = predIds_.at(d_.derived[r].predicate);
        for (auto [pred, positive] : deps[r]) {
          int need = stratum_[pred] + (positive ? 0 : 1);
          if (stratum_[head] >= need) continue;
          stratum_[head] = need;
          changed = true;
          if (need > limit)
            throw InputError(d_.where(d_.derived[r].loc),
                             "derived predicates are not stratifiable: " + d_.derived[r].predicate +
                                 " depends on its own negation");
        }
      }
    }
    for (const auto& r : d_.derived) maxStratum_ = std::max(maxStratum_, stratum_[predIds_.at(r.predicate)]);
  }

  void updateDerived() {
    if (d_.derived.empty()) return;
    for (const auto& r : d_.derived) state_[predIds_.at(r.predicate)].clear();
    for (int s = 0; s <= maxStratum_; ++s) {
      for (bool changed = true; changed;) {
        changed = false;
        for (const auto& r : d_.derived) {
          int pred = predIds_.at(r.predicate);
          if (stratum_[pred] != s) continue;
          Binding b;
          anyBinding(r.params, 0, b, [&] {
            std::vector<int> tup;
            for (const auto& [name, o] : b) tup.push_back(o);
            if (!state_[pred].count(tup) && eval(r.body, b)) {
              state_[pred].insert(tup);
              changed = true;
            }
            return false;
          });
        }
      }
    }
  }

  double value(const pddl::NumericExpr& x, const Binding& b) const {
    if (x.kind == pddl::NumericExpr::Kind::kNumber) return x.value;
    std::vector<int> args = objects(x.function.args, b);
    auto it = values_.find({x.function.predicate, args});
    if (it == values_.end()) {
      std::string s = "(" + x.function.predicate;
      for (int o : args) s += " " + u_.objectName(o);
      throw PlanError{"the value of " + s + ") is undefined"};
    }
    return it->second;
  }

  struct Changes {
    std::vector<std::pair<int, std::vector<int>>> adds, dels;
    double cost = 0;
  };

  void collect(const Effect& e, Binding& b, Changes& c) const {
    switch (e.kind) {
      case Effect::Kind::kAnd:
        for (const auto& x : e.children) collect(x, b, c);
        return;
      case Effect::Kind::kAdd: c.adds.push_back({predIds_.at(e.atom.predicate), objects(e.atom.args, b)}); return;
      case Effect::Kind::kDelete: c.dels.push_back({predIds_.at(e.atom.predicate), objects(e.atom.args, b)}); return;
      case Effect::Kind::kForall:
        anyBinding(e.vars, 0, b, [&] {
          collect(e.children[0], b, c);
          return false;
        });
        return;
      case Effect::Kind::kWhen:
        if (eval(e.condition, b)) collect(e.children[0], b, c);
        return;
      case Effect::Kind::kIncrease:
        // Without the total-cost metric the plan's cost is its length, as for the grounder.
        if (p_.hasMetric) c.cost += value(e.value, b);
        return;
    }
  }

  /// Applies one step; returns "" or why it failed.
  std::string step(const PlanStep& s) {
    const pddl::Action* a = d_.findAction(s.action);
    if (!a) return "unknown action '" + s.action + "'";
    if (s.args.size() != a->params.size())
      return "wrong number of arguments: action " + a->name + " takes " +
             std::to_string(a->params.size()) + ", the plan gives " + std::to_string(s.args.size());
    Binding b;
    for (std::size_t i = 0; i < s.args.size(); ++i) {
      int o = u_.findObject(s.args[i]);
      if (o < 0) return s.argWhere[i].str() + ": unknown object '" + s.args[i] + "'";
      if (!u_.hasType(o, a->params[i].types))
        return s.argWhere[i].str() + ": object " + s.args[i] + " is of type " + u_.describeType(o) +
               ", but parameter " + a->params[i].name + " must be of type " +
               (a->params[i].types.size() == 1 ? a->params[i].types[0] : "(either ...)");
      b.push_back({a->params[i].name, o});
    }
    if (!eval(a->precondition, b)) return "unsatisfied precondition " + explain(a->precondition, b);
    Changes c;
    try {
      collect(a->effect, b, c);
    } catch (const PlanError& e) {
      return e.message;
    }
    for (auto& [pred, tup] : c.dels) state_[pred].erase(tup);
    for (auto& [pred, tup] : c.adds) state_[pred].insert(tup);
    cost_ += c.cost;
    updateDerived();
    return "";
  }

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  pddl::Universe u_;
  std::unordered_map<std::string, int> predIds_;
  std::vector<AtomSet> state_;
  std::map<std::pair<std::string, std::vector<int>>, double> values_;
  std::vector<int> stratum_;
  int maxStratum_ = 0;
  double cost_ = 0;
};

}  // namespace

std::string formatCost(double cost) {
  if (std::fabs(cost - std::round(cost)) < 1e-9 && std::fabs(cost) < 1e15)
    return std::to_string(static_cast<long long>(std::llround(cost)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", cost);
  return buf;
}

ValidationResult validatePlan(const pddl::Domain& domain, const pddl::Problem& problem,
                              const std::vector<PlanStep>& steps) {
  Replayer r(domain, problem);
  return r.run(steps);
}

ValidationResult validatePlanFiles(const std::string& domainPath, const std::string& problemPath,
                                   const std::string& planPath) {
  pddl::Domain d = pddl::parseDomainFile(domainPath);
  pddl::Problem p = pddl::parseProblemFile(problemPath, d);
  std::vector<PlanStep> steps = parsePlanFile(planPath);
  return validatePlan(d, p, steps);
}

}  // namespace corvid::validate
