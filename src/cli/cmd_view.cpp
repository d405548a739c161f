// `corvid view`: writes a self-contained HTML page that shows a trajectory (or, for a run
// folder, a gallery of all its solutions) in 3D. See docs/viewer.md.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "common/args.hpp"
#include "common/diagnostics.hpp"
#include "viewer/page.hpp"

namespace fs = std::filesystem;

namespace {

using corvid::InputError;
using corvid::SourceLocation;

// Checks what the viewer relies on, so a bad file fails here with its name rather than as
// a blank page.
nlohmann::json checkedTrajectory(const std::string& text, const std::string& file) {
  auto fail = [&](const std::string& what) { return InputError(SourceLocation{file, 0, 0}, what); };
  auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw fail("not valid JSON");
  if (!j.is_object() || j.value("format", "") != "corvid-trajectory/1")
    throw fail("expected \"format\": \"corvid-trajectory/1\"");
  if (!j.contains("slices") || !j["slices"].is_number_integer() || j["slices"].get<int>() < 1)
    throw fail("expected \"slices\": a positive whole number");
  const auto slices = j["slices"].get<std::size_t>();
  // A keyframe path (a bound's, `corvid solve --bound-paths`) gives each slice's time instead
  // of a time step.
  const bool keyframes = j.contains("times");
  if (keyframes) {
    const auto& times = j["times"];
    bool ok = times.is_array() && times.size() == slices;
    for (std::size_t k = 0; ok && k < times.size(); ++k)
      ok = times[k].is_number() && (k == 0 || times[k].get<double>() >= times[k - 1].get<double>());
    if (!ok) throw fail("expected \"times\": one non-decreasing time per slice (" +
                        std::to_string(slices) + ")");
  }
  if (!j.contains("dt") || !j["dt"].is_number() || j["dt"].get<double>() < 0 ||
      (!keyframes && j["dt"].get<double>() == 0))
    throw fail("expected \"dt\": a positive number of seconds");
  if (!j.contains("frames") || !j["frames"].is_array()) throw fail("expected a \"frames\" list");
  for (const auto& f : j["frames"]) {
    std::string name = f.value("name", "?");
    if (!f.contains("poses") || !f["poses"].is_array() || f["poses"].size() != slices)
      throw fail("frame '" + name + "': expected " + std::to_string(slices) +
                 " poses, one per slice");
    for (const auto& p : f["poses"])
      if (!p.is_array() || p.size() != 7)
        throw fail("frame '" + name + "': a pose is [x, y, z, qw, qx, qy, qz]");
  }
  if (j.contains("skeleton") && !j["skeleton"].is_array())
    throw fail("expected \"skeleton\" to be a list");
  return j;
}

corvid::viewer::PageEntry entryFor(const fs::path& file, const std::string& label,
                                   const nlohmann::json* summarySolution) {
  corvid::viewer::PageEntry e;
  e.trajectoryJson = corvid::readFile(file.string());
  auto j = checkedTrajectory(e.trajectoryJson, file.string());
  e.label = label;
  e.cost = j.value("cost", 0.0);
  if (summarySolution && summarySolution->contains("cost") && (*summarySolution)["cost"].is_number())
    e.cost = (*summarySolution)["cost"].get<double>();
  e.skeleton = corvid::viewer::skeletonOf(e.trajectoryJson);
  return e;
}

int solutionNumber(const fs::path& dir) {
  std::string name = dir.filename().string();
  const std::string prefix = "solution-";
  if (name.compare(0, prefix.size(), prefix) != 0) return -1;
  try {
    std::size_t used = 0;
    int k = std::stoi(name.substr(prefix.size()), &used);
    return used == name.size() - prefix.size() ? k : -1;
  } catch (const std::exception&) {
    return -1;
  }
}

int run(int argc, char** argv) {
  std::string input, output, title;
  corvid::ArgParser args(
      "corvid view",
      "Writes one self-contained HTML file that shows a trajectory in 3D (three.js is inside "
      "the page; nothing is fetched when it opens): play, pause, scrub, the skeleton as a "
      "timeline. Given a run folder (with solution-K/trajectory.json), writes a gallery of "
      "all its solutions. PAGE.html#t=0.5 opens paused half-way, #s=K selects solution K.");
  args.positional("input", &input, "trajectory.json, or a run folder holding solution-K/");
  args.option("output", &output,
              "page to write (-o); default: view.html beside the trajectory, or "
              "gallery.html in the run folder");
  args.option("title", &title, "page title; default: the input path");
  std::vector<std::string> rest;
  for (int i = 1; i < argc; ++i)
    rest.push_back(std::string(argv[i]) == "-o" ? "--output" : argv[i]);
  if (!args.parse(rest)) return 0;

  fs::path in(input);
  std::vector<corvid::viewer::PageEntry> entries;
  if (fs::is_directory(in) && !fs::exists(in / "trajectory.json")) {
    std::vector<std::pair<int, fs::path>> dirs;
    for (const auto& d : fs::directory_iterator(in)) {
      int k = solutionNumber(d.path());
      if (k >= 0 && fs::exists(d.path() / "trajectory.json")) dirs.emplace_back(k, d.path());
    }
    if (dirs.empty())
      throw InputError(SourceLocation{input, 0, 0},
                       "no solution-K/trajectory.json in this folder");
    std::sort(dirs.begin(), dirs.end());
    nlohmann::json summary;
    if (fs::exists(in / "summary.json"))
      summary = nlohmann::json::parse(corvid::readFile((in / "summary.json").string()), nullptr,
                                      false);
    for (const auto& [k, dir] : dirs) {
      const nlohmann::json* sol = nullptr;
      // solution-K is the K-th solution in the order found (1-based), as summary.json lists them.
      if (summary.is_object() && summary.contains("solutions") && summary["solutions"].is_array() &&
          k >= 1 && static_cast<std::size_t>(k) <= summary["solutions"].size())
        sol = &summary["solutions"][static_cast<std::size_t>(k - 1)];
      entries.push_back(entryFor(dir / "trajectory.json", "solution " + std::to_string(k), sol));
    }
    if (output.empty()) output = (in / "gallery.html").string();
  } else {
    fs::path file = fs::is_directory(in) ? in / "trajectory.json" : in;
    std::string label = file.parent_path().filename().string();
    entries.push_back(entryFor(file, label.empty() ? file.filename().string() : label, nullptr));
    if (output.empty()) output = (file.parent_path() / "view.html").string();
  }
  if (title.empty()) title = "corvid: " + input;
  corvid::writeFileAtomic(output, corvid::viewer::viewerPage(title, entries));
  std::cout << "wrote " << output << " (" << entries.size()
            << (entries.size() == 1 ? " trajectory" : " trajectories") << ")\n";
  return 0;
}

}  // namespace

CORVID_COMMAND(view, "write a self-contained 3D HTML view of a trajectory or a run's solutions",
               run);
