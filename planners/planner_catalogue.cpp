#include "planners/planner_catalogue.hpp"

#include <cctype>
#include <cstdlib>
#include <sstream>

#include "common/args.hpp"

namespace corvid::planners {

namespace {

using Kind = OptionDeclaration::Kind;

OptionDeclaration heuristicOption(const std::string& def, const std::string& help) {
  return {"h", Kind::kHeuristic, def, 0, 0, {}, help};
}
OptionDeclaration costOption() {
  return {"cost", Kind::kChoice, "normal", 0, 0, {"normal", "one", "plusone"},
          "operator costs the heuristic uses: the task's, all 1, or cost+1 (normal keeps "
          "admissible heuristics admissible)"};
}

}  // namespace

const std::vector<ComponentDeclaration>& searchDeclarations() {
  static const std::vector<ComponentDeclaration> decls = {
      {"astar",
       "A* (f = g + h, ties broken by smaller h, then FIFO); reopens closed states; optimal "
       "with an admissible heuristic",
       {heuristicOption("lmcut", "heuristic")}},
      {"wastar",
       "weighted A* (f = g + w*h), reopening closed states",
       {heuristicOption("ff", "heuristic"),
        {"w", Kind::kDouble, "2", 1, 1000, {}, "weight of h"},
        {"preferred", Kind::kBool, "false", 0, 0, {}, "extra queue of preferred successors"},
        {"boost", Kind::kInt, "1000", 0, 1000000, {}, "preferred-queue boost on progress"}}},
      {"eager-gbfs",
       "eager greedy best-first search on h (evaluates every generated state)",
       {heuristicOption("ff", "heuristic"),
        {"preferred", Kind::kBool, "false", 0, 0, {}, "extra queue of preferred successors"},
        {"boost", Kind::kInt, "1000", 0, 1000000, {}, "preferred-queue boost on progress"}}},
      {"lazy-gbfs",
       "lazy greedy best-first search: successors are queued with the parent's h and "
       "evaluated when popped; dual queue with preferred operators and boosting",
       {heuristicOption("ff", "heuristic"),
        {"preferred", Kind::kBool, "true", 0, 0, {}, "use the heuristic's preferred operators"},
        {"boost", Kind::kInt, "1000", 0, 1000000, {},
         "priority bonus of the preferred queue whenever h improves"},
        {"preferred_first", Kind::kBool, "false", 0, 0, {},
         "queue preferred successors before the others"},
        {"randomize", Kind::kBool, "false", 0, 0, {},
         "shuffle successors (with --seed); the only randomised choice"}}},
      {"bfs", "breadth-first search, goal test at generation; optimal in plan length", {}},
      {"anytime",
       "anytime: lazy greedy search on h with preferred operators, then restarting "
       "weighted A* on `improve` with w = 5, 3, 2, 1 (then A* repeated) pruning states whose "
       "g reaches the best cost so far, until the limit or the search space is exhausted",
       {heuristicOption("ff", "heuristic of the first (lazy greedy) phase"),
        {"improve", Kind::kHeuristic, "ff(cost=plusone)", 0, 0, {},
         "heuristic of the weighted A* phases (cost-aware)"},
        {"preferred", Kind::kBool, "true", 0, 0, {}, "preferred operators in every phase"}}},
  };
  return decls;
}

const std::vector<ComponentDeclaration>& heuristicDeclarations() {
  static const std::vector<ComponentDeclaration> decls = {
      {"blind", "0 in goal states, the cheapest operator cost elsewhere; admissible", {}},
      {"hmax", "h_max, max over precondition costs in the delete relaxation; admissible",
       {costOption()}},
      {"hadd", "h_add, sum over precondition costs in the delete relaxation", {costOption()}},
      {"ff",
       "h_FF, cost of a relaxed plan along h_add supporters; preferred operators are the "
       "relaxed plan's operators applicable in the state",
       {costOption()}},
      {"lmcut",
       "LM-cut, admissible; with conditional effects: max(LM-cut with conditions dropped, "
       "h_max)",
       {}},
  };
  return decls;
}

const char* defaultPlannerSpec() { return "lazy-gbfs(ff(cost=one),preferred=true)"; }

namespace {

struct SpecNode {
  std::string name;
  size_t column = 0;
  std::vector<std::pair<std::string, SpecNode>> args;
};

class SpecParser {
 public:
  explicit SpecParser(const std::string& text) : text_(text) {}
  SpecNode parse() {
    SpecNode n = node();
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return n;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw UsageError("planner spec '" + text_ + "', column " + std::to_string(pos_ + 1) + ": " +
                     what);
  }
  void skipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  std::string word() {
    skipSpace();
    size_t start = pos_;
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '-' ||
            text_[pos_] == '_' || text_[pos_] == '.' || text_[pos_] == '+'))
      ++pos_;
    if (start == pos_) fail("expected a name or a value");
    std::string w = text_.substr(start, pos_ - start);
    for (auto& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return w;
  }
  SpecNode node() {
    SpecNode n;
    skipSpace();
    n.column = pos_ + 1;
    n.name = word();
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == '(') {
      ++pos_;
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == ')') {
        ++pos_;
        return n;
      }
      for (;;) {
        SpecNode first = node();
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == '=') {
          if (!first.args.empty()) fail("an option name cannot take arguments");
          ++pos_;
          n.args.emplace_back(first.name, node());
        } else {
          n.args.emplace_back("", std::move(first));
        }
        skipSpace();
        if (pos_ < text_.size() && text_[pos_] == ',') {
          ++pos_;
          continue;
        }
        if (pos_ < text_.size() && text_[pos_] == ')') {
          ++pos_;
          break;
        }
        fail("expected ',' or ')'");
      }
    }
    return n;
  }

  const std::string& text_;
  size_t pos_ = 0;
};

