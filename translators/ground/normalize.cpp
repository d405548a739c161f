#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

#include "translators/ground/normal_task.hpp"

namespace corvid::ground {

namespace {

using pddl::Formula;
using pddl::Loc;

/// A formula in negation normal form over interned predicates and numbered variables.
struct NF {
  enum class K { kTrue, kFalse, kLit, kAnd, kOr, kExists, kForall };
  K k = K::kTrue;
  NLiteral lit;
  std::vector<NF> ch;
  std::vector<int> vars;
};

struct Conj {
  std::vector<int> vars;
  std::vector<NLiteral> lits;
};

/// Disjunctions inside conjunctions are multiplied out while the number of disjuncts stays
/// below this; beyond it they become auxiliary derived predicates (no exponential blow-up).
constexpr std::size_t kMaxDisjuncts = 32;

using Scope = std::vector<std::pair<std::string, int>>;

class Normalizer {
 public:
  Normalizer(const pddl::Domain& d, const pddl::Problem& p, const pddl::Universe& u, NormalTask& t)
      : d_(d), p_(p), u_(u), t_(t) {
    t_.predicates.push_back({"=", 2, false, false, {}, d.file});
    for (const auto& pr : d.predicates) {
      predIds_[pr.name] = static_cast<int>(t_.predicates.size());
      t_.predicates.push_back({pr.name, static_cast<int>(pr.params.size()), d.isDerived(pr.name),
                               false, pr.loc, d.file});
    }
    // Errors about a derived predicate point at its first rule (reverse order: first wins).
    for (auto it = d.derived.rbegin(); it != d.derived.rend(); ++it)
      t_.predicates[predIds_.at(it->predicate)].loc = it->loc;
    for (const auto& a : d.actions) markFluents(a.effect);
    for (const auto& atom : p.init) {
      NLiteral l = literal(atom, {}, false);
      staticInit_.insert({l.predicate, l.args});
      t_.init.push_back(std::move(l));
    }
  }

  void run() {
    for (const auto& a : d_.actions) action(a);
    for (const auto& r : d_.derived) {
      VarTable vt;
      Scope scope;
      std::vector<Arg> head;
      for (const auto& v : r.params) {
        int idx = vt.add(v.types);
        scope.push_back({v.name, idx});
        head.push_back(idx);
      }
      auxLoc_ = r.loc;
      auxFile_ = d_.file;
      NF body = prepare(r.body, scope, vt);
      addAxioms(predIds_.at(r.predicate), head, body, vt);
    }
    VarTable gvt;
    Scope scope;
    auxLoc_ = p_.goal.loc;
    auxFile_ = p_.file;
    NF goal = prepare(p_.goal, scope, gvt);
    std::vector<Conj> dn = dnf(goal, gvt);
    if (dn.empty()) {
      t_.goalImpossible = true;
    } else if (dn.size() == 1 && dn[0].vars.empty() && freeVars(goal).empty()) {
      t_.goal = dn[0].lits;
    } else {
      int head = newAuxPredicate("@goal", 0, p_.goal.loc, p_.file);
      addAxioms(head, {}, goal, gvt);
      t_.goal.push_back(NLiteral{head, {}, false});
    }
  }

 private:
  void markFluents(const pddl::Effect& e) {
    using K = pddl::Effect::Kind;
    if (e.kind == K::kAdd || e.kind == K::kDelete) {
      auto it = predIds_.find(e.atom.predicate);
      if (it != predIds_.end()) t_.predicates[it->second].fluent = true;
    }
    for (const auto& c : e.children) markFluents(c);
  }

  bool isStatic(int pred) const {
    return pred != kEqualityPredicate && !t_.predicates[pred].fluent && !t_.predicates[pred].derived;
  }

  int newAuxPredicate(const std::string& base, int arity, const Loc& loc, const std::string& file) {
    int id = static_cast<int>(t_.predicates.size());
    t_.predicates.push_back({base + "-" + std::to_string(id), arity, true, false, loc, file});
    return id;
  }

  static int lookup(const Scope& scope, const std::string& name) {
    for (auto it = scope.rbegin(); it != scope.rend(); ++it)
      if (it->first == name) return it->second;
    return -1;
  }

  NLiteral literal(const pddl::Atom& a, const Scope& scope, bool negated) const {
    NLiteral l;
    l.predicate = a.predicate == "=" ? kEqualityPredicate : predIds_.at(a.predicate);
    l.negated = negated;
    for (const auto& t : a.args)
      l.args.push_back(t.isVariable() ? lookup(scope, t.name) : objectArg(u_.findObject(t.name)));
    return l;
  }

