#pragma once
// The experiments' --json files, the names downstream tools read
// (issue 11, docs/experiments.md): fields may be added, never renamed.
//   navigation {"trials": [{"outcome", "child_collisions", "furniture_collisions",
//               "zone_entries", "path_ratio", "time_s", "min_child_clearance_m", ...}],
//               "success_rate", ...}
//   barn       {"success", "collision", "time_s", "metric", ...}

#include <string>
#include <vector>

#include "engine/experiment/navigation_experiment.h"

namespace classmate::experiment {

struct BarnResult;

/// The navigator's work per control cycle over all trials (TrialResult's
/// cycle times) and its replanning rate: timing, so apart from the
/// reproducible figures.
struct NavigatorTiming {
  std::size_t cycles = 0;
  double cpu_p50_ms = 0.0, cpu_p99_ms = 0.0, cpu_max_ms = 0.0;    ///< thread CPU time
  double wall_p50_ms = 0.0, wall_p99_ms = 0.0, wall_max_ms = 0.0; ///< wall clock
  double seconds = 0.0;        ///< simulated time under way (the trials' time_s)
  double replans_per_s = 0.0;  ///< global plans per second under way
};
NavigatorTiming SummarizeTiming(const std::vector<TrialResult>& results);

/// One trial as its JSON object (text).
std::string TrialJson(const TrialSpec& spec, const TrialResult& result);
/// The whole report; `header` fields (e.g. the world and the command's
/// options, as a JSON object's text, or empty) come first.
/// `timing`: with a "navigator_timing" object (SummarizeTiming), which
/// makes the file differ from run to run.
std::string NavigationJson(const NavigationReport& report, const std::string& header = {}, bool timing = false);
std::string BarnJson(const BarnResult& result);

/// Means and counts over the trials, for the summary a command prints.
struct NavigationSummary {
  int trials = 0, successes = 0;
  int child_collisions = 0, furniture_collisions = 0, zone_entries = 0;
  int trials_with_zones = 0, inside_trials = 0, left_by_shortest_way = 0;
  double mean_path_ratio = 0.0;  ///< over the successful trials
  double min_child_clearance = -1.0;  ///< m over all trials, -1 without children
  std::string outcomes;  ///< "reached 198, blocked 2"
};
NavigationSummary Summarize(const NavigationReport& report);

/// Whether a robot placed inside a zone left it by the shortest way: what it
/// drove inside is at most 1.25 x the shortest way out + 0.10 m (docs/experiments.md).
bool LeftByShortestWay(const TrialSpec& spec, const TrialResult& result);

}  // namespace classmate::experiment
