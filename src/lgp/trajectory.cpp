#include "lgp/trajectory.hpp"

#include <nlohmann/json.hpp>

#include "common/diagnostics.hpp"
#include "lgp/geometric_predicates.hpp"

namespace corvid::lgp {

using nlohmann::json;

const TrajectoryFrame* Trajectory::find(const std::string& name) const {
  for (const auto& f : frames)
    if (f.name == name) return &f;
  return nullptr;
}

std::string trajectoryToJson(const Trajectory& t) {
  json j;
  j["format"] = "corvid-trajectory/1";
  j["dt"] = t.dt;
  j["gravity"] = t.gravity;
  j["slices"] = t.slices;
  if (!t.times.empty()) j["times"] = t.times;
  json sk = json::array();
  for (const auto& s : t.skeleton) {
    json e = {{"action", s.action}, {"args", s.args}, {"slice", s.slice}};
    json effects = json::array();
    for (const auto& m : s.effects)
      effects.push_back({{"predicate", geometricPredicate(m.predicate).camel},
                         {"frames", m.frames},
                         {"persistent", m.persistent}});
    e["effects"] = effects;
    sk.push_back(e);
  }
  j["skeleton"] = sk;
  json frames = json::array();
  for (const auto& f : t.frames) {
    json e = {{"name", f.name}, {"shape", f.shape}, {"size", f.size}, {"radius", f.radius},
              {"mass", f.mass}, {"color", f.color}, {"role", f.role}, {"poses", f.poses}};
    if (!f.modes.empty()) e["modes"] = f.modes;
    frames.push_back(e);
  }
  j["frames"] = frames;
  j["cost"] = t.cost;
  j["violation"] = {{"eq", t.eqViolation}, {"ineq", t.ineqViolation}};
  json goal = json::array();
  for (const auto& g : t.goal)
    goal.push_back({{"literal", g.literal},
                    {"predicate", g.predicate},
                    {"frames", g.frames},
                    {"negated", g.negated}});
  j["goal"] = goal;
  return j.dump(1) + "\n";
}

namespace {

pathopt::Predicate predicateFromName(const std::string& name, const std::string& file) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  GeometricMatch m = matchGeometric(lower);
  if (!m.info) throw InputError(SourceLocation{file, 0, 0}, "unknown predicate '" + name + "'");
  return m.info->predicate;
}

}  // namespace

Trajectory parseTrajectory(const std::string& text, const std::string& file) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(SourceLocation{file, 0, 0}, std::string("not valid JSON: ") + e.what());
  }
  try {
    if (j.value("format", "") != "corvid-trajectory/1")
      throw InputError(SourceLocation{file, 0, 0},
                       "expected \"format\": \"corvid-trajectory/1\"");
    Trajectory t;
    t.dt = j.at("dt").get<double>();
    t.gravity = j.at("gravity").get<std::array<double, 3>>();
    t.slices = j.at("slices").get<int>();
    if (j.contains("times")) {
      t.times = j.at("times").get<std::vector<double>>();
      if (static_cast<int>(t.times.size()) != t.slices)
        throw InputError(SourceLocation{file, 0, 0},
                         "\"times\" has " + std::to_string(t.times.size()) +
                             " entries, expected one per slice (" + std::to_string(t.slices) +
                             ")");
    }
    for (const auto& e : j.at("skeleton")) {
      TrajectorySwitch s;
      s.action = e.at("action").get<std::string>();
      s.args = e.at("args").get<std::vector<std::string>>();
      s.slice = e.at("slice").get<int>();
      if (e.contains("effects")) {
        for (const auto& m : e.at("effects")) {
          pathopt::ModeEffect me;
          me.predicate = predicateFromName(m.at("predicate").get<std::string>(), file);
          me.frames = m.at("frames").get<std::vector<std::string>>();
          me.persistent = m.value("persistent", false);
          s.effects.push_back(me);
        }
      }
      t.skeleton.push_back(s);
    }
    for (const auto& e : j.at("frames")) {
      TrajectoryFrame f;
      f.name = e.at("name").get<std::string>();
      f.shape = e.at("shape").get<std::string>();
      f.size = e.value("size", std::vector<double>{});
      f.radius = e.value("radius", 0.0);
      f.mass = e.value("mass", 0.0);
      f.color = e.value("color", std::vector<double>{});
      f.role = e.value("role", "");
      f.poses = e.at("poses").get<std::vector<Pose>>();
      if (e.contains("modes")) f.modes = e.at("modes").get<std::vector<std::string>>();
      if (static_cast<int>(f.poses.size()) != t.slices)
        throw InputError(SourceLocation{file, 0, 0},
                         "frame '" + f.name + "' has " + std::to_string(f.poses.size()) +
                             " poses, expected one per slice (" + std::to_string(t.slices) +
                             ")");
      if (!f.modes.empty() && static_cast<int>(f.modes.size()) != t.slices)
        throw InputError(SourceLocation{file, 0, 0},
                         "frame '" + f.name + "' has " + std::to_string(f.modes.size()) +
                             " modes, expected one per slice (" + std::to_string(t.slices) +
                             ")");
      t.frames.push_back(std::move(f));
    }
    t.cost = j.value("cost", 0.0);
    if (j.contains("violation")) {
      t.eqViolation = j["violation"].value("eq", 0.0);
      t.ineqViolation = j["violation"].value("ineq", 0.0);
    }
    if (j.contains("goal")) {
      for (const auto& g : j.at("goal")) {
        TrajectoryGoal tg;
        tg.literal = g.value("literal", "");
        tg.predicate = g.value("predicate", "");
        tg.frames = g.value("frames", std::vector<std::string>{});
        tg.negated = g.value("negated", false);
        t.goal.push_back(tg);
      }
    }
    return t;
  } catch (const json::exception& e) {
    throw InputError(SourceLocation{file, 0, 0}, std::string("malformed trajectory: ") + e.what());
  }
}

}  // namespace corvid::lgp
