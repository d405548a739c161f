#include <unordered_map>
#include <unordered_set>

#include "translators/pddl/parser.hpp"
#include "translators/pddl/universe.hpp"

namespace corvid::pddl {

namespace {

using Scope = std::unordered_map<std::string, const TypedName*>;

/// Checks names and arities of formulas and effects against a domain and a set of objects.
class Checker {
 public:
  Checker(const Domain& d, const Universe& u, const std::string& file)
      : d_(d), u_(u), file_(file) {
    for (const auto& p : d.predicates) preds_[p.name] = &p;
    for (const auto& f : d.functions) funcs_[f.name] = &f;
    for (const auto& r : d.derived) derived_.insert(r.predicate);
  }

  [[noreturn]] void fail(const Loc& l, const std::string& what) const {
    throw InputError(SourceLocation{file_, l.line, l.column}, what);
  }

  void checkTypes(const TypedName& n) const {
    for (const std::string& t : n.types)
      if (u_.findType(t) < 0) fail(n.loc, "unknown type '" + t + "' of " + n.name);
  }

  void bind(const std::vector<TypedName>& vars, Scope* scope, const std::string& where) const {
    std::unordered_set<std::string> seen;
    for (const TypedName& v : vars) {
      checkTypes(v);
      if (!seen.insert(v.name).second) fail(v.loc, "duplicate variable " + v.name + " in " + where);
      (*scope)[v.name] = &v;
    }
  }

  void term(const Term& t, const Scope& scope, const std::vector<std::string>* expected,
            const std::string& pred, std::size_t pos) const {
    if (t.isVariable()) {
      if (!scope.count(t.name)) fail(t.loc, "undeclared variable " + t.name);
      return;
    }
    int o = u_.findObject(t.name);
    if (o < 0) fail(t.loc, "unknown object or constant '" + t.name + "'");
    if (expected && !u_.hasType(o, *expected)) {
      std::string want = expected->size() == 1 ? (*expected)[0] : "(either ...)";
      fail(t.loc, "type mismatch: '" + t.name + "' is of type " + u_.describeType(o) +
                      " but argument " + std::to_string(pos + 1) + " of " + pred +
                      " must be of type " + want);
    }
  }

  const PredicateDecl& atom(const Atom& a, const Scope& scope) const {
    if (a.predicate == "=") {
      if (a.args.size() != 2)
        fail(a.loc, "wrong number of arguments for '=': expected 2, found " +
                        std::to_string(a.args.size()));
      for (const Term& t : a.args) term(t, scope, nullptr, "=", 0);
      static const PredicateDecl eq{"=", {}, {}};
      return eq;
    }
    auto it = preds_.find(a.predicate);
    if (it == preds_.end()) {
      if (funcs_.count(a.predicate))
        throw InputError(SourceLocation{file_, a.loc.line, a.loc.column},
                         "'" + a.predicate + "' is a function; numeric conditions are not "
                         "supported", ExitCode::kUnsupported);
      fail(a.loc, "unknown predicate '" + a.predicate + "'");
    }
    const PredicateDecl& p = *it->second;
    if (a.args.size() != p.params.size())
      fail(a.loc, "wrong number of arguments for predicate " + p.name + ": expected " +
                      std::to_string(p.params.size()) + ", found " + std::to_string(a.args.size()));
    for (std::size_t i = 0; i < a.args.size(); ++i)
      term(a.args[i], scope, &p.params[i].types, p.name, i);
    return p;
  }

  void function(const Atom& a, const Scope& scope) const {
    auto it = funcs_.find(a.predicate);
    if (it == funcs_.end()) {
      if (a.predicate == "total-cost" && a.args.empty()) return;
      fail(a.loc, "unknown function '" + a.predicate + "'");
    }
    const FunctionDecl& f = *it->second;
    if (a.args.size() != f.params.size())
      fail(a.loc, "wrong number of arguments for function " + f.name + ": expected " +
                      std::to_string(f.params.size()) + ", found " + std::to_string(a.args.size()));
    for (std::size_t i = 0; i < a.args.size(); ++i)
      term(a.args[i], scope, &f.params[i].types, f.name, i);
  }

  void formula(const Formula& f, const Scope& scope) const {
    switch (f.kind) {
      case Formula::Kind::kTrue: return;
      case Formula::Kind::kAtom: atom(f.atom, scope); return;
      case Formula::Kind::kExists:
      case Formula::Kind::kForall: {
        Scope inner = scope;
        bind(f.vars, &inner, "a quantifier");
        formula(f.children[0], inner);
        return;
      }
      default:
        for (const Formula& c : f.children) formula(c, scope);
    }
  }

  void effect(const Effect& e, const Scope& scope) const {
    switch (e.kind) {
      case Effect::Kind::kAnd:
        for (const Effect& c : e.children) effect(c, scope);
        return;
      case Effect::Kind::kAdd:
      case Effect::Kind::kDelete:
        if (e.atom.predicate == "=") fail(e.atom.loc, "'=' cannot be an effect");
        atom(e.atom, scope);
        if (derived_.count(e.atom.predicate))
          fail(e.atom.loc, "derived predicate " + e.atom.predicate + " cannot be changed by an effect");
        return;
      case Effect::Kind::kForall: {
        Scope inner = scope;
        bind(e.vars, &inner, "a forall effect");
        effect(e.children[0], inner);
        return;
      }
      case Effect::Kind::kWhen:
        formula(e.condition, scope);
        effect(e.children[0], scope);
        return;
      case Effect::Kind::kIncrease:
        if (e.value.kind == NumericExpr::Kind::kFunction) {
          function(e.value.function, scope);
          if (e.value.function.predicate == "total-cost")
            fail(e.value.loc, "total-cost cannot be increased by itself");
        } else if (e.value.value < 0) {
          fail(e.value.loc, "action costs must not be negative");
        }
        return;
    }
  }

