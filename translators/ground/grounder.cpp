#include "translators/ground/grounder.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <unordered_map>

namespace corvid::ground {

namespace {

struct TupleHash {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(x + 1)) * 1099511628211ull;
    return h;
  }
};

/// The reachable atoms of one predicate, with an index per argument position.
struct Relation {
  int arity = 0;
  std::vector<std::vector<int>> tuples;
  std::unordered_map<std::vector<int>, int, TupleHash> ids;
  std::vector<std::vector<std::vector<int>>> byPos;  ///< [pos][object] -> tuple indices
  std::vector<task::FactId> fact;                    ///< per tuple, -1 for static atoms

  int find(const std::vector<int>& t) const {
    auto it = ids.find(t);
    return it == ids.end() ? -1 : it->second;
  }
  bool add(const std::vector<int>& t, int numObjects) {
    if (ids.count(t)) return false;
    int id = static_cast<int>(tuples.size());
    ids.emplace(t, id);
    tuples.push_back(t);
    if (byPos.empty()) byPos.assign(arity, std::vector<std::vector<int>>(numObjects));
    for (int i = 0; i < arity; ++i) byPos[i][t[i]].push_back(id);
    return true;
  }
};

class Grounder {
 public:
  Grounder(const NormalTask& t, const pddl::Domain& d, const pddl::Problem& p,
           const pddl::Universe& u)
      : t_(t), d_(d), p_(p), u_(u), numObjects_(u.numObjects()) {
    rel_.resize(t.predicates.size());
    for (std::size_t i = 0; i < t.predicates.size(); ++i) rel_[i].arity = t.predicates[i].arity;
    for (const NLiteral& l : t.init) rel_[l.predicate].add(objects(l.args, {}), numObjects_);
    for (const auto& v : p.initValues) {
      std::vector<int> args;
      for (const auto& a : v.function.args) args.push_back(u.findObject(a.name));
      values_[{v.function.predicate, args}] = v.value;
    }
  }

  task::GroundTask run() {
    explore();
    return instantiate();
  }

 private:
  bool isStatic(int pred) const {
    return pred != kEqualityPredicate && !t_.predicates[pred].fluent && !t_.predicates[pred].derived;
  }

  static std::vector<int> objects(const std::vector<Arg>& args, const std::vector<int>& binding) {
    std::vector<int> out(args.size());
    for (std::size_t i = 0; i < args.size(); ++i)
      out[i] = isObjectArg(args[i]) ? argObject(args[i]) : binding[args[i]];
    return out;
  }

  /// Allowed objects of every variable of a table, as a membership mask.
  std::vector<std::vector<char>> masks(const VarTable& vt) const {
    std::vector<std::vector<char>> m(vt.types.size(), std::vector<char>(numObjects_, 0));
    for (std::size_t v = 0; v < vt.types.size(); ++v)
      for (int o : u_.objectsOf(vt.types[v])) m[v][o] = 1;
    return m;
  }

  /// A conjunction split for the join: literals that bind variables, and checks.
  struct Body {
    std::vector<const NLiteral*> positives;  ///< positive, non-equality
    std::vector<const NLiteral*> filters;    ///< equality, negated static
  };

  Body split(const std::vector<NLiteral>& lits) const {
    Body b;
    for (const NLiteral& l : lits) {
      if (l.predicate == kEqualityPredicate || (l.negated && isStatic(l.predicate)))
        b.filters.push_back(&l);
      else if (!l.negated)
        b.positives.push_back(&l);
    }
    return b;
  }

  bool bound(Arg a, const std::vector<int>& binding) const {
    return isObjectArg(a) || binding[a] >= 0;
  }
  int value(Arg a, const std::vector<int>& binding) const {
    return isObjectArg(a) ? argObject(a) : binding[a];
  }

  bool filtersHold(const Body& b, const std::vector<int>& binding) const {
    for (const NLiteral* l : b.filters) {
      bool all = true;
      for (Arg a : l->args) all = all && bound(a, binding);
      if (!all) continue;
      bool truth;
      if (l->predicate == kEqualityPredicate) {
        truth = value(l->args[0], binding) == value(l->args[1], binding);
      } else {
        scratch_.resize(l->args.size());
        for (std::size_t i = 0; i < l->args.size(); ++i) scratch_[i] = value(l->args[i], binding);
        truth = rel_[l->predicate].find(scratch_) >= 0;
      }
      if (truth == l->negated) return false;
    }
    return true;
  }

