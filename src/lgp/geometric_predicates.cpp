#include "lgp/geometric_predicates.hpp"

#include <array>
#include <stdexcept>

namespace corvid::lgp {

namespace {

using pathopt::Predicate;

const std::array<GeometricPredicate, 9>& table() {
  static const std::array<GeometricPredicate, 9> entries = {{
      {Predicate::kTouch, "touch", "touch", 2, false, "X Y: signed distance of X and Y is 0"},
      {Predicate::kImpulse, "impulse", "impulse", 2, false,
       "X Y: impulse exchange between X and Y"},
      {Predicate::kStaFree, "stafree", "staFree", 2, true,
       "P C: stable 7D joint from parent P to child C"},
      {Predicate::kStaOn, "staon", "staOn", 2, true,
       "S C: stable x-y-phi joint from support S to resting C"},
      {Predicate::kDynFree, "dynfree", "dynFree", 1, true, "C: free flight of C under gravity"},
      {Predicate::kDynOn, "dynon", "dynOn", 2, true,
       "S C: C slides (x-y-phi, constant velocity) on support S"},
      {Predicate::kInside, "inside", "inside", 2, false, "X Y: point X inside object Y"},
      {Predicate::kAbove, "above", "above", 2, false, "X Y: centre of X above Y's top"},
      {Predicate::kPush, "push", "push", 3, true,
       "X Y Z: X pushes Y along a straight line on support Z"},
  }};
  return entries;
}

}  // namespace

const GeometricPredicate& geometricPredicate(Predicate p) {
  for (const auto& e : table())
    if (e.predicate == p) return e;
  throw std::logic_error("geometricPredicate: unknown predicate");
}

GeometricMatch matchGeometric(const std::string& name) {
  static const std::string suffix = "-during";
  GeometricMatch m;
  std::string base = name;
  if (base.size() > suffix.size() &&
      base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
    base.resize(base.size() - suffix.size());
    m.during = true;
  }
  for (const auto& e : table()) {
    if (base == e.name) {
      m.info = &e;
      return m;
    }
  }
  m.during = false;
  return m;
}

int switchedObjectIndex(Predicate p) {
  switch (p) {
    case Predicate::kDynFree: return 0;
    case Predicate::kPush: return 1;
    default: return 1;
  }
}

}  // namespace corvid::lgp
