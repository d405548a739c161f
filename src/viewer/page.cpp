#include "viewer/page.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "viewer/assets.hpp"

namespace corvid::viewer {

namespace {

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Inside <script type="application/json"> only "</" could end the element early; JSON
// allows "<\/" in strings, and "</" cannot occur outside strings.
std::string scriptSafe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') out += '\\';
  }
  return out;
}

void replaceOnce(std::string& text, const std::string& slot, const std::string& value) {
  auto at = text.find(slot);
  if (at == std::string::npos) throw std::logic_error("viewer template lacks " + slot);
  text.replace(at, slot.size(), value);
}

}  // namespace

std::string skeletonOf(const std::string& trajectoryJson) {
  auto j = nlohmann::json::parse(trajectoryJson, nullptr, false);
  std::string out;
  if (j.is_discarded() || !j.contains("skeleton")) return out;
  for (const auto& step : j["skeleton"]) {
    if (!out.empty()) out += ' ';
    out += '(' + step.value("action", std::string("?"));
    for (const auto& a : step.value("args", std::vector<std::string>{})) out += ' ' + a;
    out += ')';
  }
  return out;
}

std::string viewerPage(const std::string& title, const std::vector<PageEntry>& entries) {
  if (entries.empty()) throw std::invalid_argument("a viewer page needs a trajectory");
  nlohmann::json data;
  data["title"] = title;
  data["solutions"] = nlohmann::json::array();
  for (const auto& e : entries) {
    auto traj = nlohmann::json::parse(e.trajectoryJson, nullptr, false);
    if (traj.is_discarded()) throw std::invalid_argument(e.label + ": not valid JSON");
    data["solutions"].push_back(
        {{"label", e.label}, {"cost", e.cost}, {"skeleton", e.skeleton}, {"trajectory", traj}});
  }
  std::string page = asset("template.html");
  replaceOnce(page, "@CORVID_TITLE@", htmlEscape(title));
  replaceOnce(page, "@CORVID_DATA@", scriptSafe(data.dump()));
  replaceOnce(page, "@CORVID_BUNDLE@", asset("viewer.js"));
  return page;
}

}  // namespace corvid::viewer