  /// Half-open ranges of tuple indices, one per positive literal of a body; the join uses
  /// only the tuples inside them (semi-naive evaluation). Empty: every tuple.
  using Ranges = std::vector<std::pair<int, int>>;

  /// Calls `cb` for every extension of `binding` to `vars` that satisfies the body over the
  /// current reachable atoms; `binding` is restored afterwards.
  void join(const Body& b, const std::vector<int>& vars, const std::vector<std::vector<char>>& mask,
            std::vector<int>& binding, const std::function<void()>& cb, const Ranges* ranges = nullptr) {
    std::vector<char> used(b.positives.size(), 0);
    joinStep(b, vars, mask, binding, used, b.positives.size(), cb, ranges);
  }

  void joinStep(const Body& b, const std::vector<int>& vars,
                const std::vector<std::vector<char>>& mask, std::vector<int>& binding,
                std::vector<char>& used, std::size_t left, const std::function<void()>& cb,
                const Ranges* ranges) {
    if (left == 0) {
      enumerateFree(b, vars, 0, mask, binding, cb);
      return;
    }
    int best = -1;
    int bestBound = -1;
    std::size_t bestSize = 0;
    for (std::size_t i = 0; i < b.positives.size(); ++i) {
      if (used[i]) continue;
      const NLiteral& l = *b.positives[i];
      int nb = 0;
      for (Arg a : l.args) nb += bound(a, binding) ? 1 : 0;
      std::size_t size = ranges ? static_cast<std::size_t>((*ranges)[i].second - (*ranges)[i].first)
                                : rel_[l.predicate].tuples.size();
      if (nb == static_cast<int>(l.args.size())) size = 0;  // a plain membership test
      if (best < 0 || size < bestSize || (size == bestSize && nb > bestBound)) {
        best = static_cast<int>(i);
        bestBound = nb;
        bestSize = size;
      }
    }
    const NLiteral& l = *b.positives[best];
    const Relation& r = rel_[l.predicate];
    const int lo = ranges ? (*ranges)[best].first : 0;
    const int hi = ranges ? (*ranges)[best].second : static_cast<int>(r.tuples.size());
    used[best] = 1;
    if (bestBound == static_cast<int>(l.args.size())) {
      scratch_.resize(l.args.size());
      for (std::size_t i = 0; i < l.args.size(); ++i) scratch_[i] = value(l.args[i], binding);
      int id = r.find(scratch_);
      if (id >= lo && id < hi) joinStep(b, vars, mask, binding, used, left - 1, cb, ranges);
      used[best] = 0;
      return;
    }
    const std::vector<int>* candidates = nullptr;
    for (std::size_t i = 0; i < l.args.size(); ++i) {
      if (!bound(l.args[i], binding) || r.byPos.empty()) continue;
      const auto& list = r.byPos[i][value(l.args[i], binding)];
      if (!candidates || list.size() < candidates->size()) candidates = &list;
    }
    std::size_t first = static_cast<std::size_t>(lo), last = static_cast<std::size_t>(hi);
    if (candidates) {
      first = static_cast<std::size_t>(std::lower_bound(candidates->begin(), candidates->end(), lo) - candidates->begin());
      last = static_cast<std::size_t>(std::lower_bound(candidates->begin(), candidates->end(), hi) - candidates->begin());
    }
    int newly[16];
    std::vector<int> newlyBig;
    for (std::size_t c = first; c < last; ++c) {
      const std::vector<int>& tup = r.tuples[candidates ? (*candidates)[c] : c];
      bool ok = true;
      std::size_t numNew = 0;
      newlyBig.clear();
      for (std::size_t i = 0; i < l.args.size() && ok; ++i) {
        Arg a = l.args[i];
        if (isObjectArg(a)) {
          ok = argObject(a) == tup[i];
        } else if (binding[a] >= 0) {
          ok = binding[a] == tup[i];
        } else if (!mask[a][tup[i]]) {
          ok = false;
        } else {
          binding[a] = tup[i];
          if (numNew < 16)
            newly[numNew++] = a;
          else
            newlyBig.push_back(a);
        }
      }
      if (ok && filtersHold(b, binding)) joinStep(b, vars, mask, binding, used, left - 1, cb, ranges);
      for (std::size_t k = 0; k < numNew; ++k) binding[newly[k]] = -1;
      for (int v : newlyBig) binding[v] = -1;
    }
    used[best] = 0;
  }