  NF toNF(const Formula& f, bool neg, Scope& scope, VarTable& vt) const {
    NF out;
    switch (f.kind) {
      case Formula::Kind::kTrue: out.k = neg ? NF::K::kFalse : NF::K::kTrue; return out;
      case Formula::Kind::kAtom:
        out.k = NF::K::kLit;
        out.lit = literal(f.atom, scope, neg);
        return out;
      case Formula::Kind::kNot: return toNF(f.children[0], !neg, scope, vt);
      case Formula::Kind::kAnd:
      case Formula::Kind::kOr:
        out.k = ((f.kind == Formula::Kind::kAnd) != neg) ? NF::K::kAnd : NF::K::kOr;
        for (const auto& c : f.children) out.ch.push_back(toNF(c, neg, scope, vt));
        return out;
      case Formula::Kind::kImply:
        out.k = neg ? NF::K::kAnd : NF::K::kOr;
        out.ch.push_back(toNF(f.children[0], !neg, scope, vt));
        out.ch.push_back(toNF(f.children[1], neg, scope, vt));
        return out;
      case Formula::Kind::kExists:
      case Formula::Kind::kForall: {
        out.k = ((f.kind == Formula::Kind::kExists) != neg) ? NF::K::kExists : NF::K::kForall;
        std::size_t mark = scope.size();
        for (const auto& v : f.vars) {
          int idx = vt.add(v.types);
          out.vars.push_back(idx);
          scope.push_back({v.name, idx});
        }
        out.ch.push_back(toNF(f.children[0], neg, scope, vt));
        scope.resize(mark);
        return out;
      }
    }
    return out;
  }

  /// Copies `f` replacing variables by `m`; quantified variables inside get fresh indices so
  /// that copies made by forall expansion do not share them.
  NF subst(const NF& f, std::unordered_map<int, Arg> m, VarTable& vt) const {
    NF out;
    out.k = f.k;
    if (f.k == NF::K::kLit) {
      out.lit = f.lit;
      for (Arg& a : out.lit.args) {
        auto it = m.find(a);
        if (!isObjectArg(a) && it != m.end()) a = it->second;
      }
      return out;
    }
    for (int v : f.vars) {
      int fresh = vt.add(vt.types[v]);
      m[v] = fresh;
      out.vars.push_back(fresh);
    }
    for (const NF& c : f.ch) out.ch.push_back(subst(c, m, vt));
    return out;
  }

  static bool isLiteralConjunction(const NF& f) {
    if (f.k == NF::K::kLit || f.k == NF::K::kTrue || f.k == NF::K::kFalse) return true;
    if (f.k != NF::K::kAnd) return false;
    for (const NF& c : f.ch)
      if (c.k != NF::K::kLit) return false;
    return true;
  }

  static NF negate(const NF& f) {
    NF out = f;
    switch (f.k) {
      case NF::K::kTrue: out.k = NF::K::kFalse; return out;
      case NF::K::kFalse: out.k = NF::K::kTrue; return out;
      case NF::K::kLit: out.lit.negated = !f.lit.negated; return out;
      case NF::K::kAnd: out.k = NF::K::kOr; break;
      case NF::K::kOr: out.k = NF::K::kAnd; break;
      case NF::K::kExists: out.k = NF::K::kForall; break;
      case NF::K::kForall: out.k = NF::K::kExists; break;
    }
    for (NF& c : out.ch) c = negate(c);
    return out;
  }

  /// Universal quantifiers: over a conjunction of literals they are expanded over the typed
  /// objects (planners' heuristics see plain literals); over anything else,
  /// forall x: phi becomes not aux(free vars) with the rule aux :- exists x: not phi, whose
  /// positive literals then drive the grounding (expanding would multiply out disjunctions).
  NF expand(const NF& f, VarTable& vt) {
    if (f.k == NF::K::kLit || f.k == NF::K::kTrue || f.k == NF::K::kFalse) return f;
    NF out;
    if (f.k == NF::K::kForall) {
      NF body = simplify(expand(f.ch[0], vt), vt);
      if (!isLiteralConjunction(body)) return forallAux(f.vars, body, vt);
      out.k = NF::K::kAnd;
      std::vector<const std::vector<int>*> domains;
      for (int v : f.vars) domains.push_back(&u_.objectsOf(vt.types[v]));
      std::vector<std::size_t> pos(f.vars.size(), 0);
      for (const auto* dom : domains)
        if (dom->empty()) return NF{};  // forall over an empty type is true
      while (true) {
        std::unordered_map<int, Arg> m;
        for (std::size_t i = 0; i < f.vars.size(); ++i) m[f.vars[i]] = objectArg((*domains[i])[pos[i]]);
        out.ch.push_back(subst(body, m, vt));
        std::size_t i = 0;
        while (i < pos.size() && ++pos[i] == domains[i]->size()) pos[i++] = 0;
        if (i == pos.size()) break;
      }
      return out;
    }
    out.k = f.k;
    out.vars = f.vars;
    for (const NF& c : f.ch) out.ch.push_back(expand(c, vt));
    return out;
  }

