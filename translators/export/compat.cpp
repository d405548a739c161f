#include "translators/export/compat.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "common/diagnostics.hpp"
#include "translators/export/pddl_writer.hpp"
#include "translators/pddl/universe.hpp"

namespace corvid::exporter {
namespace {

using pddl::Effect;
using pddl::Formula;

/// A lifted literal; args are variables ("?x") or object names. Predicate "=" is equality.
struct Lit {
  std::string pred;
  std::vector<std::string> args;
  bool neg = false;
  bool operator<(const Lit& o) const {
    return std::tie(pred, args, neg) < std::tie(o.pred, o.args, o.neg);
  }
  bool operator==(const Lit& o) const { return pred == o.pred && args == o.args && neg == o.neg; }
  bool sameAtom(const Lit& o) const { return pred == o.pred && args == o.args; }
};
using Conj = std::vector<Lit>;  // sorted, unique
using Dnf = std::vector<Conj>;
using Subst = std::unordered_map<std::string, std::string>;

struct CondEffect {
  Conj cond;
  Lit atom;  // neg = delete
};

struct CostEffect {
  Conj cond;
  pddl::NumericExpr value;
};

bool isVar(const std::string& s) { return !s.empty() && s[0] == '?'; }

[[noreturn]] void unsupported(const std::string& file, const pddl::Loc& loc, const std::string& what) {
  throw InputError(SourceLocation{file, loc.line, loc.column}, what, ExitCode::kUnsupported);
}

/// Normalises a conjunction: sorted, deduplicated, equality between objects folded.
/// Returns false when it is contradictory.
bool normalise(Conj& c) {
  Conj out;
  for (auto& l : c) {
    if (l.pred == "=" && l.args.size() == 2) {
      const auto& a = l.args[0];
      const auto& b = l.args[1];
      if (a == b) {
        if (l.neg) return false;
        continue;
      }
      if (!isVar(a) && !isVar(b)) {
        if (!l.neg) return false;
        continue;
      }
    }
    out.push_back(l);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  for (std::size_t i = 0; i + 1 < out.size(); ++i)
    if (out[i].sameAtom(out[i + 1])) return false;
  c = std::move(out);
  return true;
}

class Compiler {
 public:
  Compiler(const pddl::Domain& d, const pddl::Problem& p, const CompatOptions& o)
      : d_(d), p_(p), o_(o), u_(d, &p) {}

  CompatTask run();

 private:
  std::string subst(const std::string& name, const Subst& s) const {
    auto it = s.find(name);
    return it == s.end() ? name : it->second;
  }
  Lit literal(const pddl::Atom& a, bool neg, const Subst& s) const {
    Lit l;
    l.pred = a.predicate;
    for (const auto& t : a.args) l.args.push_back(subst(t.name, s));
    l.neg = neg;
    return l;
  }
  void checkSize(std::size_t n, const pddl::Loc& loc) const {
    if (n > static_cast<std::size_t>(o_.maxVariantsPerAction) * 16)
      unsupported(d_.file, loc,
                  "the disjunctive normal form here has more than " +
                      std::to_string(o_.maxVariantsPerAction * 16) +
                      " disjuncts; use a planner that reads the original PDDL");
  }
  Dnf product(const Dnf& a, const Dnf& b, const pddl::Loc& loc) const {
    Dnf out;
    for (const auto& x : a)
      for (const auto& y : b) {
        Conj c = x;
        c.insert(c.end(), y.begin(), y.end());
        if (normalise(c)) out.push_back(std::move(c));
        checkSize(out.size(), loc);
      }
    return out;
  }
  void instantiate(const std::vector<pddl::TypedName>& vars, std::size_t k, Subst& s,
                   const std::function<void(const Subst&)>& f) const {
    if (k == vars.size()) {
      f(s);
      return;
    }
    for (int obj : u_.objectsOf(vars[k].types)) {
      s[vars[k].name] = u_.objectName(obj);
      if (!constantNames_.count(u_.objectName(obj))) usesProblemObjects_ = true;
      instantiate(vars, k + 1, s, f);
    }
    s.erase(vars[k].name);
  }
  Dnf dnf(const Formula& f, const Subst& s, bool negate) const;
  void flatten(const Effect& e, const Subst& s, const Conj& cond, std::vector<CondEffect>& out,
               std::vector<CostEffect>& costs) const;

  std::string freshPredicate(const std::string& base) {
    std::string n = base;
    for (int k = 2; usedPredicateNames_.count(n); ++k) n = base + "-" + std::to_string(k);
    usedPredicateNames_.insert(n);
    return n;
  }
  std::string freshAction(const std::string& base) {
    std::string n = base;
    for (int k = 2; usedActionNames_.count(n); ++k) n = base + "-v" + std::to_string(k);
    usedActionNames_.insert(n);
    return n;
  }
  std::string typePredicate(const std::vector<std::string>& types);
  std::string complementOf(const std::string& pred);

  struct Variant {
    Conj pre;
    std::vector<CondEffect> effects;  // unconditional after splitting
  };
  void splitConditional(const Conj& pre, const std::vector<CondEffect>& effs,
                        std::vector<Variant>& out, const pddl::Action& a);
  void splitClashes(Variant v, std::vector<Variant>& out, const pddl::Action& a);

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  CompatOptions o_;
  pddl::Universe u_;
  std::set<std::string> usedPredicateNames_, usedActionNames_;
  std::map<std::vector<std::string>, std::string> typePreds_;
  std::map<std::string, std::string> complements_;  // original -> complement name
  std::string eqPred_, neqPred_;
  bool typesToPredicates_ = false;
  std::set<std::string> constantNames_;
  mutable bool usesProblemObjects_ = false;  // quantifier expansion put objects into actions
  CompatTask out_;
};

Dnf Compiler::dnf(const Formula& f, const Subst& s, bool negate) const {
  switch (f.kind) {
    case Formula::Kind::kTrue: return negate ? Dnf{} : Dnf{Conj{}};
    case Formula::Kind::kAtom: {
      Conj c{literal(f.atom, negate, s)};
      if (!normalise(c)) return Dnf{};
      return Dnf{c};
    }
    case Formula::Kind::kNot: return dnf(f.children.at(0), s, !negate);
    case Formula::Kind::kAnd:
    case Formula::Kind::kOr: {
      bool conj = (f.kind == Formula::Kind::kAnd) != negate;
      Dnf acc = conj ? Dnf{Conj{}} : Dnf{};
      for (const auto& c : f.children) {
        Dnf d = dnf(c, s, negate);
        if (conj) {
          acc = product(acc, d, f.loc);
        } else {
          acc.insert(acc.end(), d.begin(), d.end());
          checkSize(acc.size(), f.loc);
        }
      }
      return acc;
    }
    case Formula::Kind::kImply: {
      if (!negate) {
        Dnf a = dnf(f.children.at(0), s, true);
        Dnf b = dnf(f.children.at(1), s, false);
        a.insert(a.end(), b.begin(), b.end());
        return a;
      }
      return product(dnf(f.children.at(0), s, false), dnf(f.children.at(1), s, true), f.loc);
    }
    case Formula::Kind::kExists:
    case Formula::Kind::kForall: {
      bool conj = (f.kind == Formula::Kind::kForall) != negate;
      Dnf acc = conj ? Dnf{Conj{}} : Dnf{};
      Subst inner = s;
      instantiate(f.vars, 0, inner, [&](const Subst& si) {
        Dnf d = dnf(f.children.at(0), si, negate);
        if (conj) {
          acc = product(acc, d, f.loc);
        } else {
          acc.insert(acc.end(), d.begin(), d.end());
          checkSize(acc.size(), f.loc);
        }
      });
      return acc;
    }
  }
  return Dnf{Conj{}};
}

void Compiler::flatten(const Effect& e, const Subst& s, const Conj& cond,
                       std::vector<CondEffect>& out, std::vector<CostEffect>& costs) const {
  switch (e.kind) {
    case Effect::Kind::kAnd:
      for (const auto& c : e.children) flatten(c, s, cond, out, costs);
      return;
    case Effect::Kind::kAdd:
    case Effect::Kind::kDelete:
      out.push_back({cond, literal(e.atom, e.kind == Effect::Kind::kDelete, s)});
      return;
    case Effect::Kind::kForall: {
      Subst inner = s;
      instantiate(e.vars, 0, inner,
                  [&](const Subst& si) { flatten(e.children.at(0), si, cond, out, costs); });
      return;
    }
    case Effect::Kind::kWhen:
      for (auto c : dnf(e.condition, s, false)) {
        c.insert(c.end(), cond.begin(), cond.end());
        if (normalise(c)) flatten(e.children.at(0), s, c, out, costs);
      }
      return;
    case Effect::Kind::kIncrease: {
      CostEffect ce{cond, e.value};
      for (auto& t : ce.value.function.args) t.name = subst(t.name, s);
      costs.push_back(ce);
      return;
    }
  }
}

std::string Compiler::typePredicate(const std::vector<std::string>& types) {
  auto it = typePreds_.find(types);
  if (it != typePreds_.end()) return it->second;
  std::string base = "is";
  for (const auto& t : types) base += "-" + t;
  std::string n = freshPredicate(base);
  typePreds_[types] = n;
  return n;
}

std::string Compiler::complementOf(const std::string& pred) {
  auto it = complements_.find(pred);
  if (it != complements_.end()) return it->second;
  std::string n = freshPredicate("not-" + pred);
  complements_[pred] = n;
  return n;
}

void Compiler::splitConditional(const Conj& pre, const std::vector<CondEffect>& effs,
                                std::vector<Variant>& out, const pddl::Action& a) {
  // Group conditional effects by condition, then decide each group: fires or fails.
  std::vector<CondEffect> fixed;
  std::vector<std::pair<Conj, std::vector<CondEffect>>> groups;
  for (const auto& e : effs) {
    if (e.cond.empty()) {
      fixed.push_back(e);
      continue;
    }
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& x) { return x.first == e.cond; });
    if (g == groups.end()) groups.push_back({e.cond, {}}), g = groups.end() - 1;
    g->second.push_back(e);
  }
  std::function<void(std::size_t, Conj, std::vector<CondEffect>)> rec =
      [&](std::size_t k, Conj p, std::vector<CondEffect> eff) {
        if (static_cast<int>(out.size()) > o_.maxVariantsPerAction)
          unsupported(d_.file, a.loc,
                      "compiling the conditional effects of action '" + a.name +
                          "' needs more than " + std::to_string(o_.maxVariantsPerAction) +
                          " copies; use a planner that supports conditional effects");
        if (k == groups.size()) {
          Variant v{p, eff};
          for (auto& e : v.effects) e.cond.clear();
          out.push_back(std::move(v));
          return;
        }
        const Conj& c = groups[k].first;
        bool implied = std::includes(p.begin(), p.end(), c.begin(), c.end());
        Conj fire = p;
        fire.insert(fire.end(), c.begin(), c.end());
        if (normalise(fire)) {
          auto e2 = eff;
          e2.insert(e2.end(), groups[k].second.begin(), groups[k].second.end());
          rec(k + 1, fire, e2);
        }
        if (implied) return;
        // Fails: some literal of the condition is false. Overlapping cases are sound.
        for (const auto& l : c) {
          Conj fail = p;
          Lit nl = l;
          nl.neg = !nl.neg;
          fail.push_back(nl);
          if (normalise(fail)) rec(k + 1, fail, eff);
        }
      };
  rec(0, pre, fixed);
}

void Compiler::splitClashes(Variant v, std::vector<Variant>& out, const pddl::Action& a) {
  auto has = [&](const Lit& l) { return std::binary_search(v.pre.begin(), v.pre.end(), l); };
  for (std::size_t i = 0; i < v.effects.size(); ++i) {
    const Lit& add = v.effects[i].atom;
    if (add.neg) continue;
    for (std::size_t j = 0; j < v.effects.size(); ++j) {
      const Lit& del = v.effects[j].atom;
      if (!del.neg || del.pred != add.pred || del.args.size() != add.args.size()) continue;
      if (!o_.stripsProfile && !complements_.count(add.pred) && add.args != del.args) continue;
      std::vector<std::size_t> differ;
      bool unifiable = true, separated = false;
      for (std::size_t k = 0; k < add.args.size(); ++k) {
        const auto& x = add.args[k];
        const auto& y = del.args[k];
        if (x == y) continue;
        if (!isVar(x) && !isVar(y)) unifiable = false;
        Lit ne{"=", {std::min(x, y), std::max(x, y)}, true};
        if (has(ne)) separated = true;
        differ.push_back(k);
      }
      if (!unifiable || separated) continue;
      bool allEqual = true;
      for (auto k : differ) {
        const auto& x = add.args[k];
        const auto& y = del.args[k];
        if (!has(Lit{"=", {std::min(x, y), std::max(x, y)}, false})) allEqual = false;
      }
      if (allEqual) {
        // The atoms coincide: the add wins, the delete goes.
        v.effects.erase(v.effects.begin() + static_cast<long>(j));
        splitClashes(std::move(v), out, a);
        return;
      }
      Variant same = v;
      for (auto k : differ) {
        const auto& x = add.args[k];
        const auto& y = del.args[k];
        same.pre.push_back(Lit{"=", {std::min(x, y), std::max(x, y)}, false});
      }
      if (normalise(same.pre)) splitClashes(std::move(same), out, a);
      for (auto k : differ) {
        Variant other = v;
        const auto& x = add.args[k];
        const auto& y = del.args[k];
        other.pre.push_back(Lit{"=", {std::min(x, y), std::max(x, y)}, true});
        if (normalise(other.pre)) splitClashes(std::move(other), out, a);
      }
      return;
    }
  }
  if (static_cast<int>(out.size()) >= o_.maxVariantsPerAction * 4)
    unsupported(d_.file, a.loc,
                "separating the add and delete effects of action '" + a.name +
                    "' needs too many copies");
  out.push_back(std::move(v));
}

std::string sanitizeBase(const std::string& name) {
  std::string s;
  for (char c : name) {
    char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if ((l >= 'a' && l <= 'z') || (l >= '0' && l <= '9')) s += l;
  }
  if (s.empty()) s = "x";
  if (s.rfind("and", 0) == 0 || s.rfind("not", 0) == 0 || (s[0] >= '0' && s[0] <= '9'))
    s = "n" + s;
  return s;
}

struct Renamer {
  std::unordered_map<std::string, std::string> to;
  std::unordered_set<std::string> used;
  std::string operator()(const std::string& name) {
    if (name == "object") return name;
    auto it = to.find(name);
    if (it != to.end()) return it->second;
    std::string base = sanitizeBase(name);
    std::string n = base;
    for (int k = 2; used.count(n) || n == "object"; ++k) n = base + std::to_string(k);
    used.insert(n);
    to[name] = n;
    return n;
  }
};

pddl::Atom toAtom(const Lit& l) {
  pddl::Atom a;
  a.predicate = l.pred;
  for (const auto& x : l.args) a.args.push_back(pddl::Term{x, {}});
  return a;
}

Formula toFormula(const Conj& c) {
  Formula f;
  f.kind = Formula::Kind::kAnd;
  for (const auto& l : c) {
    Formula a;
    a.kind = Formula::Kind::kAtom;
    a.atom = toAtom(l);
    if (l.neg) {
      Formula n;
      n.kind = Formula::Kind::kNot;
      n.children.push_back(a);
      f.children.push_back(n);
    } else {
      f.children.push_back(a);
    }
  }
  if (f.children.empty()) return Formula{};
  return f;
}

CompatTask Compiler::run() {
  out_.stripsProfile = o_.stripsProfile;
  if (o_.stripsProfile && !d_.derived.empty())
    unsupported(d_.file, d_.derived.front().loc,
                "derived predicates cannot be compiled for the strips planner");
  if (!d_.derived.empty())
    out_.warnings.push_back("derived predicates are kept: the planner must support them");
  for (const auto& c : d_.constants) constantNames_.insert(c.name);
  for (const auto& p : d_.predicates) usedPredicateNames_.insert(p.name);
  for (const auto& a : d_.actions) usedActionNames_.insert(a.name);

  auto hasEither = [](const std::vector<pddl::TypedName>& v) {
    for (const auto& t : v)
      if (t.types.size() > 1) return true;
    return false;
  };
  typesToPredicates_ = o_.stripsProfile || hasEither(d_.constants) || hasEither(p_.objects);
  for (const auto& a : d_.actions) typesToPredicates_ = typesToPredicates_ || hasEither(a.params);
  for (const auto& p : d_.predicates) typesToPredicates_ = typesToPredicates_ || hasEither(p.params);

  bool anyCost = false;
  pddl::Domain& od = out_.domain;
  od.file = d_.file;
  od.name = d_.name;
  if (!typesToPredicates_) {
    od.types = d_.types;
    od.constants = d_.constants;
  }
  std::vector<pddl::Action> actions;
  std::set<std::string> negUsed;      // predicates appearing negatively
  bool usesEq = false, usesNeq = false;

  struct Built {
    pddl::Action action;
    Conj pre;
    std::vector<CondEffect> effects;
    std::vector<CostEffect> costs;
    std::string origin;
    int numParams;
  };
  std::vector<Built> built;
  struct Pending {
    const pddl::Action* action;
    std::vector<Variant> variants;
    std::vector<CostEffect> costs;
  };
  std::vector<Pending> pending;

  for (const auto& a : d_.actions) {
    Dnf pre = dnf(a.precondition, {}, false);
    std::vector<CondEffect> effs;
    std::vector<CostEffect> costs;
    flatten(a.effect, {}, {}, effs, costs);
    for (const auto& c : costs) {
      anyCost = true;
      if (!c.cond.empty() && o_.keepCosts)
        unsupported(d_.file, a.loc, "conditional action costs in action '" + a.name + "'");
    }
    std::vector<Variant> variants;
    for (const auto& conj : pre) splitConditional(conj, effs, variants, a);
    pending.push_back({&a, std::move(variants), std::move(costs)});
  }
  // Goal.
  Dnf goal = dnf(p_.goal, {}, false);

  auto noteLits = [&](const Conj& c) {
    for (const auto& l : c) {
      if (l.pred == "=") (l.neg ? usesNeq : usesEq) = true;
      else if (l.neg) {
        if (d_.isDerived(l.pred)) {
          if (o_.stripsProfile)
            unsupported(d_.file, d_.loc, "negated derived predicate '" + l.pred + "'");
          continue;
        }
        negUsed.insert(l.pred);
      }
    }
  };
  for (const auto& pa : pending)
    for (const auto& v : pa.variants) noteLits(v.pre);
  for (const auto& c : goal) noteLits(c);
  for (const auto& p : negUsed) complementOf(p);

  for (auto& pa : pending) {
    const pddl::Action& a = *pa.action;
    std::vector<Variant> variants;
    for (auto& v : pa.variants) splitClashes(std::move(v), variants, a);
    const auto& costs = pa.costs;
    bool first = true;
    for (auto& v : variants) {
      // Drop effects that repeat, and deletes overridden by an identical add.
      std::vector<CondEffect> kept;
      for (const auto& e : v.effects) {
        bool dup = false;
        for (const auto& k : kept) dup = dup || k.atom == e.atom;
        if (dup) continue;
        if (e.atom.neg) {
          Lit pos = e.atom;
          pos.neg = false;
          bool overridden = false;
          for (const auto& f : v.effects) overridden = overridden || f.atom == pos;
          if (overridden) continue;
        }
        kept.push_back(e);
      }
      Built b;
      b.action.name = first ? a.name : freshAction(a.name);
      b.action.loc = a.loc;
      b.action.params = a.params;
      b.pre = v.pre;
      b.effects = kept;
      b.costs = costs;
      b.origin = a.name;
      b.numParams = static_cast<int>(a.params.size());
      first = false;
      built.push_back(std::move(b));
    }
  }

  for (const auto& b : built) noteLits(b.pre);
  if (usesEq) eqPred_ = freshPredicate("eq");
  if (usesNeq) neqPred_ = freshPredicate("neq");
  if (anyCost && !o_.keepCosts)
    out_.warnings.push_back("action costs dropped: plans of the exported task minimise length");

  // Rewrites a conjunction: equality to static predicates, negations to complements.
  auto rewrite = [&](const Conj& c) {
    Conj r;
    for (const auto& l : c) {
      if (l.pred == "=") {
        r.push_back(Lit{l.neg ? neqPred_ : eqPred_, l.args, false});
      } else if (l.neg && complements_.count(l.pred)) {
        r.push_back(Lit{complements_[l.pred], l.args, false});
      } else {
        r.push_back(l);
      }
    }
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  };

  // Predicates.
  for (const auto& p : d_.predicates) {
    pddl::PredicateDecl decl = p;
    if (typesToPredicates_)
      for (auto& t : decl.params) t.types.clear();
    od.predicates.push_back(decl);
    out_.predicates[p.name] = {PredicateOrigin::Kind::kSame, p.name};
    if (complements_.count(p.name)) {
      pddl::PredicateDecl c = decl;
      c.name = complements_[p.name];
      od.predicates.push_back(c);
      out_.predicates[c.name] = {PredicateOrigin::Kind::kComplement, p.name};
    }
  }
  auto addStatic = [&](const std::string& name, int arity) {
    pddl::PredicateDecl decl;
    decl.name = name;
    for (int i = 0; i < arity; ++i) decl.params.push_back({"?x" + std::to_string(i), {}, {}});
    od.predicates.push_back(decl);
    out_.predicates[name] = {PredicateOrigin::Kind::kStatic, ""};
  };
  if (usesEq) addStatic(eqPred_, 2);
  if (usesNeq) addStatic(neqPred_, 2);
  if (!typesToPredicates_) od.functions = o_.keepCosts ? d_.functions : std::vector<pddl::FunctionDecl>{};
  if (typesToPredicates_ && o_.keepCosts) od.functions = d_.functions;
  od.derived = d_.derived;

  pddl::Problem& op = out_.problem;
  op.file = p_.file;
  op.name = p_.name;
  op.domainName = d_.name;
  op.init = p_.init;

  // Constants used inside actions become parameters in the strips profile.
  std::map<std::string, std::string> constPred;
  const std::string trueName = o_.stripsProfile ? freshPredicate("true") : "";
  bool trueUsed = false;

  for (auto& b : built) {
    Conj pre = rewrite(b.pre);
    std::vector<Lit> adds, dels;
    for (const auto& e : b.effects) {
      Lit pos = e.atom;
      pos.neg = false;
      (e.atom.neg ? dels : adds).push_back(pos);
      if (complements_.count(pos.pred)) {
        Lit c{complements_[pos.pred], pos.args, false};
        (e.atom.neg ? adds : dels).push_back(c);
      }
    }
    auto& act = b.action;
    if (typesToPredicates_) {
      for (auto& prm : act.params) {
        if (!prm.types.empty() && !(prm.types.size() == 1 && prm.types[0] == "object"))
          pre.push_back(Lit{typePredicate(prm.types), {prm.name}, false});
        prm.types = o_.stripsProfile ? std::vector<std::string>{"object"} : std::vector<std::string>{};
      }
    }
    if (o_.stripsProfile) {
      std::map<std::string, std::string> constVar;
      auto fix = [&](Lit& l) {
        for (auto& x : l.args) {
          if (isVar(x)) continue;
          auto it = constVar.find(x);
          if (it == constVar.end()) {
            std::string v = "?c" + std::to_string(constVar.size());
            while (std::any_of(act.params.begin(), act.params.end(),
                               [&](const pddl::TypedName& t) { return t.name == v; }))
              v += "x";
            it = constVar.emplace(x, v).first;
            act.params.push_back({v, {"object"}, {}});
          }
          x = it->second;
        }
      };
      for (auto& l : pre) fix(l);
      for (auto& l : adds) fix(l);
      for (auto& l : dels) fix(l);
      for (const auto& cv : constVar) {
        auto it = constPred.find(cv.first);
        if (it == constPred.end()) {
          it = constPred.emplace(cv.first, freshPredicate("is-" + cv.first)).first;
          addStatic(it->second, 1);
          op.init.push_back(toAtom(Lit{it->second, {cv.first}, false}));
        }
        pre.push_back(Lit{it->second, {cv.second}, false});
      }
      if (act.params.empty()) act.params.push_back({"?d", {"object"}, {}});
      if (pre.empty() || std::none_of(pre.begin(), pre.end(), [](const Lit& l) { return !l.neg; }))
        pre.push_back(Lit{trueName, {}, false}), trueUsed = true;
      if (adds.empty()) adds.push_back(Lit{trueName, {}, false}), trueUsed = true;
    }
    std::stable_sort(pre.begin(), pre.end(), [](const Lit& x, const Lit& y) { return !x.neg && y.neg; });
    act.precondition = toFormula(pre);
    Effect eff;
    eff.kind = Effect::Kind::kAnd;
    for (const auto& l : adds) {
      Effect e;
      e.kind = Effect::Kind::kAdd;
      e.atom = toAtom(l);
      eff.children.push_back(e);
    }
    for (const auto& l : dels) {
      Effect e;
      e.kind = Effect::Kind::kDelete;
      e.atom = toAtom(l);
      eff.children.push_back(e);
    }
    if (o_.keepCosts)
      for (const auto& c : b.costs) {
        Effect e;
        e.kind = Effect::Kind::kIncrease;
        e.atom.predicate = "total-cost";
        e.value = c.value;
        eff.children.push_back(e);
      }
    act.effect = eff;
    od.actions.push_back(act);
    out_.actions[act.name] = {b.origin, b.numParams, false};
  }
  if (trueUsed) {
    addStatic(trueName, 0);
    op.init.push_back(toAtom(Lit{trueName, {}, false}));
  }

  // Goal: a conjunction, or auxiliary actions reaching a goal fact.
  if (goal.empty()) {
    // Unsatisfiable goal: a goal fact that nothing adds.
    std::string g = freshPredicate("goal-reached");
    addStatic(g, 0);
    out_.predicates[g].kind = PredicateOrigin::Kind::kGoal;
    op.goal = toFormula(Conj{Lit{g, {}, false}});
  } else if (goal.size() == 1) {
    op.goal = toFormula(rewrite(goal[0]));
  } else {
    std::string g = freshPredicate("goal-reached");
    addStatic(g, 0);
    out_.predicates[g].kind = PredicateOrigin::Kind::kGoal;
    for (const auto& c : goal) {
      pddl::Action act;
      act.name = freshAction("reach-goal");
      Conj pre = rewrite(c);
      if (o_.stripsProfile) {
        act.params.push_back({"?d", {"object"}, {}});
        pre.push_back(Lit{trueName.empty() ? "true" : trueName, {}, false});
        if (!trueUsed) {
          trueUsed = true;
          addStatic(trueName, 0);
          op.init.push_back(toAtom(Lit{trueName, {}, false}));
        }
      }
      act.precondition = toFormula(pre);
      act.effect.kind = Effect::Kind::kAnd;
      Effect e;
      e.kind = Effect::Kind::kAdd;
      e.atom = toAtom(Lit{g, {}, false});
      act.effect.children.push_back(e);
      od.actions.push_back(act);
      out_.actions[act.name] = {"", 0, true};
    }
    op.goal = toFormula(Conj{Lit{g, {}, false}});
  }

  // Objects and static facts.
  std::vector<std::string> objectNames;
  for (int i = 0; i < u_.numObjects(); ++i) objectNames.push_back(u_.objectName(i));
  if (typesToPredicates_) {
    std::set<std::string> constants;
    if (!o_.stripsProfile)
      for (const auto& c : d_.constants) {
        constants.insert(c.name);
        od.constants.push_back({c.name, {}, c.loc});
      }
    for (const auto& n : objectNames)
      if (!constants.count(n))
        op.objects.push_back({n, o_.stripsProfile ? std::vector<std::string>{"object"} : std::vector<std::string>{}, {}});
  } else {
    op.objects = p_.objects;
  }
  long long budget = o_.maxInitFacts;
  auto push = [&](const std::string& pred, std::vector<std::string> args) {
    if (--budget < 0)
      unsupported(p_.file, p_.loc, "the compiled initial state would exceed " +
                                       std::to_string(o_.maxInitFacts) + " facts");
    Lit l{pred, std::move(args), false};
    op.init.push_back(toAtom(l));
  };
  for (const auto& tp : typePreds_) {
    addStatic(tp.second, 1);
    for (int obj : u_.objectsOf(tp.first)) push(tp.second, {u_.objectName(obj)});
  }
  if (usesEq)
    for (const auto& n : objectNames) push(eqPred_, {n, n});
  if (usesNeq)
    for (const auto& a : objectNames)
      for (const auto& b : objectNames)
        if (a != b) push(neqPred_, {a, b});
  std::set<std::vector<std::string>> initSet;
  for (const auto& a : p_.init) {
    std::vector<std::string> key{a.predicate};
    for (const auto& t : a.args) key.push_back(t.name);
    initSet.insert(key);
  }
  for (const auto& c : complements_) {
    const pddl::PredicateDecl* decl = d_.findPredicate(c.first);
    std::vector<std::string> tuple;
    std::function<void(std::size_t)> rec = [&](std::size_t k) {
      if (k == decl->params.size()) {
        std::vector<std::string> key{c.first};
        key.insert(key.end(), tuple.begin(), tuple.end());
        if (!initSet.count(key)) push(c.second, tuple);
        return;
      }
      for (int obj : u_.objectsOf(decl->params[k].types)) {
        tuple.push_back(u_.objectName(obj));
        rec(k + 1);
        tuple.pop_back();
      }
    };
    rec(0);
  }
  if (o_.keepCosts) {
    op.initValues = p_.initValues;
    op.hasMetric = p_.hasMetric;
    op.metric = p_.metric;
  }
  if (o_.stripsProfile) {
    // The planner only knows objects that occur in the initial state or the goal.
    std::set<std::string> seen;
    for (const auto& a : op.init)
      for (const auto& t : a.args) seen.insert(t.name);
    std::string objPred;
    for (const auto& n : objectNames)
      if (!seen.count(n)) {
        if (objPred.empty()) {
          objPred = freshPredicate("isobject");
          addStatic(objPred, 1);
        }
        push(objPred, {n});
      }
  }
  if (usesProblemObjects_ && !o_.stripsProfile) {
    // Expanded quantifiers name problem objects inside actions: the domain declares them.
    for (const auto& obj : op.objects)
      if (std::none_of(od.constants.begin(), od.constants.end(),
                       [&](const pddl::TypedName& k) { return k.name == obj.name; }))
        od.constants.push_back(obj);
    op.objects.clear();
  }
  for (const auto& n : objectNames) out_.objects[n] = n;
  return out_;
}

/// Renames every name of the task for the strips planner and updates the maps.
void renameForStrips(CompatTask& t) {
  Renamer preds, acts, objs, vars;
  for (const auto& n : t.objects) objs(n.first);
  auto atom = [&](pddl::Atom& a) {
    a.predicate = preds(a.predicate);
    for (auto& x : a.args) x.name = isVar(x.name) ? "?" + vars(x.name.substr(1)) : objs(x.name);
  };
  std::function<void(Formula&)> formula = [&](Formula& f) {
    if (f.kind == Formula::Kind::kAtom) atom(f.atom);
    for (auto& c : f.children) formula(c);
  };
  std::function<void(Effect&)> effect = [&](Effect& e) {
    if (e.kind == Effect::Kind::kAdd || e.kind == Effect::Kind::kDelete) atom(e.atom);
    for (auto& c : e.children) effect(c);
  };
  auto& d = t.domain;
  d.name = sanitizeBase(d.name);
  for (auto& p : d.predicates) {
    p.name = preds(p.name);
    for (auto& x : p.params) x.name = "?" + vars(x.name.substr(1));
  }
  std::map<std::string, ActionOrigin> actions;
  for (auto& a : d.actions) {
    std::string old = a.name;
    a.name = acts(a.name);
    actions[a.name] = t.actions[old];
    for (auto& x : a.params) x.name = "?" + vars(x.name.substr(1));
    formula(a.precondition);
    effect(a.effect);
  }
  t.actions = actions;
  std::map<std::string, PredicateOrigin> predicates;
  for (const auto& p : t.predicates) predicates[preds(p.first)] = p.second;
  t.predicates = predicates;
  auto& p = t.problem;
  p.name = sanitizeBase(p.name);
  p.domainName = d.name;
  for (auto& o : p.objects) o.name = objs(o.name);
  for (auto& a : p.init) atom(a);
  formula(p.goal);
  std::map<std::string, std::string> objects;
  for (const auto& o : t.objects) objects[objs(o.first)] = o.second;
  t.objects = objects;
}

}  // namespace

