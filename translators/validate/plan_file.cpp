#include "translators/validate/plan_file.hpp"

#include <cctype>

#include "translators/pddl/sexpr.hpp"

namespace corvid::validate {

namespace {

/// "12:", "0.001:" (the time stamp of the timed form).
bool isTimeStamp(const std::string& s) {
  if (s.size() < 2 || s.back() != ':') return false;
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (!(std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) return false;
  return true;
}

/// "[1]", "[0.500]" (the duration of the timed form).
bool isDuration(const std::string& s) { return s.size() >= 2 && s.front() == '[' && s.back() == ']'; }

}  // namespace

std::string PlanStep::str() const {
  std::string s = "(" + action;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::vector<PlanStep> parsePlan(const std::string& text, const std::string& file) {
  std::vector<PlanStep> steps;
  auto where = [&](const pddl::Loc& l) { return SourceLocation{file, l.line, l.column}; };
  for (const pddl::SExpr& e : pddl::readSExprs(text, file)) {
    if (e.isSymbol()) {
      if (isTimeStamp(e.symbol) || isDuration(e.symbol)) continue;
      throw InputError(where(e.loc), "expected a plan step (action arg ...), found '" + e.symbol + "'");
    }
    if (e.items.empty()) throw InputError(where(e.loc), "expected a plan step (action arg ...), found '()'");
    PlanStep s;
    s.where = where(e.loc);
    for (std::size_t i = 0; i < e.items.size(); ++i) {
      const pddl::SExpr& x = e.items[i];
      if (x.isList) throw InputError(where(x.loc), "expected an action or object name, found '(...)'");
      if (i == 0) {
        s.action = x.symbol;
      } else {
        s.args.push_back(x.symbol);
        s.argWhere.push_back(where(x.loc));
      }
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

std::vector<PlanStep> parsePlanFile(const std::string& path) { return parsePlan(readFile(path), path); }

}  // namespace corvid::validate