  /// Declarations with typed parameters: names unique, parameter types known.
  template <class Decl>
  void declarations(const std::vector<Decl>& decls, const std::string& what,
                    bool uniqueParams) const {
    std::unordered_map<std::string, Loc> seen;
    for (const Decl& p : decls) {
      auto prev = seen.find(p.name);
      if (prev != seen.end())
        fail(p.loc, "duplicate " + what + " '" + p.name + "' (first declared at line " +
                        std::to_string(prev->second.line) + ")");
      seen[p.name] = p.loc;
      // Parameter names of predicate declarations carry no meaning (IPC domains repeat them).
      if (uniqueParams) {
        Scope s;
        bind(p.params, &s, what + " " + p.name);
      } else {
        for (const TypedName& v : p.params) checkTypes(v);
      }
    }
  }

 private:
  const Domain& d_;
  const Universe& u_;
  const std::string& file_;
  std::unordered_map<std::string, const PredicateDecl*> preds_;
  std::unordered_map<std::string, const FunctionDecl*> funcs_;
  std::unordered_set<std::string> derived_;
};

}  // namespace

void checkDomain(const Domain& d) {
  Universe u(d);
  Checker c(d, u, d.file);
  c.declarations(d.predicates, "predicate", false);
  c.declarations(d.functions, "function", false);
  c.declarations(d.actions, "action", true);
  for (const FunctionDecl& f : d.functions)
    if (d.findPredicate(f.name))
      c.fail(f.loc, "'" + f.name + "' is declared both as a predicate and as a function");
  for (const Action& a : d.actions) {
    Scope s;
    c.bind(a.params, &s, "action " + a.name);
    c.formula(a.precondition, s);
    c.effect(a.effect, s);
  }
  for (const DerivedRule& r : d.derived) {
    const PredicateDecl* p = d.findPredicate(r.predicate);
    if (!p) c.fail(r.loc, "derived predicate '" + r.predicate + "' is not declared in :predicates");
    if (p->params.size() != r.params.size())
      c.fail(r.loc, "wrong number of parameters for derived predicate " + r.predicate +
                        ": expected " + std::to_string(p->params.size()) + ", found " +
                        std::to_string(r.params.size()));
    Scope s;
    c.bind(r.params, &s, "derived predicate " + r.predicate);
    c.formula(r.body, s);
  }
}

void checkProblem(const Domain& d, const Problem& p) {
  if (p.domainName != d.name)
    throw InputError(p.where(p.domainNameLoc), "problem " + p.name + " is for domain '" + p.domainName +
                                         "' but the domain is '" + d.name + "'");
  for (const TypedName& o : p.objects)
    for (const std::string& t : o.types) {
      bool known = t == "object";
      for (const TypedName& dt : d.types) known = known || dt.name == t || [&] {
        for (const std::string& pt : dt.types)
          if (pt == t) return true;
        return false;
      }();
      if (!known) throw InputError(p.where(o.loc), "unknown type '" + t + "' of object " + o.name);
    }
  Universe u(d, &p);
  Checker c(d, u, p.file);
  Scope none;
  for (const Atom& a : p.init) {
    if (a.predicate == "=") c.fail(a.loc, "'=' cannot appear in :init");
    const PredicateDecl* decl = d.findPredicate(a.predicate);
    if (!decl) c.fail(a.loc, "unknown predicate '" + a.predicate + "'");
    if (d.isDerived(a.predicate))
      c.fail(a.loc, "derived predicate " + a.predicate + " cannot be listed in :init");
    if (a.args.size() != decl->params.size())
      c.fail(a.loc, "wrong number of arguments for predicate " + a.predicate + ": expected " +
                        std::to_string(decl->params.size()) + ", found " +
                        std::to_string(a.args.size()));
    for (const Term& t : a.args) {
      if (t.isVariable()) c.fail(t.loc, "variables are not allowed in :init");
      if (u.findObject(t.name) < 0) c.fail(t.loc, "unknown object '" + t.name + "'");
    }
  }
  for (const FunctionValue& v : p.initValues) {
    for (const Term& t : v.function.args)
      if (t.isVariable()) c.fail(t.loc, "variables are not allowed in :init");
    c.function(v.function, none);
  }
  c.formula(p.goal, none);
}

const PredicateDecl* Domain::findPredicate(const std::string& n) const {
  for (const auto& p : predicates)
    if (p.name == n) return &p;
  return nullptr;
}

const FunctionDecl* Domain::findFunction(const std::string& n) const {
  for (const auto& f : functions)
    if (f.name == n) return &f;
  return nullptr;
}

const Action* Domain::findAction(const std::string& n) const {
  for (const auto& a : actions)
    if (a.name == n) return &a;
  return nullptr;
}

bool Domain::isDerived(const std::string& predicate) const {
  for (const auto& r : derived)
    if (r.predicate == predicate) return true;
  return false;
}

}  // namespace corvid::pddl
