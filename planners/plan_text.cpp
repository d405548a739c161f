#include "planners/plan_text.hpp"

#include <cctype>
#include <cmath>
#include <sstream>

namespace corvid::planners {

std::string formatPlanCost(double cost) {
  std::ostringstream s;
  if (cost == std::floor(cost) && std::fabs(cost) < 1e15)
    s << static_cast<long long>(cost);
  else
    s.precision(17), s << cost;
  return s.str();
}

std::string planText(const task::GroundTask& task, const Plan& plan) {
  std::string out;
  for (task::OperatorId op : plan.steps) {
    std::string line = task.operators.at(op).str();
    for (auto& c : line) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out += line + "\n";
  }
  out += "; cost = " + formatPlanCost(plan.cost) +
         (task.hasActionCosts ? " (general cost)\n" : " (unit cost)\n");
  return out;
}

}  // namespace corvid::planners
