#pragma once
/// @file
/// Self-contained HTML pages that show corvid-trajectory/1 documents in 3D: the page
/// template, the bundled three.js viewer and the trajectories in one file, nothing fetched
/// when it is opened. One entry gives a single view; several give a gallery with a list of
/// solutions. `page.html#t=F` opens paused at fraction F in [0, 1] of the motion, `#s=K`
/// selects entry K (0-based).

#include <string>
#include <vector>

namespace corvid::viewer {

struct PageEntry {
  std::string label;           ///< e.g. "solution 1"
  double cost = 0;             ///< shown next to the label
  std::string skeleton;        ///< "(grasp ...) (throw ...)", shown in the gallery list
  std::string trajectoryJson;  ///< the trajectory.json text (validated by the caller)
};

/// The HTML text of the page. Throws std::invalid_argument when `entries` is empty or a
/// trajectory is not valid JSON.
std::string viewerPage(const std::string& title, const std::vector<PageEntry>& entries);

/// "(a x y) (b z)": the skeleton of a trajectory document (its "skeleton" list).
std::string skeletonOf(const std::string& trajectoryJson);

}  // namespace corvid::viewer
