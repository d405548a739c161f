#include "lgp/lgp_task.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "common/diagnostics.hpp"
#include "lgp/geometric_predicates.hpp"

namespace corvid::lgp {

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
}

/// The spelling of `name` as written in `text` at or shortly after `loc` (PDDL is
/// case-insensitive and the AST stores lowercase; results keep the author's spelling).
std::string spelling(const std::string& text, const pddl::Loc& loc, const std::string& name) {
  if (text.empty() || loc.line <= 0) return name;
  std::size_t pos = 0;
  for (int l = 1; l < loc.line && pos != std::string::npos; ++l) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  if (pos == std::string::npos) return name;
  pos += static_cast<std::size_t>(std::max(0, loc.column - 1));
  std::string window = lower(text.substr(pos, 400));
  for (std::size_t at = window.find(name); at != std::string::npos;
       at = window.find(name, at + 1)) {
    bool startOk = at == 0 || !isNameChar(window[at - 1]);
    bool endOk = at + name.size() >= window.size() || !isNameChar(window[at + name.size()]);
    if (startOk && endOk) return text.substr(pos + at, name.size());
  }
  return name;
}

std::string tryRead(const std::string& path) {
  if (path.empty()) return {};
  try {
    return readFile(path);
  } catch (const std::exception&) {
    return {};
  }
}

void checkFormula(const pddl::Domain& d, const std::string& file, const pddl::Formula& f,
                  const char* where) {
  if (f.kind == pddl::Formula::Kind::kAtom) {
    GeometricMatch m = matchGeometric(f.atom.predicate);
    if (m.info) {
      throw InputError(SourceLocation{file, f.atom.loc.line, f.atom.loc.column},
                       "geometric predicate '" + f.atom.predicate + "' in " + where +
                           ": geometric predicates are decided by the path optimisation "
                           "and may appear only in action effects");
    }
  }
  for (const auto& c : f.children) checkFormula(d, file, c, where);
}

void checkArity(const std::string& file, const pddl::Atom& a, const GeometricPredicate& g) {
  if (static_cast<int>(a.args.size()) != g.arity) {
    std::ostringstream s;
    s << "geometric predicate '" << a.predicate << "' takes " << g.arity << " argument"
      << (g.arity == 1 ? "" : "s") << " (" << g.roles << "), got " << a.args.size();
    throw InputError(SourceLocation{file, a.loc.line, a.loc.column}, s.str());
  }
}

void checkEffect(const pddl::Domain& d, const pddl::Effect& e, bool nested) {
  using K = pddl::Effect::Kind;
  switch (e.kind) {
    case K::kAnd:
      for (const auto& c : e.children) checkEffect(d, c, nested);
      return;
    case K::kForall:
      for (const auto& c : e.children) checkEffect(d, c, true);
      return;
    case K::kWhen:
      checkFormula(d, d.file, e.condition, "a when-condition");
      for (const auto& c : e.children) checkEffect(d, c, true);
      return;
    case K::kAdd:
    case K::kDelete: {
      GeometricMatch m = matchGeometric(e.atom.predicate);
      if (!m.info) return;
      checkArity(d.file, e.atom, *m.info);
      SourceLocation at{d.file, e.atom.loc.line, e.atom.loc.column};
      if (e.kind == K::kDelete)
        throw InputError(at, "geometric predicate '" + e.atom.predicate +
                                 "' deleted: mode effects end by the next switch of the "
                                 "object, they are never deleted");
      if (m.during && m.info->isSwitch)
        throw InputError(at, "'" + e.atom.predicate + "': the -during form is for "
                             "constraints (touch, impulse, inside, above); switches always "
                             "persist");
      if (nested)
        throw InputError(at, "geometric predicate '" + e.atom.predicate +
                                 "' under forall or when: mode effects must be "
                                 "unconditional literals of the action's effect",
                         ExitCode::kUnsupported);
      return;
    }
    case K::kIncrease:
      return;
  }
}

void collectGeometric(const pddl::Effect& e, std::vector<const pddl::Atom*>& out,
                      std::vector<bool>& during) {
  if (e.kind == pddl::Effect::Kind::kAnd) {
    for (const auto& c : e.children) collectGeometric(c, out, during);
  } else if (e.kind == pddl::Effect::Kind::kAdd) {
    GeometricMatch m = matchGeometric(e.atom.predicate);
    if (m.info) {
      out.push_back(&e.atom);
      during.push_back(m.during);
    }
  }
}

struct Schema {
  const pddl::Action* action = nullptr;
  std::string spelledName;
  std::vector<const pddl::Atom*> geometric;
  std::vector<bool> during;
};

}  // namespace

void checkGeometricUse(const pddl::Domain& d) {
  for (const auto& p : d.predicates) {
    GeometricMatch m = matchGeometric(p.name);
    if (m.info && static_cast<int>(p.params.size()) != m.info->arity) {
      std::ostringstream s;
      s << "geometric predicate '" << p.name << "' declared with " << p.params.size()
        << " parameter" << (p.params.size() == 1 ? "" : "s") << "; Table I gives it "
        << m.info->arity << " (" << m.info->roles << ")";
      throw InputError(d.where(p.loc), s.str());
    }
  }
  for (const auto& a : d.actions) {
    checkFormula(d, d.file, a.precondition, "a precondition");
    checkEffect(d, a.effect, false);
  }
  for (const auto& r : d.derived) checkFormula(d, d.file, r.body, "a derived-predicate body");
}

