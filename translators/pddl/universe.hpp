#pragma once
/// @file
/// The objects of a task and their types: the domain's type hierarchy, its constants and the
/// problem's objects, with type membership queries. Shared by the checker, the grounder and
/// the plan validator. Types used as parents without their own declaration are accepted
/// (as subtypes of "object"), as most planners do.

#include <string>
#include <unordered_map>
#include <vector>

#include "translators/pddl/ast.hpp"

namespace corvid::pddl {

class Universe {
 public:
  /// Builds the type table of `domain` and the objects: domain constants, then (when
  /// `problem` is given) problem objects. Throws InputError for unknown or cyclic types and
  /// duplicate objects; a problem object repeating a domain constant with the same type is
  /// accepted (several IPC problems do that).
  explicit Universe(const Domain& domain, const Problem* problem = nullptr);

  int numObjects() const { return static_cast<int>(objects_.size()); }
  const std::string& objectName(int id) const { return objects_[id]; }
  /// Object id or -1.
  int findObject(const std::string& name) const;
  /// Type id or -1; "object" is always type 0.
  int findType(const std::string& name) const;
  int numTypes() const { return static_cast<int>(typeNames_.size()); }
  const std::string& typeName(int id) const { return typeNames_[id]; }

  /// True when `object` belongs to one of `types` (an empty list means "object").
  /// Every name in `types` must be a declared type.
  bool hasType(int object, const std::vector<std::string>& types) const;
  /// The objects of one of `types`, ascending ids.
  const std::vector<int>& objectsOf(const std::vector<std::string>& types) const;
  /// The declared type(s) of an object, as written, for messages: "block" or "(either a b)".
  std::string describeType(int object) const;

 private:
  bool isSubtype(int sub, int super) const { return ancestors_[sub][super]; }
  int typeId(const std::string& name, const Loc& loc, const std::string& file) const;
  void addObject(const TypedName& o, const std::string& file, bool fromProblem);

  std::vector<std::string> typeNames_;
  std::unordered_map<std::string, int> typeIds_;
  std::vector<std::vector<bool>> ancestors_;  ///< ancestors_[t][u]: t is u or below u
  std::vector<std::string> objects_;
  std::vector<std::vector<int>> objectTypes_;  ///< declared type ids per object
  std::unordered_map<std::string, int> objectIds_;
  std::vector<char> objectFromProblem_;
  std::vector<Loc> objectLoc_;
  std::vector<std::vector<int>> objectsOfType_;
  mutable std::unordered_map<std::string, std::vector<int>> eitherCache_;
};

}  // namespace corvid::pddl