  void enumerateFree(const Body& b, const std::vector<int>& vars, std::size_t k,
                     const std::vector<std::vector<char>>& mask, std::vector<int>& binding,
                     const std::function<void()>& cb) {
    while (k < vars.size() && binding[vars[k]] >= 0) ++k;
    if (k == vars.size()) {
      if (filtersHold(b, binding)) cb();
      return;
    }
    int v = vars[k];
    for (int o = 0; o < numObjects_; ++o) {
      if (!mask[v][o]) continue;
      binding[v] = o;
      if (filtersHold(b, binding)) enumerateFree(b, vars, k + 1, mask, binding, cb);
    }
    binding[v] = -1;
  }

  struct OpPlan {
    Body pre;
    std::vector<Body> effects;
    std::vector<std::vector<char>> mask;
  };

  /// One rule of the relaxed exploration: when the body holds, the heads become reachable.
  struct Rule {
    Body body;
    std::vector<int> vars;
    const std::vector<std::vector<char>>* mask = nullptr;
    std::vector<const NLiteral*> heads;
    std::vector<int> seen;  ///< per positive literal: relation size at the last evaluation
    bool evaluated = false;
  };

  static void append(Body* to, const Body& from) {
    to->positives.insert(to->positives.end(), from.positives.begin(), from.positives.end());
    to->filters.insert(to->filters.end(), from.filters.begin(), from.filters.end());
  }

  std::vector<Rule> makeRules() {
    std::vector<Rule> rules;
    for (std::size_t i = 0; i < t_.operators.size(); ++i) {
      const NOperator& op = t_.operators[i];
      OpPlan& pl = ops_[i];
      Rule main;
      main.body = pl.pre;
      main.vars = op.preVars;
      main.mask = &pl.mask;
      for (std::size_t e = 0; e < op.effects.size(); ++e) {
        const NEffect& eff = op.effects[e];
        if (eff.literal.negated) continue;
        if (eff.vars.empty() && eff.condition.empty()) {
          main.heads.push_back(&eff.literal);
          continue;
        }
        // Conditional and universal effects: their own rule over precondition and condition.
        Rule r;
        r.body = pl.pre;
        append(&r.body, pl.effects[e]);
        r.vars = op.preVars;
        r.vars.insert(r.vars.end(), eff.vars.begin(), eff.vars.end());
        r.mask = &pl.mask;
        r.heads.push_back(&eff.literal);
        rules.push_back(std::move(r));
      }
      if (!main.heads.empty()) rules.push_back(std::move(main));
    }
    for (std::size_t i = 0; i < t_.axioms.size(); ++i) {
      Rule r;
      r.body = axs_[i].pre;
      r.vars = t_.axioms[i].vars;
      r.mask = &axs_[i].mask;
      r.heads.push_back(&axiomHeads_[i]);
      rules.push_back(std::move(r));
    }
    return rules;
  }

  /// Semi-naive fixpoint: each evaluation of a rule only enumerates the bindings that use at
  /// least one atom added since its previous evaluation.
  void explore() {
    ops_.resize(t_.operators.size());
    for (std::size_t i = 0; i < t_.operators.size(); ++i) {
      OpPlan& pl = ops_[i];
      pl.pre = split(t_.operators[i].precondition);
      for (const NEffect& e : t_.operators[i].effects) pl.effects.push_back(split(e.condition));
      pl.mask = masks(t_.operatorVars[i]);
    }
    axs_.resize(t_.axioms.size());
    axiomHeads_.resize(t_.axioms.size());
    for (std::size_t i = 0; i < t_.axioms.size(); ++i) {
      axs_[i].pre = split(t_.axioms[i].body);
      axs_[i].mask = masks(t_.axiomVars[i]);
      axiomHeads_[i] = NLiteral{t_.axioms[i].head, t_.axioms[i].headArgs, false};
    }
    std::vector<Rule> rules = makeRules();
    std::vector<std::pair<int, std::vector<int>>> pending;
    std::vector<int> tup;
    for (bool grew = true; grew;) {
      grew = false;
      for (Rule& rule : rules) {
        const std::size_t k = rule.body.positives.size();
        std::vector<int> now(k);
        for (std::size_t i = 0; i < k; ++i)
          now[i] = static_cast<int>(rel_[rule.body.positives[i]->predicate].tuples.size());
        auto emit = [&](const std::vector<int>& binding) {
          for (const NLiteral* h : rule.heads) {
            tup.resize(h->args.size());
            for (std::size_t a = 0; a < h->args.size(); ++a) tup[a] = value(h->args[a], binding);
            if (rel_[h->predicate].find(tup) < 0) pending.push_back({h->predicate, tup});
          }
        };
        std::vector<int> binding(rule.mask->size(), -1);
        if (!rule.evaluated) {
          Ranges all(k);
          for (std::size_t i = 0; i < k; ++i) all[i] = {0, now[i]};
          join(rule.body, rule.vars, *rule.mask, binding, [&] { emit(binding); }, &all);
          rule.evaluated = true;
        } else {
          for (std::size_t i = 0; i < k; ++i) {
            if (now[i] == rule.seen[i]) continue;
            Ranges ranges(k);
            for (std::size_t j = 0; j < k; ++j)
              ranges[j] = j < i ? std::make_pair(0, rule.seen[j])
                        : j == i ? std::make_pair(rule.seen[j], now[j])
                                 : std::make_pair(0, now[j]);
            join(rule.body, rule.vars, *rule.mask, binding, [&] { emit(binding); }, &ranges);
          }
        }
        rule.seen = now;
        for (auto& [pred, t] : pending) grew = rel_[pred].add(t, numObjects_) || grew;
        pending.clear();
      }
    }
  }

