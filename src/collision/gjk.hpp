#pragma once
/// @file
/// Distance between two convex cores (GJK on support functions) and their penetration depth
/// when they overlap (EPA of libccd, MPR as fallback).

#include <Eigen/Core>

#include "collision/support.hpp"

namespace corvid::collision {

/// Result of a core-core query. For separated cores `distance` > 0 and pointA/pointB are the
/// closest points; for overlapping cores `distance` = -(penetration depth) and pointA/B are
/// the deepest points of A in -normal and of B in +normal. `normal` is unit and points from
/// B to A (moving A along it separates the cores); pointA - pointB = distance * normal.
struct CoreDistance {
  double distance = 0;
  Eigen::Vector3d pointA = Eigen::Vector3d::Zero();
  Eigen::Vector3d pointB = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  bool overlap = false;
  int iterations = 0;
};

/// GJK tolerances: a distance below `overlapTolerance` (m) is treated as overlap and handed
/// to the penetration solver; iterations stop when the gap between the lower and upper
/// bound of the distance falls below `relTolerance` * distance.
struct GjkOptions {
  double overlapTolerance = 1e-9;
  double relTolerance = 1e-12;
  int maxIterations = 128;
};

CoreDistance coreDistance(const PlacedCore& a, const PlacedCore& b, const GjkOptions& opt = {});

}  // namespace corvid::collision
