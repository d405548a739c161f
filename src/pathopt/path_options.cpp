#include "pathopt/path_options.hpp"

#include <cmath>
#include <sstream>

namespace corvid::pathopt {

std::string PathOptions::validate() const {
  std::ostringstream out;
  if (slicesPerPhase < 2) out << "slicesPerPhase must be at least 2 (is " << slicesPerPhase << "). ";
  if (!(phaseDuration > 0)) out << "phaseDuration must be positive. ";
  if (!(switchGapFraction > 0 && switchGapFraction < 1))
    out << "switchGapFraction must be in (0, 1). ";
  if (!(gravity >= 0)) out << "gravity must be >= 0. ";
  if (!(insideMargin >= 0) || !(aboveMargin >= 0)) out << "margins must be >= 0. ";
  if (!(contactPatchTolerance > 0)) out << "contactPatchTolerance must be > 0. ";
  if (!(endOnPushCone > 0 && endOnPushCone <= M_PI / 2))
    out << "endOnPushCone must be in (0, pi/2] (is " << endOnPushCone << "). ";
  if (!(sweptCollisionSlack >= 0)) out << "sweptCollisionSlack must be >= 0 (is " << sweptCollisionSlack << "). ";
  if (!(pushNormalCone >= 0 && pushNormalCone <= M_PI / 2))
    out << "pushNormalCone must be in [0, pi/2] (is " << pushNormalCone << "). ";
  if (!(accelerationWeight >= 0) || !(homingWeight >= 0) ||
      !(regularisationWeight >= 0) || !(throwSwingWeight >= 0))
    out << "cost weights must be >= 0. ";
  if (!(collisionCandidateDistance >= collisionMargin))
    out << "collisionCandidateDistance must be at least collisionMargin. ";
  if (!(collisionVertexSlack >= 0)) out << "collisionVertexSlack must be >= 0. ";
  if (!(collisionCornerDistance >= 0)) out << "collisionCornerDistance must be >= 0. ";
  if (!(pathBoundPush >= 0 && pathBoundPush < 0.5)) out << "pathBoundPush must be in [0, 0.5). ";
  if (!(feasibilityTolerance > 0)) out << "feasibilityTolerance must be positive. ";
  if (std::isnan(timeLimit)) out << "timeLimit is NaN. ";
  if (poseMaxIterations < 1) out << "poseMaxIterations must be positive. ";
  if (pathProgressIterations < -1) out << "pathProgressIterations must be >= -1. ";
  for (const auto& [iteration, violation] : pathViolationSchedule)
    if (iteration < 0 || !(violation >= 0))
      out << "pathViolationSchedule entries need an iteration >= 0 and a violation >= 0. ";
  if (restarts < 0) out << "restarts must be >= 0. ";
  if (contactSides < 0) out << "contactSides must be >= 0. ";
  if (collisionRechecks < 0) out << "collisionRechecks must be >= 0. ";
  if (coarsePathSlices < 0) out << "coarsePathSlices must be >= 0. ";
  if (finerPathSlices < 0) out << "finerPathSlices must be >= 0. ";
  if (restStartsIterations < 0) out << "restStartsIterations must be >= 0. ";
  if (!(finerPathViolation >= 0)) out << "finerPathViolation must be >= 0. ";
  if (coarsePathIterations < 1) out << "coarsePathIterations must be >= 1. ";
  if (guidedIterations < 1 || endOnGuidedIterations < 1)
    out << "guidedIterations and endOnGuidedIterations must be positive. ";
  if (!(restartNoise >= 0)) out << "restartNoise must be >= 0. ";
  if (!(omplTimeLimit > 0)) out << "omplTimeLimit must be positive. ";
  if (!(omplResolution > 0)) out << "omplResolution must be positive. ";
  const std::string s = solver.validate();
  if (!s.empty()) out << "solver: " << s << " ";
  std::string r = out.str();
  if (!r.empty()) r.pop_back();
  return r;
}

}  // namespace corvid::pathopt