  std::string atomText(int pred, const std::vector<int>& tup) const {
    std::string s = "(" + t_.predicates[pred].name;
    for (int o : tup) s += " " + u_.objectName(o);
    return s + ")";
  }

  /// The fact of a reachable atom, or -1 when unreachable.
  task::FactId factOf(int pred, const std::vector<int>& tup) const {
    int id = rel_[pred].find(tup);
    return id < 0 ? -1 : rel_[pred].fact[id];
  }

  /// Ground literals of a condition under `binding`; false when it is statically false.
  bool groundCondition(const std::vector<NLiteral>& lits, const std::vector<int>& binding,
                       std::vector<task::Literal>* out) const {
    for (const NLiteral& l : lits) {
      if (l.predicate == kEqualityPredicate) {
        if ((value(l.args[0], binding) == value(l.args[1], binding)) == l.negated) return false;
        continue;
      }
      std::vector<int> tup = objects(l.args, binding);
      if (isStatic(l.predicate)) {
        if ((rel_[l.predicate].find(tup) >= 0) == l.negated) return false;
        continue;
      }
      task::FactId f = factOf(l.predicate, tup);
      if (f < 0) {
        if (!l.negated) return false;
        continue;
      }
      out->push_back({f, l.negated});
    }
    std::sort(out->begin(), out->end(), [](const task::Literal& a, const task::Literal& b) {
      return a.fact != b.fact ? a.fact < b.fact : a.negated < b.negated;
    });
    out->erase(std::unique(out->begin(), out->end()), out->end());
    for (std::size_t i = 1; i < out->size(); ++i)
      if ((*out)[i].fact == (*out)[i - 1].fact) return false;  // p and not p
    return true;
  }

  double cost(const NOperator& op, const std::vector<int>& binding) const {
    if (!p_.hasMetric) return 1.0;
    double sum = 0;
    for (const NCost& c : op.costs) {
      if (c.function.empty()) {
        sum += c.value;
        continue;
      }
      std::vector<int> args = objects(c.args, binding);
      auto it = values_.find({c.function, args});
      if (it == values_.end()) {
        std::string term = "(" + c.function;
        for (int o : args) term += " " + u_.objectName(o);
        throw InputError(d_.where(c.loc), "the cost " + term + ") of action " + op.action->name +
                                              " has no value in the :init of " + p_.file);
      }
      if (it->second < 0)
        throw InputError(d_.where(c.loc), "negative action cost " + std::to_string(it->second) +
                                              " for action " + op.action->name);
      sum += it->second;
    }
    return sum;
  }

