#include "engine/nav/genetic_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/nav/chain_evolution.h"
#include "engine/nav/planner_random.h"
#include "engine/nav/segment_check.h"

namespace classmate::nav {
namespace {

bool Fitter(const Individual& a, const Individual& b) { return a.fitness > b.fitness; }

}  // namespace

std::string GeneticPlannerOptions::Validate() const {
  if (population < 2) return "population must be at least 2";
  if (elites < 0 || elites >= population) return "elites must be in 0 .. population - 1";
  if (tournament < 1) return "tournament must be at least 1";
  if (!(crossover_rate >= 0.0 && crossover_rate <= 1.0)) return "crossover_rate must be in 0 .. 1";
  if (!(mutation_rate >= 0.0 && mutation_rate <= 1.0)) return "mutation_rate must be in 0 .. 1";
  if (max_generations < 0) return "max_generations must not be negative";
  if (stall_generations < 1) return "stall_generations must be at least 1";
  if (!(time_budget_ms >= 0.0)) return "time_budget_ms must not be negative";
  if (max_via_points < 1) return "max_via_points must be at least 1";
  if (!(reroute_rate >= 0.0 && reroute_rate <= 1.0)) return "reroute_rate must be in 0 .. 1";
  if (seeding.walks < 0 || seeding.trees < 0) return "seeding.walks and seeding.trees must not be negative";
  if (!(seeding.walk_noise >= 0.0)) return "seeding.walk_noise must not be negative";
  if (seeding.max_walk_steps < 0) return "seeding.max_walk_steps must not be negative";
  if (seeding.random_tree.max_samples < 0 || seeding.random_tree.max_step < 1) {
    return "seeding.random_tree needs max_samples >= 0 and max_step >= 1";
  }
  if (!(planner.cost_weight >= 0.0)) return "cost_weight must not be negative";
  return "";
}

GeneticPlanner::GeneticPlanner(GeneticPlannerOptions options) : options_(std::move(options)) {
  const std::string error = options_.Validate();
  if (!error.empty()) throw std::invalid_argument("genetic planner: " + error);
}

GridPath GeneticPlanner::Plan(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  stats_ = Stats{};
  GridPath path;
  path.status = CheckEnds(costmap, start, goal, options_.planner);
  if (path.status != PlanStatus::kFound) return path;
  PlannerRandom random(options_.planner.seed);
  ChainEvolution evolution(costmap, start, goal, options_, &random);
  path.status = PlanStatus::kFound;
  path.cells.push_back(start);
  if ((start == goal).all()) return path;
  // Where the straight segment is free and cost does not count, it is the
  // chain equation (4) ranks first (the triangle inequality): no need to evolve.
  const SegmentCheck direct = CheckSegment(costmap, start, goal, options_.planner);
  if (direct.blocked == 0 && options_.planner.cost_weight == 0.0) {
    path.cells.push_back(goal);
    path.length = path.cost = direct.length;
    path.grid_length = PathLength(GridMovesAlong(costmap, path.cells, options_.planner));
    path.expansions = 1;
    return path;
  }

  // Initial population: the direct segment, the seed chains, and mutated
  // copies of those (random chains when no seed got there).
  const auto out_of_time = [&] {
    return options_.time_budget_ms > 0.0 &&
           std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() >=
               options_.time_budget_ms;
  };
  const ChainSeeds seeded = SeedChains(costmap, start, goal, options_.planner, options_.seeding, &random, out_of_time);
  stats_.seed_walks_found = seeded.walks_found;
  stats_.seed_trees_found = seeded.trees_found;
  stats_.segment_checks = seeded.segment_checks;
  stats_.no_path_proved = seeded.no_path_proved;
  if (seeded.no_path_proved) {
    path.status = PlanStatus::kNoPath;
    path.cells.clear();
    return path;
  }
  std::vector<ViaPoints> seeds;
  std::size_t longest = 0;
  for (const std::vector<Eigen::Array2i>& chain : seeded.chains) {
    seeds.emplace_back(chain.begin() + 1, chain.end() - 1);
    longest = std::max(longest, seeds.back().size());
  }
  evolution.AllowViaPoints(longest);
  std::vector<Individual> population;
  population.push_back(evolution.Make({}));
  for (const ViaPoints& seed : seeds) population.push_back(evolution.Make(seed));
  while (population.size() < static_cast<std::size_t>(options_.population)) {
    ViaPoints via;
    if (!seeds.empty()) {
      via = seeds[static_cast<std::size_t>(random.Index(static_cast<int>(seeds.size())))];
    } else {
      for (int n = 1 + random.Index(4); n > 0; --n) via.push_back(RandomPassableCell(costmap, options_.planner, &random, start));
    }
    for (int n = 1 + random.Index(3); n > 0; --n) evolution.Mutate(&via);
    population.push_back(evolution.Make(std::move(via)));
  }

  // Generations: elites survive, the rest are children of tournament winners.
  std::stable_sort(population.begin(), population.end(), Fitter);
  population.resize(static_cast<std::size_t>(options_.population));  // more seeds than places: the fittest
  double best = population.front().fitness;
  int stall = 0;
  std::vector<Individual> next;
  while (stats_.generations < options_.max_generations && stall < options_.stall_generations) {
    if (out_of_time()) {
      stats_.time_budget_hit = true;
      break;
    }
    next.assign(population.begin(), population.begin() + options_.elites);
    while (next.size() < population.size()) next.push_back(evolution.Child(population));
    population.swap(next);
    std::stable_sort(population.begin(), population.end(), Fitter);
    ++stats_.generations;
    if (population.front().fitness > best * (1.0 + 1e-12)) {
      best = population.front().fitness;
      stall = 0;
    } else {
      ++stall;
    }
  }

  const Individual& winner = population.front();
  path.expansions = evolution.evaluations();
  if (winner.blocked > 0) {
    path.status = PlanStatus::kNoPath;
    path.cells.clear();
    return path;
  }
  path.cells.insert(path.cells.end(), winner.via.begin(), winner.via.end());
  path.cells.push_back(goal);
  path.length = PathLength(path.cells);
  path.cost = winner.distance;
  path.grid_length = PathLength(GridMovesAlong(costmap, path.cells, options_.planner));
  return path;
}

}  // namespace classmate::nav