LgpTask translateLgpTask(const pddl::Domain& domain, const pddl::Problem& problem,
                         const task::GroundTask& ground, const TranslateOptions& options) {
  checkGeometricUse(domain);
  checkFormula(domain, problem.file, problem.goal, "the goal");

  const std::string domainText = tryRead(domain.file);
  const std::string problemText = tryRead(problem.file);

  // PDDL name (lowercase) -> scene frame name.
  std::map<std::string, std::string> frameOf;
  std::map<std::string, std::string> sceneByLower;
  for (const auto& f : options.sceneFrames) sceneByLower[lower(f)] = f;
  auto addName = [&](const pddl::TypedName& n, const std::string& file, const std::string& text) {
    if (options.sceneFrames.empty()) {
      frameOf[n.name] = spelling(text, n.loc, n.name);
      return;
    }
    auto it = sceneByLower.find(n.name);
    if (it == sceneByLower.end()) {
      std::string known;
      for (const auto& f : options.sceneFrames) known += (known.empty() ? "" : ", ") + f;
      throw InputError(SourceLocation{file, n.loc.line, n.loc.column},
                       "object '" + n.name + "' has no frame in the scene (scene frames: " +
                           known + ")");
    }
    frameOf[n.name] = it->second;
  };
  for (const auto& c : domain.constants) addName(c, domain.file, domainText);
  for (const auto& o : problem.objects) addName(o, problem.file, problemText);
  auto frame = [&](const std::string& n) {
    auto it = frameOf.find(n);
    return it == frameOf.end() ? n : it->second;
  };

  // Rigid groups from the problem's partOf facts (union-find over names).
  std::map<std::string, std::string> groupParent;
  std::function<std::string(const std::string&)> root = [&](const std::string& x) {
    auto it = groupParent.find(x);
    if (it == groupParent.end() || it->second == x) return x;
    return it->second = root(it->second);
  };
  for (const auto& a : problem.init) {
    if (a.predicate == "partof" && a.args.size() == 2) {
      std::string r0 = root(a.args[0].name), r1 = root(a.args[1].name);
      if (r0 != r1) groupParent[r0] = r1;
    }
  }

  std::map<std::string, Schema> schemas;
  for (const auto& a : domain.actions) {
    Schema s;
    s.action = &a;
    s.spelledName = spelling(domainText, a.loc, a.name);
    collectGeometric(a.effect, s.geometric, s.during);
    schemas[a.name] = std::move(s);
  }

  LgpTask out;
  out.symbolic = ground;
  std::vector<bool> geometricFact(ground.facts.size(), false);
  for (std::size_t i = 0; i < ground.facts.size(); ++i)
    geometricFact[i] = matchGeometric(ground.facts[i].predicate).info != nullptr;
  auto keepFact = [&](task::FactId f) { return f < 0 || !geometricFact[f]; };

  out.symbolic.init.clear();
  for (auto f : ground.init)
    if (keepFact(f)) out.symbolic.init.push_back(f);
  for (auto& op : out.symbolic.operators) {
    std::vector<task::Effect> kept;
    for (auto& e : op.effects)
      if (keepFact(e.fact)) kept.push_back(std::move(e));
    op.effects = std::move(kept);
  }

  for (const auto& op : ground.operators) {
    auto it = schemas.find(op.name);
    if (it == schemas.end())
      throw InputError(SourceLocation{domain.file, 0, 0},
                       "ground operator " + op.str() + " has no action in the domain");
    const Schema& s = it->second;
    const auto& params = s.action->params;
    std::map<std::string, std::string> binding;
    for (std::size_t i = 0; i < params.size() && i < op.args.size(); ++i)
      binding[params[i].name] = op.args[i];

    pathopt::SkeletonStep step;
    step.action = s.spelledName;
    std::set<std::string> related;
    for (const auto& a : op.args) {
      step.args.push_back(frame(a));
      std::string r = root(a);
      for (const auto& kv : frameOf)
        if (root(kv.first) == r) related.insert(kv.second);
      related.insert(frame(a));
    }
    for (std::size_t g = 0; g < s.geometric.size(); ++g) {
      const pddl::Atom& atom = *s.geometric[g];
      GeometricMatch m = matchGeometric(atom.predicate);
      pathopt::ModeEffect eff;
      eff.predicate = m.info->predicate;
      eff.persistent = m.info->isSwitch || s.during[g];
      for (const auto& t : atom.args) {
        std::string n = t.isVariable() ? binding[t.name] : t.name;
        eff.frames.push_back(frame(n));
      }
      step.effects.push_back(std::move(eff));
    }
    out.steps.push_back(std::move(step));
    for (const auto& r : options.robotFrames) related.erase(r);
    out.relatedFrames.emplace_back(related.begin(), related.end());
    out.stepCost.push_back(ground.hasActionCosts ? op.cost : options.stepCost);
  }

  // Goal literals, in scene spelling (conjunctions of literals; other forms are kept as the
  // grounder's goal and only printed).
  std::function<void(const pddl::Formula&, bool)> addGoal = [&](const pddl::Formula& f,
                                                                 bool neg) {
    using K = pddl::Formula::Kind;
    if (f.kind == K::kAnd) {
      for (const auto& c : f.children) addGoal(c, neg);
    } else if (f.kind == K::kNot && !f.children.empty()) {
      addGoal(f.children[0], !neg);
    } else if (f.kind == K::kAtom) {
      LgpTask::GoalLiteral lit;
      lit.predicate = f.atom.predicate;
      lit.negated = neg;
      std::string text = "(" + f.atom.predicate;
      for (const auto& t : f.atom.args) {
        lit.frames.push_back(frame(t.name));
        text += " " + frame(t.name);
      }
      text += ")";
      out.goalText.push_back(neg ? "(not " + text + ")" : text);
      out.goal.push_back(std::move(lit));
    }
  };
  addGoal(problem.goal, false);
  return out;
}

}  // namespace corvid::lgp
