#include "pathopt/skeleton.hpp"

namespace corvid::pathopt {

const char* predicateName(Predicate p) {
  switch (p) {
    case Predicate::kTouch: return "touch";
    case Predicate::kImpulse: return "impulse";
    case Predicate::kStaFree: return "staFree";
    case Predicate::kStaOn: return "staOn";
    case Predicate::kDynFree: return "dynFree";
    case Predicate::kDynOn: return "dynOn";
    case Predicate::kInside: return "inside";
    case Predicate::kAbove: return "above";
    case Predicate::kPush: return "push";
  }
  return "?";
}

}  // namespace corvid::pathopt
