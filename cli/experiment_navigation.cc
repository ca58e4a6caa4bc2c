// classmate experiment navigation: a navigator scored on random trials in a
// simulated room, mapped by SLAM first (engine/experiment, docs/experiments.md).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/experiment.h"
#include "cli/safety_guard.h"
#include "net/sim_base.h"
#include "engine/experiment/navigation_experiment.h"
#include "engine/experiment/report_json.h"
#include "engine/io/trajectory_io.h"
#include "engine/sim/children.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate experiment navigation --world W.yaml --trials N --seed S --json OUT\n"
    "                [--children K | --static] [--zones RANDOM|FILE] [--cache DIR] [--safety on|off] [--timing]\n"
    "                [--inflation window|whole]\n"
    "                [--only I,J,...] [--trace]\n"
    "  --world W      the room (docs/worlds.md); the navigator's map comes from SLAM (a mapping\n"
    "                 drive first), never from the file\n"
    "  --trials N     random start/goal pairs, reachable on ground truth (1..100000)\n"
    "  --seed S       seed of the trials, the mapping drive and the simulator: equal seeds, equal runs\n"
    "  --children K   exactly K children (the extra ones walk at random); --static: none\n"
    "  --zones RANDOM every trial draws 1-3 no-go zones that keep its goal reachable, and every\n"
    "                 10th places the robot inside one (it must leave by the shortest way)\n"
    "  --zones FILE   these zones (a STEM.zones.yaml, docs/navigation.md) in every trial\n"
    "  --cache DIR    keep the SLAM map in DIR and reuse it (otherwise nothing is written but OUT)\n"
    "  --safety on|off  the robot's safety layer between the navigator and the wheels (default on)\n"
    "  --timing       also write the navigator's time per control cycle and its replanning rate\n"
    "                 into OUT (\"navigator_timing\"; it differs from run to run; always printed)\n"
    "  --inflation    window (default): the costmap inflated again only around what changed;\n"
    "                 whole: the whole map every update (the same costmap, for comparing the cost)\n"
    "  --only I,J     run only these trials (1-based, as printed): each is the same trial as in the full run\n"
    "  --trace        print the robot's state every simulated second and when a recovery or stop begins\n"
    "  --json OUT     {\"trials\": [{outcome, child_collisions, furniture_collisions, zone_entries,\n"
    "                 path_ratio, time_s, min_child_clearance_m, ...}], \"success_rate\", ...}, atomically\n";

struct Options {
  std::string world, json, zones, cache, safety = "on";
  double trials = 0, seed = -1, children = -1;
  bool static_world = false;
  bool timing = false;
  bool trace = false;
  std::vector<int> only;  ///< 0-based
  std::string inflation = "window";
};

bool ParseList(const std::string& text, std::vector<int>* out) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double v = 0;
    if (!ParseNumber(item, &v) || v < 1 || v > 100000 || v != std::floor(v)) return false;
    out->push_back(static_cast<int>(v) - 1);
  }
  return !out->empty();
}

int Parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, -1;
    if (a == "--world" && has_value) o->world = argv[++i];
    else if (a == "--json" && has_value) o->json = argv[++i];
    else if (a == "--zones" && has_value) o->zones = argv[++i];
    else if (a == "--cache" && has_value) o->cache = argv[++i];
    else if (a == "--safety" && has_value) ok = (o->safety = argv[++i]) == "on" || o->safety == "off";
    else if (a == "--trials" && has_value) ok = ParseNumber(argv[++i], &o->trials) && o->trials >= 1 && o->trials <= 100000 && o->trials == static_cast<int>(o->trials);
    else if (a == "--seed" && has_value) ok = ParseNumber(argv[++i], &o->seed) && o->seed >= 0 && o->seed < 9e15 && o->seed == std::floor(o->seed);
    else if (a == "--children" && has_value) ok = ParseNumber(argv[++i], &o->children) && o->children >= 0 && o->children <= 50 && o->children == static_cast<int>(o->children);
    else if (a == "--static") o->static_world = true;
    else if (a == "--timing") o->timing = true;
    else if (a == "--inflation" && has_value) ok = (o->inflation = argv[++i]) == "window" || o->inflation == "whole";
    else if (a == "--trace") o->trace = true;
    else if (a == "--only" && has_value) ok = ParseList(argv[++i], &o->only);
    else ok = false;
    if (!ok) return std::cerr << "classmate experiment navigation: bad argument '" << a << "'\n" << kUsage, 2;
  }
  const char* missing = o->world.empty() ? "--world" : o->trials < 1 ? "--trials" : o->seed < 0 ? "--seed"
                        : o->json.empty() ? "--json" : nullptr;
  if (missing) return std::cerr << "classmate experiment navigation: " << missing << " is required\n" << kUsage, 2;
  for (const int i : o->only) {
    if (i >= o->trials) return std::cerr << "classmate experiment navigation: --only " << i + 1 << " is past --trials\n", 2;
  }
  if (o->static_world && o->children >= 0) {
    return std::cerr << "classmate experiment navigation: --static and --children exclude each other\n", 2;
  }
  return 0;
}

