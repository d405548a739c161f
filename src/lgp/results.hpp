#pragma once
/// @file
/// Result files of an LGP solve: DIR/summary.json (settings, every bound evaluation, the
/// solutions in the order found) and, per solution k (1-based, in the order found),
/// DIR/solution-k/plan.txt (IPC plan format) and DIR/solution-k/trajectory.json. Every file
/// is written atomically.

#include <string>
#include <utility>
#include <vector>

#include "lgp/mbts.hpp"
#include "lgp/stream_search.hpp"

namespace corvid::lgp {

/// The IPC plan text: one "(action args)" a line, then "; cost = C (general cost)".
std::string planText(const pathopt::Skeleton& skeleton, double cost);

struct SummaryInfo {
  std::string domainFile, problemFile, sceneFile;
  std::vector<std::pair<std::string, std::string>> settings;  ///< as ArgParser::settings()
  std::vector<std::string> goal;
  /// The task planner's calls when skeletons came from one (stream_search.hpp); written as
  /// "planner_calls" when set.
  const std::vector<PlannerCall>* plannerCalls = nullptr;
};

/// The JSON text of summary.json.
std::string summaryJson(const SearchResult& result, const SummaryInfo& info, bool finished);

/// Writes DIR/solution-(k+1)/plan.txt and trajectory.json for solution k (creates folders).
void writeSolution(const std::string& dir, const SearchResult& result, int k);
/// Writes DIR/summary.json (creates DIR).
void writeSummary(const std::string& dir, const SearchResult& result, const SummaryInfo& info,
                  bool finished);

}  // namespace corvid::lgp