  task::GroundTask instantiate() {
    task::GroundTask g;
    g.domainName = d_.name;
    g.problemName = p_.name;
    g.hasActionCosts = p_.hasMetric;
    for (std::size_t pred = 0; pred < rel_.size(); ++pred) {
      Relation& r = rel_[pred];
      r.fact.assign(r.tuples.size(), -1);
      if (isStatic(static_cast<int>(pred)) || pred == kEqualityPredicate) continue;
      for (std::size_t k = 0; k < r.tuples.size(); ++k) {
        r.fact[k] = g.numFacts();
        task::Fact f;
        f.predicate = t_.predicates[pred].name;
        for (int o : r.tuples[k]) f.args.push_back(u_.objectName(o));
        f.derived = t_.predicates[pred].derived;
        g.facts.push_back(std::move(f));
      }
    }
    for (const NLiteral& l : t_.init)
      if (!isStatic(l.predicate)) g.init.push_back(factOf(l.predicate, objects(l.args, {})));
    std::sort(g.init.begin(), g.init.end());
    g.init.erase(std::unique(g.init.begin(), g.init.end()), g.init.end());

    for (std::size_t i = 0; i < t_.operators.size(); ++i) {
      const NOperator& op = t_.operators[i];
      OpPlan& pl = ops_[i];
      std::vector<int> binding(t_.operatorVars[i].types.size(), -1);
      join(pl.pre, op.preVars, pl.mask, binding, [&] {
        task::Operator o;
        o.name = op.action->name;
        for (int k = 0; k < op.numParams; ++k) o.args.push_back(u_.objectName(binding[k]));
        if (!groundCondition(op.precondition, binding, &o.precondition)) return;
        for (std::size_t e = 0; e < op.effects.size(); ++e) {
          const NEffect& eff = op.effects[e];
          join(pl.effects[e], eff.vars, pl.mask, binding, [&] {
            task::Effect ge;
            if (!groundCondition(eff.condition, binding, &ge.condition)) return;
            ge.fact = factOf(eff.literal.predicate, objects(eff.literal.args, binding));
            if (ge.fact < 0) return;  // deleting an atom that is never true
            ge.del = eff.literal.negated;
            o.effects.push_back(std::move(ge));
          });
        }
        simplifyEffects(&o);
        o.cost = cost(op, binding);
        g.operators.push_back(std::move(o));
      });
    }

    std::vector<int> strata = stratify(t_);
    for (std::size_t i = 0; i < t_.axioms.size(); ++i) {
      const NAxiom& ax = t_.axioms[i];
      std::vector<int> binding(t_.axiomVars[i].types.size(), -1);
      join(axs_[i].pre, ax.vars, axs_[i].mask, binding, [&] {
        task::Axiom a;
        if (!groundCondition(ax.body, binding, &a.body)) return;
        a.head = factOf(ax.head, objects(ax.headArgs, binding));
        a.stratum = strata[ax.head];
        g.axioms.push_back(std::move(a));
      });
    }
    removeSubsumedAxioms(&g.axioms);
    std::stable_sort(g.axioms.begin(), g.axioms.end(),
                     [](const task::Axiom& a, const task::Axiom& b) { return a.stratum < b.stratum; });

    bool reachable = !t_.goalImpossible;
    auto unreachableFact = [&](const std::string& pred, std::vector<std::string> args) {
      task::Fact f;
      f.predicate = pred;
      f.args = std::move(args);
      g.facts.push_back(std::move(f));
      reachable = false;
      return g.numFacts() - 1;
    };
    if (t_.goalImpossible) g.goal.push_back({unreachableFact("@false", {}), false});
    for (const NLiteral& l : t_.goal) {
      std::vector<int> tup = objects(l.args, {});
      bool holds = false;
      if (l.predicate == kEqualityPredicate) {
        holds = (tup[0] == tup[1]) != l.negated;
      } else if (isStatic(l.predicate)) {
        holds = (rel_[l.predicate].find(tup) >= 0) != l.negated;
      } else {
        task::FactId f = factOf(l.predicate, tup);
        if (f >= 0) g.goal.push_back({f, l.negated});
        holds = f >= 0 || l.negated;
        if (f >= 0 || l.negated) continue;
      }
      if (holds) continue;
      std::vector<std::string> args;
      for (int o : tup) args.push_back(u_.objectName(o));
      g.goal.push_back({unreachableFact(l.predicate == kEqualityPredicate ? "=" : t_.predicates[l.predicate].name, args), false});
    }
    g.goalRelaxedReachable = reachable;
    pruneIrrelevantDerived(&g);
    return g;
  }