  /// The variables of an auxiliary atom over `free`: a fresh table holding their types,
  /// the renaming from `vt`'s indices into it, and the atom's arguments in that order.
  struct AuxVariables {
    VarTable table;
    std::unordered_map<int, int> rename;
    std::vector<Arg> head;
  };
  static AuxVariables auxVariables(const std::vector<int>& free, const VarTable& vt) {
    AuxVariables a;
    for (int v : free) {
      a.rename[v] = a.table.add(vt.types[v]);
      a.head.push_back(a.rename[v]);
    }
    return a;
  }

  NF forallAux(const std::vector<int>& vars, const NF& body, const VarTable& vt) {
    NF ex;
    ex.k = NF::K::kExists;
    ex.vars = vars;
    ex.ch.push_back(negate(body));
    std::vector<int> free = freeVars(ex);
    auto [avt, m, head] = auxVariables(free, vt);
    renameAll(ex, m, vt, avt);
    NF prepared = simplify(expand(ex, avt), avt);
    int pred = newAuxPredicate("@exists", static_cast<int>(free.size()), auxLoc_, auxFile_);
    addAxioms(pred, head, prepared, avt);
    NF lit;
    lit.k = NF::K::kLit;
    lit.lit = NLiteral{pred, std::vector<Arg>(free.begin(), free.end()), true};
    return lit;
  }

  NF simplify(NF f, const VarTable& vt) const {
    if (f.k == NF::K::kLit) {
      const NLiteral& l = f.lit;
      bool ground = std::all_of(l.args.begin(), l.args.end(), isObjectArg);
      std::optional<bool> value;
      if (l.predicate == kEqualityPredicate && (ground || l.args[0] == l.args[1]))
        value = l.args[0] == l.args[1];
      else if (ground && isStatic(l.predicate))
        value = staticInit_.count({l.predicate, l.args}) > 0;
      if (value) f = NF{(*value != l.negated) ? NF::K::kTrue : NF::K::kFalse, {}, {}, {}};
      return f;
    }
    if (f.k == NF::K::kTrue || f.k == NF::K::kFalse) return f;
    if (f.k == NF::K::kExists) {
      NF c = simplify(std::move(f.ch[0]), vt);
      bool someEmpty = false;
      for (int v : f.vars) someEmpty = someEmpty || u_.objectsOf(vt.types[v]).empty();
      if (someEmpty || c.k == NF::K::kFalse) return NF{NF::K::kFalse, {}, {}, {}};
      if (c.k == NF::K::kTrue) return c;
      f.ch[0] = std::move(c);
      return f;
    }
    bool isAnd = f.k == NF::K::kAnd;
    NF::K absorbing = isAnd ? NF::K::kFalse : NF::K::kTrue;
    NF::K neutral = isAnd ? NF::K::kTrue : NF::K::kFalse;
    std::vector<NF> kept;
    for (NF& c : f.ch) {
      NF s = simplify(std::move(c), vt);
      if (s.k == absorbing) return NF{absorbing, {}, {}, {}};
      if (s.k == neutral) continue;
      if (s.k == f.k) {
        for (NF& g : s.ch) kept.push_back(std::move(g));
      } else {
        kept.push_back(std::move(s));
      }
    }
    if (kept.empty()) return NF{neutral, {}, {}, {}};
    if (kept.size() == 1) return std::move(kept[0]);
    f.ch = std::move(kept);
    return f;
  }

  NF prepare(const Formula& f, Scope& scope, VarTable& vt) {
    return simplify(expand(toNF(f, false, scope, vt), vt), vt);
  }

