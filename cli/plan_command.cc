// classmate plan --map M.map --scen M.map.scen --planner astar|ga --json OUT [--every K] [--limit N]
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
    "                      [--every K] [--limit N]\n"
    "  --map      a Moving AI map (type octile)\n"
    "  --scen     its scenario file; each query's optimal length is checked against the path\n"
    "  --planner  astar (default): 8-connected A*, no corner cutting; ga: seed 001's genetic algorithm\n"
    "  --json     per-query results {\"queries\": [{start_x, start_y, goal_x, goal_y, length,\n"
    "             optimal, ms}], ...}, written atomically\n"
    "  --every K  only every K-th query (default 1: all); --limit N: at most N queries\n";

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int RunPlan(int argc, char** argv) {
  std::string map_path, scen_path, json_path, planner_name = "astar";
  double every = 1.0, limit = 0.0;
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
    else ok = false;
    if (!ok) return std::cerr << "classmate plan: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (map_path.empty() || scen_path.empty()) return std::cerr << kUsage, 2;
  std::unique_ptr<nav::GlobalPlanner> planner = nav::MakePlanner(planner_name, nav::PlannerOptions{});
  if (!planner) return std::cerr << "classmate plan: unknown planner '" << planner_name << "'\n" << kUsage, 2;
  try {
    const io::MovingAiMap map = io::ReadMovingAiMap(map_path);
    const std::vector<io::MovingAiQuery> queries = io::ReadMovingAiScenarios(scen_path, &map);
    const nav::Costmap costmap = nav::CostmapFromMovingAi(map);
    nlohmann::ordered_json out_queries = nlohmann::ordered_json::array();
    std::vector<double> ms_all, ratios;
    int failed = 0, suboptimal = 0;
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
        const double ratio = q.optimal_length > 0.0 ? path.length / q.optimal_length : (path.length == 0.0 ? 1.0 : 2.0);
        ratios.push_back(ratio);
        if (ratio > 1.0001) ++suboptimal;
      } else {
        j["length"] = nullptr;
        j["status"] = nav::ToString(path.status);
        ++failed;
      }
      j["optimal"] = q.optimal_length;
      j["ms"] = std::round(ms * 1000.0) / 1000.0;
      j["expansions"] = path.expansions;
      out_queries.push_back(std::move(j));
    }
    const double max_ratio = ratios.empty() ? 0.0 : *std::max_element(ratios.begin(), ratios.end());
    double mean_ratio = 0.0;
    for (double r : ratios) mean_ratio += r / static_cast<double>(ratios.size());
    std::printf("%s on %s (%d x %d): %zu queries, %d without a path, %d longer than optimal x 1.0001\n",
                planner->name(), map_path.c_str(), map.width, map.height, ms_all.size(), failed, suboptimal);
    std::printf("  length / optimal: mean %.6f, max %.6f; time per query: median %.3f ms, p90 %.3f ms, max %.3f ms\n",
                mean_ratio, max_ratio, Percentile(ms_all, 0.5), Percentile(ms_all, 0.9), Percentile(ms_all, 1.0));
    if (!json_path.empty()) {
      nlohmann::ordered_json j;
      j["planner"] = planner->name();
      j["map"] = map_path;
      j["queries"] = std::move(out_queries);
      j["failed"] = failed;
      j["mean_ratio"] = mean_ratio;
      j["max_ratio"] = max_ratio;
      j["median_ms"] = Percentile(ms_all, 0.5);
      io::WriteFileAtomically(json_path, j.dump(1) + "\n");
    }
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& ex) {
    std::cerr << "classmate plan: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
