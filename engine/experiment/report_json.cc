#include "engine/experiment/report_json.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "engine/experiment/barn_run.h"

namespace classmate::experiment {
namespace {

using Json = nlohmann::ordered_json;

double Round(double v, double unit = 1e-4) { return std::round(v / unit) * unit; }

Json Pose(const Rigid2& p) { return Json::array({Round(p.x), Round(p.y), Round(p.theta * 180.0 / M_PI, 0.01)}); }

Json TrialObject(const TrialSpec& spec, const TrialResult& r) {
  Json j;
  j["outcome"] = ToString(r.outcome);
  j["child_collisions"] = r.child_collisions;
  j["furniture_collisions"] = r.furniture_collisions;
  j["zone_entries"] = r.zone_entries;
  j["path_ratio"] = Round(r.path_ratio);
  j["time_s"] = Round(r.time_s, 0.01);
  j["min_child_clearance_m"] = r.min_child_clearance ? Json(Round(*r.min_child_clearance)) : Json(nullptr);
  // Added fields.
  j["index"] = spec.index;
  j["bumper_only_collisions"] = r.bumper_only_collisions;
  j["success"] = r.success;
  j["reason"] = r.reason;
  j["start"] = Pose(spec.start);
  j["goal"] = Pose(spec.goal);
  j["optimal_length_m"] = Round(spec.optimal_length);
  j["path_length_m"] = Round(r.path_length);
  j["time_limit_s"] = Round(spec.time_limit, 0.01);
  j["goal_distance_m"] = Round(r.goal_distance);
  j["goal_yaw_error_deg"] = Round(r.goal_yaw_error_deg, 0.01);
  j["within_tolerance"] = r.within_tolerance;
  j["localization_error_m"] = Round(r.localization_error);
  j["min_furniture_clearance_m"] = Round(r.min_furniture_clearance);
  j["protective_stops"] = r.protective_stops;
  j["no_go_zones"] = spec.zones.no_go.size();
  if (spec.start_zone >= 0) {
    j["start_in_zone"] = true;
    j["left_zone"] = r.left_zone;
    j["inside_distance_m"] = Round(r.inside_distance);
    j["shortest_exit_m"] = Round(spec.shortest_exit);
    j["left_by_shortest_way"] = LeftByShortestWay(spec, r);
  }
  j["events"] = r.events;
  return j;
}

}  // namespace

bool LeftByShortestWay(const TrialSpec& spec, const TrialResult& r) {
  return spec.start_zone >= 0 && r.left_zone && r.inside_distance <= 1.25 * spec.shortest_exit + 0.10;
}

std::string TrialJson(const TrialSpec& spec, const TrialResult& result) { return TrialObject(spec, result).dump(); }

NavigatorTiming SummarizeTiming(const std::vector<TrialResult>& results) {
  NavigatorTiming t;
  std::vector<float> cpu, wall;
  int replans = 0;
  for (const TrialResult& r : results) {
    cpu.insert(cpu.end(), r.cycle_cpu_ms.begin(), r.cycle_cpu_ms.end());
    wall.insert(wall.end(), r.cycle_wall_ms.begin(), r.cycle_wall_ms.end());
    replans += r.replans;
    t.seconds += r.time_s;
  }
  t.cycles = cpu.size();
  if (cpu.empty()) return t;
  const auto quantile = [](std::vector<float> v, double q) {
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return static_cast<double>(v[k]);
  };
  t.cpu_p50_ms = quantile(cpu, 0.5);
  t.cpu_p99_ms = quantile(cpu, 0.99);
  t.cpu_max_ms = *std::max_element(cpu.begin(), cpu.end());
  t.wall_p50_ms = quantile(wall, 0.5);
  t.wall_p99_ms = quantile(wall, 0.99);
  t.wall_max_ms = *std::max_element(wall.begin(), wall.end());
  t.replans_per_s = t.seconds > 0.0 ? replans / t.seconds : 0.0;
  return t;
}

std::string NavigationJson(const NavigationReport& report, const std::string& header, bool timing) {
  Json j = header.empty() ? Json::object() : Json::parse(header);
  Json trials = Json::array();
  for (std::size_t i = 0; i < report.results.size(); ++i) trials.push_back(TrialObject(report.specs[i], report.results[i]));
  j["trials"] = std::move(trials);
  j["success_rate"] = Round(report.success_rate, 1e-6);
  const NavigationSummary s = Summarize(report);
  j["summary"] = {{"trials", s.trials},
                  {"successes", s.successes},
                  {"outcomes", s.outcomes},
                  {"child_collisions", s.child_collisions},
                  {"furniture_collisions", s.furniture_collisions},
                  {"zone_entries", s.zone_entries},
                  {"trials_with_zones", s.trials_with_zones},
                  {"trials_started_in_zone", s.inside_trials},
                  {"left_by_shortest_way", s.left_by_shortest_way},
                  {"mean_path_ratio_of_successes", Round(s.mean_path_ratio)},
                  {"min_child_clearance_m", s.min_child_clearance < 0 ? Json(nullptr) : Json(Round(s.min_child_clearance))}};
  j["mapping"] = {{"from_cache", report.mapping.from_cache},
                  {"sim_seconds", Round(report.mapping.sim_seconds, 0.01)},
                  {"scans", report.mapping.scans},
                  {"waypoints", report.mapping.waypoints},
                  {"waypoints_reached", report.mapping.waypoints_reached},
                  {"map_coverage", Round(report.map_coverage)},
                  {"world_from_map", Pose(report.mapping.world_from_map)},
                  {"alignment_rms_m", Round(report.mapping.alignment_rms)}};
  if (timing) {
    const NavigatorTiming t = SummarizeTiming(report.results);
    j["navigator_timing"] = {{"cycles", t.cycles},
                             {"cpu_ms", {{"p50", Round(t.cpu_p50_ms)}, {"p99", Round(t.cpu_p99_ms)}, {"max", Round(t.cpu_max_ms)}}},
                             {"wall_ms", {{"p50", Round(t.wall_p50_ms)}, {"p99", Round(t.wall_p99_ms)}, {"max", Round(t.wall_max_ms)}}},
                             {"seconds_under_way", Round(t.seconds, 0.01)},
                             {"replans_per_s", Round(t.replans_per_s, 0.001)}};
  }
  return j.dump(1) + "\n";
}

NavigationSummary Summarize(const NavigationReport& report) {
  NavigationSummary s;
  std::map<std::string, int> outcomes;
  int ratios = 0;
  for (std::size_t i = 0; i < report.results.size(); ++i) {
    const TrialResult& r = report.results[i];
    const TrialSpec& spec = report.specs[i];
    ++s.trials;
    ++outcomes[ToString(r.outcome)];
    s.successes += r.success;
    s.child_collisions += r.child_collisions;
    s.furniture_collisions += r.furniture_collisions;
    s.zone_entries += r.zone_entries;
    s.trials_with_zones += !spec.zones.no_go.empty();
    s.inside_trials += spec.start_zone >= 0;
    s.left_by_shortest_way += LeftByShortestWay(spec, r);
    if (r.success) {
      s.mean_path_ratio += r.path_ratio;
      ++ratios;
    }
    if (r.min_child_clearance && (s.min_child_clearance < 0 || *r.min_child_clearance < s.min_child_clearance)) {
      s.min_child_clearance = *r.min_child_clearance;
    }
  }
  if (ratios > 0) s.mean_path_ratio /= ratios;
  for (const auto& [name, n] : outcomes) s.outcomes += (s.outcomes.empty() ? "" : ", ") + name + " " + std::to_string(n);
  return s;
}

std::string BarnJson(const BarnResult& b) {
  Json j;
  j["success"] = b.success;
  j["collision"] = b.collision;
  j["time_s"] = Round(b.time_s, 0.001);
  j["metric"] = Round(b.metric, 1e-6);
  // Added fields.
  j["world"] = b.source;
  j["outcome"] = ToString(b.trial.outcome);
  j["reason"] = b.trial.reason;
  j["optimal_time_s"] = Round(b.optimal_time, 0.001);
  j["reference_path_length_m"] = b.reference_path_length;
  j["path_length_m"] = Round(b.trial.path_length);
  j["goal_distance_m"] = Round(b.trial.goal_distance);
  j["min_obstacle_clearance_m"] = Round(b.trial.min_furniture_clearance);
  j["protective_stops"] = b.trial.protective_stops;
  j["map"] = std::string("no prior map: ") + ToString(b.map) + "; the pose from live SLAM";
  j["events"] = b.trial.events;
  return j.dump(1) + "\n";
}

}  // namespace classmate::experiment