  /// Keeps only the derived facts that a precondition, an effect condition or the goal needs
  /// (directly or through other axioms), with their axioms, and renumbers the facts.
  static void pruneIrrelevantDerived(task::GroundTask* g) {
    std::vector<char> relevant(g->facts.size(), 0);
    std::vector<task::FactId> stack;
    auto need = [&](const std::vector<task::Literal>& lits) {
      for (const auto& l : lits)
        if (g->facts[l.fact].derived && !relevant[l.fact]) {
          relevant[l.fact] = 1;
          stack.push_back(l.fact);
        }
    };
    for (const auto& o : g->operators) {
      need(o.precondition);
      for (const auto& e : o.effects) need(e.condition);
    }
    need(g->goal);
    std::unordered_map<task::FactId, std::vector<std::size_t>> byHead;
    for (std::size_t i = 0; i < g->axioms.size(); ++i) byHead[g->axioms[i].head].push_back(i);
    while (!stack.empty()) {
      task::FactId f = stack.back();
      stack.pop_back();
      auto it = byHead.find(f);
      if (it == byHead.end()) continue;
      for (std::size_t i : it->second) need(g->axioms[i].body);
    }
    std::vector<task::FactId> newId(g->facts.size(), -1);
    std::vector<task::Fact> facts;
    for (std::size_t f = 0; f < g->facts.size(); ++f) {
      if (g->facts[f].derived && !relevant[f]) continue;
      newId[f] = static_cast<task::FactId>(facts.size());
      facts.push_back(std::move(g->facts[f]));
    }
    if (facts.size() == g->facts.size()) {
      g->facts = std::move(facts);
      return;
    }
    auto remap = [&](std::vector<task::Literal>& lits) {
      for (auto& l : lits) l.fact = newId[l.fact];
    };
    for (auto& o : g->operators) {
      remap(o.precondition);
      for (auto& e : o.effects) {
        remap(e.condition);
        e.fact = newId[e.fact];
      }
    }
    std::vector<task::Axiom> axioms;
    for (auto& a : g->axioms) {
      if (newId[a.head] < 0) continue;
      a.head = newId[a.head];
      remap(a.body);
      axioms.push_back(std::move(a));
    }
    g->axioms = std::move(axioms);
    remap(g->goal);
    for (auto& f : g->init) f = newId[f];
    g->facts = std::move(facts);
  }

  /// Drops axioms whose body includes the body of another axiom with the same head (the
  /// multiplied-out disjunctions of quantified bodies produce many of those).
  static void removeSubsumedAxioms(std::vector<task::Axiom>* axioms) {
    std::unordered_map<task::FactId, std::vector<std::size_t>> byHead;
    for (std::size_t i = 0; i < axioms->size(); ++i) byHead[(*axioms)[i].head].push_back(i);
    auto less = [](const task::Literal& a, const task::Literal& b) {
      return a.fact != b.fact ? a.fact < b.fact : a.negated < b.negated;
    };
    std::vector<char> drop(axioms->size(), 0);
    for (auto& [head, idx] : byHead) {
      if (idx.size() > 4000) continue;
      for (std::size_t a : idx)
        for (std::size_t b : idx) {
          if (a == b || drop[a] || drop[b]) continue;
          const auto& small = (*axioms)[a].body;
          const auto& big = (*axioms)[b].body;
          if (small.size() > big.size()) continue;
          if (small.size() == big.size() && a > b) continue;  // equal bodies: keep the first
          if (std::includes(big.begin(), big.end(), small.begin(), small.end(), less)) drop[b] = 1;
        }
    }
    std::vector<task::Axiom> kept;
    for (std::size_t i = 0; i < axioms->size(); ++i)
      if (!drop[i]) kept.push_back(std::move((*axioms)[i]));
    *axioms = std::move(kept);
  }

  /// Drops duplicate effects, and unconditional deletes of facts the operator also adds
  /// unconditionally (the add wins anyway).
  static void simplifyEffects(task::Operator* o) {
    auto& effs = o->effects;
    std::vector<task::Effect> kept;
    for (const task::Effect& e : effs) {
      bool dup = false;
      for (const task::Effect& k : kept)
        dup = dup || (k.fact == e.fact && k.del == e.del && k.condition == e.condition);
      if (dup) continue;
      if (e.del && e.condition.empty()) {
        bool added = false;
        for (const task::Effect& a : effs)
          added = added || (!a.del && a.condition.empty() && a.fact == e.fact);
        if (added) continue;
      }
      kept.push_back(e);
    }
    effs = std::move(kept);
  }

  const NormalTask& t_;
  const pddl::Domain& d_;
  const pddl::Problem& p_;
  const pddl::Universe& u_;
  int numObjects_;
  std::vector<Relation> rel_;
  std::map<std::pair<std::string, std::vector<int>>, double> values_;
  std::vector<OpPlan> ops_;
  std::vector<OpPlan> axs_;
  std::vector<NLiteral> axiomHeads_;
  mutable std::vector<int> scratch_;
};

}  // namespace

task::GroundTask groundTask(const NormalTask& task, const pddl::Domain& domain,
                            const pddl::Problem& problem, const pddl::Universe& universe) {
  Grounder g(task, domain, problem, universe);
  return g.run();
}

}  // namespace corvid::ground