std::string names(const std::vector<ComponentDeclaration>& decls) {
  std::string s;
  for (const auto& d : decls) s += (s.empty() ? "" : ", ") + d.name;
  return s;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

ComponentConfig resolve(const SpecNode& node, const std::vector<ComponentDeclaration>& decls,
                        const char* what);

std::string checkValue(const ComponentDeclaration& comp, const OptionDeclaration& opt,
                       const SpecNode& value, ComponentConfig* nested) {
  auto bad = [&](const std::string& why) -> UsageError {
    return UsageError(comp.name + ": option " + opt.name + " " + why);
  };
  if (opt.kind == Kind::kHeuristic) {
    *nested = resolve(value, heuristicDeclarations(), "heuristic");
    return nested->canonical();
  }
  if (!value.args.empty()) throw bad("takes a plain value, got '" + value.name + "(...)'");
  const std::string& v = value.name;
  switch (opt.kind) {
    case Kind::kBool:
      if (v == "true" || v == "false") return v;
      throw bad("expects true or false, got '" + v + "'");
    case Kind::kChoice: {
      for (const auto& c : opt.choices)
        if (c == v) return v;
      std::string list;
      for (const auto& c : opt.choices) list += (list.empty() ? "" : ", ") + c;
      throw bad("takes one of " + list + ", got '" + v + "'");
    }
    case Kind::kInt:
    case Kind::kDouble: {
      char* end = nullptr;
      double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') throw bad("expects a number, got '" + v + "'");
      if (opt.kind == Kind::kInt && x != static_cast<double>(static_cast<long long>(x)))
        throw bad("expects a whole number, got '" + v + "'");
      if (x < opt.lo || x > opt.hi)
        throw bad("must lie in [" + formatNumber(opt.lo) + ", " + formatNumber(opt.hi) +
                  "], got " + v);
      return formatNumber(x);
    }
    case Kind::kHeuristic: break;
  }
  return v;
}

ComponentConfig resolve(const SpecNode& node, const std::vector<ComponentDeclaration>& decls,
                        const char* what) {
  const ComponentDeclaration* decl = nullptr;
  for (const auto& d : decls)
    if (d.name == node.name) decl = &d;
  if (!decl)
    throw UsageError(std::string("unknown ") + what + " '" + node.name + "' (known: " +
                     names(decls) + ")");
  std::vector<const SpecNode*> given(decl->options.size(), nullptr);
  size_t nextPositional = 0;
  for (const auto& [key, value] : node.args) {
    size_t index = decl->options.size();
    if (key.empty()) {
      if (nextPositional >= decl->options.size())
        throw UsageError(decl->name + ": too many arguments");
      index = nextPositional++;
    } else {
      for (size_t i = 0; i < decl->options.size(); ++i)
        if (decl->options[i].name == key) index = i;
      if (index == decl->options.size()) {
        std::string list;
        for (const auto& o : decl->options) list += (list.empty() ? "" : ", ") + o.name;
        throw UsageError(decl->name + ": unknown option '" + key + "'" +
                         (list.empty() ? " (it takes none)" : " (options: " + list + ")"));
      }
    }
    if (given[index]) throw UsageError(decl->name + ": option " + key + " given twice");
    given[index] = &value;
  }
  ComponentConfig c;
  c.name = decl->name;
  for (size_t i = 0; i < decl->options.size(); ++i) {
    const auto& opt = decl->options[i];
    SpecNode defaultNode;
    const SpecNode* v = given[i];
    if (!v) {
      defaultNode = SpecParser(opt.defaultValue).parse();
      v = &defaultNode;
    }
    ComponentConfig nested;
    c.values.emplace_back(opt.name, checkValue(*decl, opt, *v, &nested));
    if (opt.kind == Kind::kHeuristic) {
      c.nested.push_back(std::move(nested));
      c.nestedOption.push_back(opt.name);
    }
  }
  return c;
}

}  // namespace