  static void collectFree(const NF& f, std::set<int>& bound, std::vector<int>& out) {
    if (f.k == NF::K::kLit) {
      for (Arg a : f.lit.args)
        if (!isObjectArg(a) && !bound.count(a) &&
            std::find(out.begin(), out.end(), a) == out.end())
          out.push_back(a);
      return;
    }
    for (int v : f.vars) bound.insert(v);
    for (const NF& c : f.ch) collectFree(c, bound, out);
  }

  static std::vector<int> freeVars(const NF& f) {
    std::set<int> bound;
    std::vector<int> out;
    collectFree(f, bound, out);
    std::sort(out.begin(), out.end());
    return out;
  }

  static void renameAll(NF& f, std::unordered_map<int, int>& m, const VarTable& from, VarTable& to) {
    auto rename = [&](int v) {
      auto it = m.find(v);
      if (it != m.end()) return it->second;
      int n = to.add(from.types[v]);
      m[v] = n;
      return n;
    };
    if (f.k == NF::K::kLit) {
      for (Arg& a : f.lit.args)
        if (!isObjectArg(a)) a = rename(a);
      return;
    }
    for (int& v : f.vars) v = rename(v);
    for (NF& c : f.ch) renameAll(c, m, from, to);
  }

  /// Replaces `sub` by an auxiliary derived atom over its free variables. `context` holds
  /// the positive literals of the conjunctions around `sub`; they are added to the auxiliary
  /// rules (sound because the atom is used only where the context holds) so that the rules
  /// are grounded only for relevant bindings instead of all object tuples.
  NLiteral makeAux(const NF& sub, const VarTable& vt, const std::vector<NLiteral>& context) {
    std::vector<int> free = freeVars(sub);
    auto [avt, m, head] = auxVariables(free, vt);
    NF body;
    body.k = NF::K::kAnd;
    body.ch.push_back(sub);
    for (const NLiteral& l : context) {
      NF c;
      c.k = NF::K::kLit;
      c.lit = l;
      body.ch.push_back(std::move(c));
    }
    renameAll(body, m, vt, avt);
    int pred = newAuxPredicate("@or", static_cast<int>(free.size()), auxLoc_, auxFile_);
    addAxioms(pred, head, body, avt);
    return NLiteral{pred, std::vector<Arg>(free.begin(), free.end()), false};
  }

  std::vector<Conj> dnf(const NF& f, VarTable& vt, const std::vector<NLiteral>& context = {}) {
    switch (f.k) {
      case NF::K::kTrue: return {Conj{}};
      case NF::K::kFalse: return {};
      case NF::K::kLit: return {Conj{{}, {f.lit}}};
      case NF::K::kOr: {
        std::vector<Conj> out;
        for (const NF& c : f.ch) {
          auto d = dnf(c, vt, context);
          for (auto& x : d) out.push_back(std::move(x));
        }
        return out;
      }
      case NF::K::kExists: {
        auto d = dnf(f.ch[0], vt, context);
        for (auto& x : d) x.vars.insert(x.vars.begin(), f.vars.begin(), f.vars.end());
        return d;
      }
      case NF::K::kAnd: {
        std::vector<NLiteral> inner = context;
        for (const NF& c : f.ch)
          if (c.k == NF::K::kLit && !c.lit.negated && c.lit.predicate != kEqualityPredicate)
            inner.push_back(c.lit);
        std::vector<Conj> result{Conj{}};
        for (const NF& c : f.ch) {
          auto d = dnf(c, vt, inner);
          if (d.size() > 1 && result.size() > 1 && result.size() * d.size() > kMaxDisjuncts)
            d = {Conj{{}, {makeAux(c, vt, inner)}}};
          std::vector<Conj> next;
          for (const Conj& a : result)
            for (const Conj& b : d) {
              Conj x = a;
              x.vars.insert(x.vars.end(), b.vars.begin(), b.vars.end());
              x.lits.insert(x.lits.end(), b.lits.begin(), b.lits.end());
              next.push_back(std::move(x));
            }
          result = std::move(next);
          if (result.empty()) break;
        }
        return result;
      }
      case NF::K::kForall: break;  // removed by expand()
    }
    return {};
  }

  static std::vector<int> allVars(const std::vector<Arg>& head, const Conj& c) {
    std::vector<int> vars;
    auto add = [&](Arg a) {
      if (!isObjectArg(a) && std::find(vars.begin(), vars.end(), a) == vars.end()) vars.push_back(a);
    };
    for (Arg a : head) add(a);
    for (int v : c.vars) add(v);
    for (const auto& l : c.lits)
      for (Arg a : l.args) add(a);
    return vars;
  }

