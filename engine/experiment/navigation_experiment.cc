#include "engine/experiment/navigation_experiment.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/experiment/geometry.h"
#include "engine/io/trajectory_io.h"
#include "engine/slam/map_files.h"
#include "engine/slam/map_localizer.h"

namespace classmate::experiment {
namespace {

// Bump when the mapping drive or the map it leaves changes: old cache files are then not reused.
constexpr const char* kMapCacheVersion = "classmate navigation experiment map v4";  // v4: depth marks seen in 3 frames or more

std::uint64_t Fnv1a(const std::string& text, std::uint64_t hash = 1469598103934665603ull) {
  for (const unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

// The map's alignment to the world, kept beside the cached map (the .cmap has no place for it).
std::string AlignmentPath(const std::string& map_path) {
  return map_path.substr(0, map_path.size() - std::string(".cmap").size()) + ".alignment.json";
}

void WriteAlignment(const std::string& path, const MappingResult& m) {
  const nlohmann::json j = {{"world_from_map", {m.world_from_map.x, m.world_from_map.y, m.world_from_map.theta}},
                            {"alignment_rms_m", m.alignment_rms},
                            {"sim_seconds", m.sim_seconds},
                            {"scans", m.scans},
                            {"waypoints", m.waypoints},
                            {"waypoints_reached", m.waypoints_reached}};
  io::WriteFileAtomically(path, j.dump(1) + "\n");
}

void ReadAlignment(const std::string& path, MappingResult* m) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  const nlohmann::json j = nlohmann::json::parse(in);  // throws on bad JSON
  const auto& w = j.at("world_from_map");
  m->world_from_map = Rigid2(w.at(0).get<double>(), w.at(1).get<double>(), w.at(2).get<double>());
  m->alignment_rms = j.at("alignment_rms_m").get<double>();
  m->sim_seconds = j.at("sim_seconds").get<double>();
  m->scans = j.at("scans").get<int>();
  m->waypoints = j.at("waypoints").get<int>();
  m->waypoints_reached = j.at("waypoints_reached").get<int>();
}

std::string DepthPath(const std::string& cache_path) { return cache_path + ".depth.txt"; }

MappingResult CachedOrNewMap(const NavigationExperiment& e, const LogCallback& log) {
  const std::string path = e.cache_dir.empty() ? std::string() : MapCachePath(e);
  if (!path.empty() && std::filesystem::exists(path)) {
    try {
      const slam::LoadedMap loaded = slam::LoadMapFile(path);
      MappingResult result;
      ReadAlignment(AlignmentPath(path), &result);
      result.archive = loaded.archive;
      result.grid = loaded.grid;
      if (e.mapping.camera) {
        std::ostringstream text;
        std::ifstream in(DepthPath(path), std::ios::binary);
        if (!in) throw std::runtime_error("no " + DepthPath(path));
        text << in.rdbuf();
        result.depth_marks = std::make_shared<const std::vector<nav::DepthMark>>(ParseDepthMarks(text.str()));
      }
      result.from_cache = true;
      if (log) log("map from the cache: " + path);
      return result;
    } catch (const std::exception& ex) {
      if (log) log(std::string("the cached map cannot be used (") + ex.what() + "); mapping again");
    }
  }
  if (log) log("mapping " + e.world.name + " with SLAM...");
  MappingResult result = MapWorld(e.world, e.sim, e.slam, e.mapping);
  if (!path.empty()) {
    std::filesystem::create_directories(e.cache_dir);
    slam::SaveMapFiles(*result.archive, path);
    WriteAlignment(AlignmentPath(path), result);
    if (result.depth_marks) io::WriteFileAtomically(DepthPath(path), DepthMarksText(*result.depth_marks));
    if (log) log("map cached in " + path);
  }
  return result;
}

}  // namespace

NavigationExperiment DefaultNavigationExperiment(const world::World& world, int trials, std::uint64_t seed) {
  NavigationExperiment e;
  e.world = world;
  e.footprint = PolygonAroundCircle(e.sim.base.footprint_radius);
  e.navigator.costmap.footprint.polygon = e.footprint;
  e.sampler.trials = trials;
  e.sampler.seed = seed;
  // Reachable for the robot as it drives: its body and the padding the
  // navigator keeps free beside it for the safety layer (nav::CostmapConfig).
  const nav::CostmapConfig& costmap = e.navigator.costmap;
  e.sampler.robot_radius = costmap.footprint.Padded(costmap.footprint_padding).CircumscribedRadius();
  e.sampler.nominal_speed = 0.45;
  e.mapping.seed = seed;
  e.mapping.depth = costmap.depth;  // the navigator's depth layer, built while mapping
  return e;
}

std::string MapCachePath(const NavigationExperiment& e) {
  const MappingOptions& m = e.mapping;
  char key[256];
  std::snprintf(key, sizeof key, "|seed %llu|spacing %.6g|clearance %.6g|speed %.6g|max %.6g|radius %.6g|camera %d",
                static_cast<unsigned long long>(m.seed), m.waypoint_spacing, m.waypoint_clearance, m.speed,
                m.max_duration, e.sim.base.footprint_radius, m.camera ? 1 : 0);
  char name[32];
  std::snprintf(name, sizeof name, "map-%016llx.cmap",
                static_cast<unsigned long long>(Fnv1a(kMapCacheVersion + e.world_key + key)));
  return (std::filesystem::path(e.cache_dir) / name).string();
}

NavigationReport RunNavigationExperiment(const NavigationExperiment& e, const NavigatorFactory& navigators,
                                         const GuardFactory& guards, const TrialCallback& on_trial,
                                         const LogCallback& log) {
  NavigationReport report;
  // 1. The trials, on ground truth.
  const sim::ClearanceMap clearance(e.world, 0.05, 0.04, e.sim.base.body_height);
  report.specs = SampleTrials(clearance, e.world, e.sampler);
  if (!e.only.empty()) {
    std::vector<TrialSpec> chosen;
    for (const TrialSpec& spec : report.specs) {
      if (std::find(e.only.begin(), e.only.end(), spec.index) != e.only.end()) chosen.push_back(spec);
    }
    report.specs = std::move(chosen);
  }

  // 2. The map, from SLAM.
  report.mapping = CachedOrNewMap(e, log);
  report.map_coverage = MapCoverage(*report.mapping.grid, e.world, e.sampler.robot_radius, e.sim.base.body_height);

  // 3. The trials, localized on that map.
  TrialContext context;
  context.world = e.world;
  context.sim = e.sim;
  context.navigator = e.navigator;
  context.footprint = e.footprint;
  context.map = report.mapping.grid;
  context.depth_marks = report.mapping.depth_marks;
  context.map_from_world = report.mapping.world_from_map.inverse();
  context.options = e.runner;
  const slam::SlamConfig slam_config = e.slam;
  const std::shared_ptr<const OccupancyGrid> map = report.mapping.grid;
  context.pose_source = [slam_config, map](const Rigid2& start) -> std::unique_ptr<slam::SlamRuntime> {
    slam::LocalizerOptions options;
    options.initial_map_from_base = start;  // the teacher's "the robot is here"
    return std::make_unique<slam::MapLocalizer>(slam_config, map, nullptr, options);
  };
  const TrialRunner runner(std::move(context), navigators, guards);
  int successes = 0;
  for (const TrialSpec& spec : report.specs) {
    report.results.push_back(runner.Run(spec));
    successes += report.results.back().success;
    if (on_trial) on_trial(spec, report.results.back());
  }
  report.success_rate = report.specs.empty() ? 0.0 : static_cast<double>(successes) / report.specs.size();
  return report;
}

}  // namespace classmate::experiment