const std::string& ComponentConfig::value(const std::string& option) const {
  for (const auto& [k, v] : values)
    if (k == option) return v;
  throw std::logic_error(name + " has no option " + option);
}

const ComponentConfig& ComponentConfig::heuristic(const std::string& option) const {
  for (size_t k = 0; k < nested.size(); ++k)
    if (nestedOption[k] == option) return nested[k];
  throw std::logic_error(name + " has no heuristic option " + option);
}

double ComponentConfig::number(const std::string& option) const {
  return std::strtod(value(option).c_str(), nullptr);
}

std::string ComponentConfig::canonical() const {
  if (values.empty()) return name;
  std::string s = name + "(";
  for (size_t i = 0; i < values.size(); ++i)
    s += (i ? "," : "") + values[i].first + "=" + values[i].second;
  return s + ")";
}

ComponentConfig parseSearchSpec(const std::string& spec) {
  return resolve(SpecParser(spec).parse(), searchDeclarations(), "search");
}

ComponentConfig parseHeuristicSpec(const std::string& spec) {
  return resolve(SpecParser(spec).parse(), heuristicDeclarations(), "heuristic");
}

std::string plannerCatalogueHelp() {
  std::ostringstream s;
  auto list = [&](const char* title, const std::vector<ComponentDeclaration>& decls) {
    s << title << ":\n";
    for (const auto& d : decls) {
      s << "  " << d.name;
      if (!d.options.empty()) {
        s << "(";
        for (size_t i = 0; i < d.options.size(); ++i)
          s << (i ? ", " : "") << d.options[i].name << "=" << d.options[i].defaultValue;
        s << ")";
      }
      s << "\n      " << d.summary << "\n";
      for (const auto& o : d.options) {
        s << "      " << o.name << ": " << o.help;
        if (o.kind == Kind::kInt || o.kind == Kind::kDouble)
          s << " [" << formatNumber(o.lo) << ", " << formatNumber(o.hi) << "]";
        if (o.kind == Kind::kChoice) {
          s << " {";
          for (size_t i = 0; i < o.choices.size(); ++i) s << (i ? "|" : "") << o.choices[i];
          s << "}";
        }
        s << " (default " << o.defaultValue << ")\n";
      }
    }
  };
  list("searches", searchDeclarations());
  s << "\n";
  list("heuristics", heuristicDeclarations());
  s << "\nspec grammar: name[(arg, ..., option=value, ...)]; positional arguments fill the "
       "options in order; a heuristic option takes a heuristic spec, e.g. "
       "lazy-gbfs(ff(cost=one),boost=1000)\ndefault planner: "
    << defaultPlannerSpec() << "\n";
  return s.str();
}

}  // namespace corvid::planners