  void addAxioms(int head, const std::vector<Arg>& headArgs, const NF& body, VarTable vt) {
    for (Conj& c : dnf(body, vt)) {
      NAxiom ax;
      ax.head = head;
      ax.headArgs = headArgs;
      ax.vars = allVars(headArgs, c);
      ax.body = std::move(c.lits);
      t_.axioms.push_back(std::move(ax));
      t_.axiomVars.push_back(vt);
    }
  }

  struct EffectContext {
    std::vector<int> vars;
    std::vector<NF> conditions;
  };

  void flattenEffects(const pddl::Effect& e, Scope& scope, VarTable& vt, EffectContext& ctx,
                      std::vector<NEffect>& out, std::vector<NCost>& costs) {
    using K = pddl::Effect::Kind;
    switch (e.kind) {
      case K::kAnd:
        for (const auto& c : e.children) flattenEffects(c, scope, vt, ctx, out, costs);
        return;
      case K::kForall: {
        std::size_t mark = scope.size();
        std::size_t vmark = ctx.vars.size();
        for (const auto& v : e.vars) {
          int idx = vt.add(v.types);
          scope.push_back({v.name, idx});
          ctx.vars.push_back(idx);
        }
        flattenEffects(e.children[0], scope, vt, ctx, out, costs);
        scope.resize(mark);
        ctx.vars.resize(vmark);
        return;
      }
      case K::kWhen:
        ctx.conditions.push_back(toNF(e.condition, false, scope, vt));
        flattenEffects(e.children[0], scope, vt, ctx, out, costs);
        ctx.conditions.pop_back();
        return;
      case K::kIncrease: {
        if (!ctx.vars.empty() || !ctx.conditions.empty())
          throw InputError(d_.where(e.loc), "cost increases inside forall or when effects are "
                                            "not supported", ExitCode::kUnsupported);
        NCost c;
        c.loc = e.value.loc;
        if (e.value.kind == pddl::NumericExpr::Kind::kNumber) {
          c.value = e.value.value;
        } else {
          c.function = e.value.function.predicate;
          for (const auto& t : e.value.function.args)
            c.args.push_back(t.isVariable() ? lookup(scope, t.name) : objectArg(u_.findObject(t.name)));
        }
        costs.push_back(std::move(c));
        return;
      }
      case K::kAdd:
      case K::kDelete: {
        NLiteral lit = literal(e.atom, scope, e.kind == K::kDelete);
        NF cond;
        cond.k = NF::K::kAnd;
        cond.ch = ctx.conditions;
        cond = simplify(expand(cond, vt), vt);
        for (Conj& c : dnf(cond, vt)) {
          NEffect ne;
          ne.vars = ctx.vars;
          ne.vars.insert(ne.vars.end(), c.vars.begin(), c.vars.end());
          ne.condition = std::move(c.lits);
          ne.literal = lit;
          out.push_back(std::move(ne));
        }
        return;
      }
    }
  }

  void action(const pddl::Action& a) {
    auxLoc_ = a.loc;
    auxFile_ = d_.file;
    VarTable vt;
    Scope scope;
    for (const auto& p : a.params) scope.push_back({p.name, vt.add(p.types)});
    std::vector<NEffect> effects;
    std::vector<NCost> costs;
    EffectContext ctx;
    flattenEffects(a.effect, scope, vt, ctx, effects, costs);
    NF pre = prepare(a.precondition, scope, vt);
    for (Conj& c : dnf(pre, vt)) {
      NOperator op;
      op.action = &a;
      op.numParams = static_cast<int>(a.params.size());
      for (int i = 0; i < op.numParams; ++i) op.preVars.push_back(i);
      op.preVars.insert(op.preVars.end(), c.vars.begin(), c.vars.end());
      op.precondition = std::move(c.lits);
      op.effects = effects;
      op.costs = costs;
      t_.operators.push_back(std::move(op));
      t_.operatorVars.push_back(vt);
    }
    auxLoc_ = {};
  }

  const pddl::Domain& d_;
  const pddl::Problem& p_;
  const pddl::Universe& u_;
  NormalTask& t_;
  std::unordered_map<std::string, int> predIds_;
  std::set<std::pair<int, std::vector<Arg>>> staticInit_;
  Loc auxLoc_;
  std::string auxFile_;
};

}  // namespace

NormalTask normalize(const pddl::Domain& domain, const pddl::Problem& problem,
                     const pddl::Universe& universe) {
  NormalTask t;
  Normalizer n(domain, problem, universe, t);
  n.run();
  return t;
}

}  // namespace corvid::ground