void PrintTrial(const experiment::TrialSpec& spec, const experiment::TrialResult& r, int total) {
  std::printf("trial %d/%d: %s%s in %.1f s (limit %.1f s), path %.2f m = %.3f x optimal, collisions %d child / %d "
              "furniture, zone entries %d%s%s\n",
              spec.index + 1, total, experiment::ToString(r.outcome), r.success ? "" : " (failed)", r.time_s,
              spec.time_limit, r.path_length, r.path_ratio, r.child_collisions, r.furniture_collisions,
              r.zone_entries, r.reason.empty() ? "" : ": ", r.reason.c_str());
  if (spec.start_zone >= 0) {
    std::printf("  placed in a zone: drove %.2f m inside, the shortest way out is %.2f m\n", r.inside_distance,
                spec.shortest_exit);
  }
  for (const std::string& e : r.events) std::printf("  %s\n", e.c_str());
  std::fflush(stdout);
}

}  // namespace

int RunNavigationExperiment(int argc, char** argv, const experiment::NavigatorFactory& navigators) {
  Options o;
  const int parsed = Parse(argc, argv, &o);
  if (parsed != 0) return parsed < 0 ? 0 : parsed;
  const char* me = "classmate experiment navigation";
  std::string why;
  if (!CanWrite(o.json, &why)) return std::cerr << me << ": cannot write --json " << o.json << ": " << why << "\n", 1;
  try {
    world::World w = world::LoadWorldFile(o.world);
    const auto seed = static_cast<std::uint64_t>(o.seed);
    experiment::NavigationExperiment e = experiment::DefaultNavigationExperiment(w, static_cast<int>(o.trials), seed);
    if (o.static_world) e.world.children.clear();
    e.navigator.costmap.incremental_inflation = o.inflation == "window";
    if (o.children >= 0) {
      const sim::ClearanceMap clearance(e.world, 0.05, 0.04, e.sim.base.body_height);
      sim::SetChildCount(&e.world, clearance, static_cast<int>(o.children), seed);
    }
    if (o.zones == "RANDOM") {
      e.sampler.zones = experiment::ZoneMode::kRandom;
    } else if (!o.zones.empty()) {
      e.sampler.zones = experiment::ZoneMode::kFixed;
      e.sampler.fixed_zones = nav::ReadZones(o.zones);
    }
    std::ostringstream text;  // the file's bytes: the map cache's key (the loader read it fine just now)
    text << std::ifstream(o.world, std::ios::binary).rdbuf();
    e.world_key = text.str();
    e.cache_dir = o.cache;
    e.only = o.only;
    if (o.trace) e.runner.trace = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    const experiment::GuardFactory guards = o.safety == "on" ? SafetyGuards(net::DescribeBase(e.sim.base)) : experiment::GuardFactory();

    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    const experiment::NavigationReport report = experiment::RunNavigationExperiment(
        e, navigators, guards,
        [&](const experiment::TrialSpec& spec, const experiment::TrialResult& r) { PrintTrial(spec, r, e.sampler.trials); },
        [](const std::string& line) { std::printf("%s\n", line.c_str()), std::fflush(stdout); });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

    const experiment::NavigationSummary s = experiment::Summarize(report);
    const experiment::MappingResult& m = report.mapping;
    std::printf("map: %s, %.0f s of driving, %d scans, %d/%d waypoints; it covers %.1f %% of the free space; "
                "in the world at (%.3f m, %.3f m, %.2f deg), nodes %.3f m RMS off after that\n",
                m.from_cache ? "from the cache" : "mapped", m.sim_seconds, m.scans, m.waypoints_reached, m.waypoints,
                100.0 * report.map_coverage, m.world_from_map.x, m.world_from_map.y, m.world_from_map.theta * 180.0 / M_PI,
                m.alignment_rms);
    std::printf("%s: success %d/%d (%.1f %%); %s; collisions: %d with children, %d with furniture; zone entries %d "
                "in %d trials with zones",
                w.name.c_str(), s.successes, s.trials, 100.0 * report.success_rate, s.outcomes.c_str(),
                s.child_collisions, s.furniture_collisions, s.zone_entries, s.trials_with_zones);
    if (s.inside_trials > 0) std::printf("; left by the shortest way %d/%d", s.left_by_shortest_way, s.inside_trials);
    std::printf("; mean path ratio of successes %.3f", s.mean_path_ratio);
    if (s.min_child_clearance >= 0) std::printf("; min child clearance %.3f m", s.min_child_clearance);
    std::printf("\n%.1f s wall, %.1f s CPU\n", wall, cpu);
    const experiment::NavigatorTiming t = experiment::SummarizeTiming(report.results);
    std::printf("navigator per 20 Hz cycle (%zu cycles): CPU p50 %.3f ms, p99 %.3f ms, max %.3f ms; wall p50 %.3f ms, "
                "p99 %.3f ms, max %.3f ms; %.2f replans/s over %.1f s under way\n",
                t.cycles, t.cpu_p50_ms, t.cpu_p99_ms, t.cpu_max_ms, t.wall_p50_ms, t.wall_p99_ms, t.wall_max_ms,
                t.replans_per_s, t.seconds);

    nlohmann::ordered_json header;
    header["world"] = o.world;
    header["seed"] = seed;
    header["children"] = e.world.children.size();
    header["zones"] = o.zones.empty() ? "none" : o.zones;
    header["safety_layer"] = o.safety == "on";
    io::WriteFileAtomically(o.json, experiment::NavigationJson(report, header.dump(), o.timing));
    std::printf("wrote %s\n", o.json.c_str());
    return 0;
  } catch (const std::exception& ex) {  // a bad world or zones file names its file, line and field
    std::cerr << me << ": " << ex.what() << "\n";
  }
  return 1;
}

}  // namespace classmate::cli
