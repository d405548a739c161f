#include "geometry/joint.hpp"

namespace corvid::geometry {

int jointDim(JointType t) {
  switch (t) {
    case JointType::kFixed:
      return 0;
    case JointType::kRevolute:
      return 1;
    case JointType::kPrismatic:
      return 1;
    case JointType::kFree:
      return 7;
    case JointType::kPlanar:
      return 3;
    case JointType::kTransX:
      return 1;
  }
  return 0;
}

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::kFixed:
      return "fixed";
    case JointType::kRevolute:
      return "revolute";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFree:
      return "free";
    case JointType::kPlanar:
      return "planar";
    case JointType::kTransX:
      return "transX";
  }
  return "unknown";
}

void Joint::setUnlimited() {
  const double inf = std::numeric_limits<double>::infinity();
  lower = JointVector::Constant(dim(), -inf);
  upper = JointVector::Constant(dim(), inf);
}

}  // namespace corvid::geometry
