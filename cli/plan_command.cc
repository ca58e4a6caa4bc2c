// classmate plan --map M.map --scen M.map.scen --planner astar|ga --json OUT [--every K] [--limit N] [--seed S]
// Runs a global planner (engine/nav) over every query of a Moving AI
// scenario file and compares each path with the optimal length the file
// gives (docs/navigation.md, docs/benchmarks.md).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "engine/io/movingai.h"
#include "engine/io/trajectory_io.h"
#include "engine/nav/global_planner.h"
#include "engine/nav/movingai_costmap.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate plan --map M.map --scen M.map.scen [--planner astar|ga] [--json OUT]\n"
    "                      [--every K] [--limit N] [--seed S]\n"
    "  --map      a Moving AI map (type octile)\n"
    "  --scen     its scenario file; each query's optimal length is checked against the path\n"
    "  --planner  astar (default): 8-connected A*, no corner cutting; ga: seed 001's genetic algorithm\n"
    "  --json     per-query results {\"queries\": [{start_x, start_y, goal_x, goal_y, length,\n"
    "             grid_length, optimal, ms}], ...}, written atomically; length is the path's own\n"
    "             (the GA's any-angle polyline), grid_length the same path as 8-connected moves\n"
    "  --every K  only every K-th query (default 1: all); --limit N: at most N queries\n"
    "  --seed S   seed of a randomised planner (default 1)\n";

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

double Mean(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  return mean;
}

double Max(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// Length over optimal; a zero-length optimum (start = goal) counts 1 when met.
double Ratio(double length, double optimal) {
  return optimal > 0.0 ? length / optimal : (length == 0.0 ? 1.0 : 2.0);
}

}  // namespace

int RunPlan(int argc, char** argv) {
  std::string map_path, scen_path, json_path, planner_name = "astar";
  double every = 1.0, limit = 0.0, seed = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--map" && has_value) map_path = argv[++i];
    else if (a == "--scen" && has_value) scen_path = argv[++i];
    else if (a == "--json" && has_value) json_path = argv[++i];
    else if (a == "--planner" && has_value) planner_name = argv[++i];
    else if (a == "--every" && has_value) ok = ParseNumber(argv[++i], &every) && every >= 1.0 && every == static_cast<int>(every);
    else if (a == "--limit" && has_value) ok = ParseNumber(argv[++i], &limit) && limit >= 1.0 && limit == static_cast<int>(limit);
    else if (a == "--seed" && has_value) ok = ParseNumber(argv[++i], &seed) && seed >= 0.0 && seed <= 4e9 && seed == std::floor(seed);
    else ok = false;
    if (!ok) return std::cerr << "classmate plan: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (map_path.empty() || scen_path.empty()) return std::cerr << kUsage, 2;
  nav::PlannerOptions options;
  options.seed = static_cast<std::uint64_t>(seed);
  std::unique_ptr<nav::GlobalPlanner> planner = nav::MakePlanner(planner_name, options);
  if (!planner) return std::cerr << "classmate plan: unknown planner '" << planner_name << "'\n" << kUsage, 2;
  try {
    const io::MovingAiMap map = io::ReadMovingAiMap(map_path);
    const std::vector<io::MovingAiQuery> queries = io::ReadMovingAiScenarios(scen_path, &map);
    const nav::Costmap costmap = nav::CostmapFromMovingAi(map);
    nlohmann::ordered_json out_queries = nlohmann::ordered_json::array();
    std::vector<double> ms_all, ratios, grid_ratios;
    int failed = 0, suboptimal = 0, shorter = 0;
    const auto step = static_cast<std::size_t>(every);
    for (std::size_t k = 0; k < queries.size(); k += step) {
      if (limit > 0.0 && ms_all.size() >= static_cast<std::size_t>(limit)) break;
      const io::MovingAiQuery& q = queries[k];
      const auto t0 = std::chrono::steady_clock::now();
      const nav::GridPath path = planner->Plan(costmap, {q.start_x, q.start_y}, {q.goal_x, q.goal_y});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ms_all.push_back(ms);
      nlohmann::ordered_json j = {{"start_x", q.start_x}, {"start_y", q.start_y}, {"goal_x", q.goal_x},
                                  {"goal_y", q.goal_y}};
      if (path.found()) {
        j["length"] = path.length;
        j["grid_length"] = path.grid_length;
        ratios.push_back(Ratio(path.length, q.optimal_length));
        grid_ratios.push_back(Ratio(path.grid_length, q.optimal_length));
        if (grid_ratios.back() > 1.0001) ++suboptimal;
        if (ratios.back() < 0.9999) ++shorter;
      } else {
        j["length"] = nullptr;
        j["grid_length"] = nullptr;
        j["status"] = nav::ToString(path.status);
        ++failed;
      }
      j["optimal"] = q.optimal_length;
      j["ms"] = std::round(ms * 1000.0) / 1000.0;
      j["expansions"] = path.expansions;
      out_queries.push_back(std::move(j));
    }
    std::printf("%s on %s (%d x %d): %zu queries, %d without a path, %d longer than optimal x 1.0001 on the grid\n",
                planner->name(), map_path.c_str(), map.width, map.height, ms_all.size(), failed, suboptimal);
    std::printf("  grid length / optimal: mean %.6f, max %.6f\n", Mean(grid_ratios), Max(grid_ratios));
    std::printf("  path length / optimal: mean %.6f, max %.6f (%d shorter than optimal: any-angle segments)\n",
                Mean(ratios), Max(ratios), shorter);
    std::printf("  time per query: median %.3f ms, p90 %.3f ms, max %.3f ms, mean %.3f ms\n", Percentile(ms_all, 0.5),
                Percentile(ms_all, 0.9), Percentile(ms_all, 1.0), Mean(ms_all));
    if (!json_path.empty()) {
      nlohmann::ordered_json j;
      j["planner"] = planner->name();
      j["map"] = map_path;
      j["seed"] = options.seed;
      j["queries"] = std::move(out_queries);
      j["failed"] = failed;
      j["mean_ratio"] = Mean(ratios);
      j["max_ratio"] = Max(ratios);
      j["mean_grid_ratio"] = Mean(grid_ratios);
      j["max_grid_ratio"] = Max(grid_ratios);
      j["median_ms"] = Percentile(ms_all, 0.5);
      j["p90_ms"] = Percentile(ms_all, 0.9);
      io::WriteFileAtomically(json_path, j.dump(1) + "\n");
    }
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& ex) {
    std::cerr << "classmate plan: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
