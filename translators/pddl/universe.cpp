#include "translators/pddl/universe.hpp"

#include <algorithm>

namespace corvid::pddl {

Universe::Universe(const Domain& domain, const Problem* problem) {
  typeNames_.push_back("object");
  typeIds_["object"] = 0;
  auto declare = [&](const std::string& name) {
    auto it = typeIds_.find(name);
    if (it != typeIds_.end()) return it->second;
    int id = static_cast<int>(typeNames_.size());
    typeNames_.push_back(name);
    typeIds_[name] = id;
    return id;
  };
  // A type may be declared more than once; its parents accumulate (IPC domains do that).
  for (const TypedName& t : domain.types)
    if (t.name != "object") declare(t.name);
  for (const TypedName& t : domain.types)
    for (const std::string& p : t.types) declare(p);
  const int n = numTypes();
  std::vector<std::vector<int>> parents(n);
  for (const TypedName& t : domain.types) {
    int id = typeIds_[t.name];
    for (const std::string& p : t.types) {
      int pid = typeIds_[p];
      if (pid == id && id != 0)
        throw InputError(domain.where(t.loc), "type '" + t.name + "' is declared as its own parent");
      if (id != 0) parents[id].push_back(pid);
    }
  }
  ancestors_.assign(n, std::vector<bool>(n, false));
  for (int t = 0; t < n; ++t) {
    std::vector<int> stack{t};
    ancestors_[t][t] = true;
    ancestors_[t][0] = true;
    while (!stack.empty()) {
      int u = stack.back();
      stack.pop_back();
      for (int p : parents[u]) {
        if (p == t) {
          Loc loc;
          for (const TypedName& d : domain.types)
            if (d.name == typeNames_[t]) loc = d.loc;
          throw InputError(domain.where(loc), "the type hierarchy has a cycle through '" +
                                                  typeNames_[t] + "'");
        }
        if (!ancestors_[t][p]) {
          ancestors_[t][p] = true;
          stack.push_back(p);
        }
      }
    }
  }
  for (const TypedName& c : domain.constants) addObject(c, domain.file, false);
  if (problem)
    for (const TypedName& o : problem->objects) addObject(o, problem->file, true);
  objectsOfType_.assign(n, {});
  for (int o = 0; o < numObjects(); ++o)
    for (int t = 0; t < n; ++t)
      for (int d : objectTypes_[o])
        if (isSubtype(d, t)) {
          objectsOfType_[t].push_back(o);
          break;
        }
}

int Universe::typeId(const std::string& name, const Loc& loc, const std::string& file) const {
  auto it = typeIds_.find(name);
  if (it == typeIds_.end())
    throw InputError(SourceLocation{file, loc.line, loc.column}, "unknown type '" + name + "'");
  return it->second;
}

void Universe::addObject(const TypedName& o, const std::string& file, bool fromProblem) {
  std::vector<int> types;
  for (const std::string& t : o.types) types.push_back(typeId(t, o.loc, file));
  if (types.empty()) types.push_back(0);
  auto it = objectIds_.find(o.name);
  if (it != objectIds_.end()) {
    int prev = it->second;
    bool constantRepeated = fromProblem && !objectFromProblem_[prev];
    if (constantRepeated && objectTypes_[prev] == types) return;
    std::string first = constantRepeated ? "as a domain constant"
                                         : "at line " + std::to_string(objectLoc_[prev].line);
    throw InputError(SourceLocation{file, o.loc.line, o.loc.column},
                     "duplicate object '" + o.name + "' (first declared " + first +
                         (constantRepeated ? " with type " + describeType(prev) + ")" : ")"));
  }
  objectIds_[o.name] = numObjects();
  objects_.push_back(o.name);
  objectTypes_.push_back(std::move(types));
  objectFromProblem_.push_back(fromProblem ? 1 : 0);
  objectLoc_.push_back(o.loc);
}

int Universe::findObject(const std::string& name) const {
  auto it = objectIds_.find(name);
  return it == objectIds_.end() ? -1 : it->second;
}

int Universe::findType(const std::string& name) const {
  auto it = typeIds_.find(name);
  return it == typeIds_.end() ? -1 : it->second;
}

bool Universe::hasType(int object, const std::vector<std::string>& types) const {
  if (types.empty()) return true;
  for (const std::string& t : types) {
    int tid = findType(t);
    if (tid < 0) continue;
    for (int d : objectTypes_[object])
      if (isSubtype(d, tid)) return true;
  }
  return false;
}

const std::vector<int>& Universe::objectsOf(const std::vector<std::string>& types) const {
  if (types.empty()) return objectsOfType_[0];
  if (types.size() == 1) {
    int tid = findType(types[0]);
    if (tid >= 0) return objectsOfType_[tid];
  }
  std::string key;
  for (const std::string& t : types) key += t + " ";
  auto it = eitherCache_.find(key);
  if (it != eitherCache_.end()) return it->second;
  std::vector<int> all;
  for (const std::string& t : types) {
    int tid = findType(t);
    if (tid >= 0) all.insert(all.end(), objectsOfType_[tid].begin(), objectsOfType_[tid].end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return eitherCache_[key] = std::move(all);
}

std::string Universe::describeType(int object) const {
  const auto& ts = objectTypes_[object];
  if (ts.size() == 1) return typeNames_[ts[0]];
  std::string s = "(either";
  for (int t : ts) s += " " + typeNames_[t];
  return s + ")";
}

}  // namespace corvid::pddl