bool CompatTask::mapStepBack(const std::string& name, const std::vector<std::string>& args,
                             std::string* origName, std::vector<std::string>* origArgs) const {
  auto it = actions.find(name);
  if (it == actions.end()) {
    *origName = name;
    *origArgs = args;
  } else {
    if (it->second.auxiliary) return false;
    *origName = it->second.action;
    origArgs->assign(args.begin(),
                     args.begin() + std::min<std::size_t>(args.size(), it->second.numParams));
  }
  for (auto& a : *origArgs) {
    auto o = objects.find(a);
    if (o != objects.end()) a = o->second;
  }
  return true;
}

CompatTask compileCompat(const pddl::Domain& domain, const pddl::Problem& problem,
                         const CompatOptions& options) {
  CompatTask t = Compiler(domain, problem, options).run();
  if (options.stripsProfile) renameForStrips(t);
  return t;
}

std::string writeCompatDomain(const CompatTask& t) {
  WriteStyle style;
  style.groupTypedLists = !t.stripsProfile;
  std::vector<std::string> req = usedRequirements(t.domain);
  if (t.stripsProfile) req = {":strips", ":typing"};
  return writeDomain(t.domain, req, style);
}

std::string writeCompatProblem(const CompatTask& t) {
  WriteStyle style;
  style.groupTypedLists = !t.stripsProfile;
  return writeProblem(t.problem, {}, style);
}

}  // namespace corvid::exporter
