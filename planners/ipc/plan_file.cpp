#include "planners/ipc/plan_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "common/diagnostics.hpp"

namespace corvid::external {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isNameChar(char c) {
  return !std::isspace(static_cast<unsigned char>(c)) && c != '(' && c != ')' && c != ';' &&
         c != '[' && c != ']';
}

std::optional<double> costFromComment(const std::string& comment) {
  std::string c = lower(comment);
  auto k = c.find("cost");
  if (k == std::string::npos) return std::nullopt;
  auto eq = c.find('=', k);
  if (eq == std::string::npos) return std::nullopt;
  const char* start = c.c_str() + eq + 1;
  char* end = nullptr;
  double v = std::strtod(start, &end);
  if (end == start || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::string PlanStepText::str() const {
  std::string s = "(" + name;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

PlanText parsePlanText(const std::string& text, const std::string& file) {
  PlanText plan;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    auto fail = [&](std::size_t col, const std::string& what) {
      throw InputError(SourceLocation{file, lineNo, static_cast<int>(col) + 1},
                       "malformed plan: " + what);
    };
    std::size_t i = 0;
    const std::size_t n = line.size();
    auto skipSpace = [&] {
      while (i < n && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    };
    while (true) {
      skipSpace();
      if (i >= n) break;
      if (line[i] == ';') {
        if (auto c = costFromComment(line.substr(i + 1))) plan.declaredCost = c;
        break;
      }
      if (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.') {
        // A step number or start time, which must be followed by ':'.
        std::size_t j = i;
        while (j < n && (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.'))
          ++j;
        std::size_t k = j;
        while (k < n && std::isspace(static_cast<unsigned char>(line[k]))) ++k;
        if (k >= n || line[k] != ':') fail(i, "expected ':' after the step time");
        i = k + 1;
        continue;
      }
      if (line[i] == '[') {
        auto close = line.find(']', i);
        if (close == std::string::npos) fail(i, "unclosed '[' of a duration");
        i = close + 1;
        continue;
      }
      if (line[i] != '(') fail(i, "expected '(' opening a plan step");
      std::size_t open = i++;
      PlanStepText step;
      step.line = lineNo;
      std::vector<std::string> words;
      while (true) {
        skipSpace();
        if (i >= n) fail(open, "unclosed '(' (a plan step must be on one line)");
        if (line[i] == ')') {
          ++i;
          break;
        }
        if (!isNameChar(line[i])) fail(i, std::string("unexpected '") + line[i] + "' in a plan step");
        std::size_t j = i;
        while (j < n && isNameChar(line[j])) ++j;
        words.push_back(lower(line.substr(i, j - i)));
        i = j;
      }
      if (words.empty()) fail(open, "empty plan step '()'");
      step.name = words[0];
      step.args.assign(words.begin() + 1, words.end());
      plan.steps.push_back(std::move(step));
    }
  }
  return plan;
}

std::string formatPlanText(const std::vector<PlanStepText>& steps, double cost, bool unitCost) {
  std::ostringstream out;
  for (const auto& s : steps) out << s.str() << "\n";
  std::ostringstream c;
  c.precision(12);
  c << cost;
  out << "; cost = " << c.str() << (unitCost ? " (unit cost)" : " (general cost)") << "\n";
  return out.str();
}

}  // namespace corvid::external
