#pragma once
// Seed 001's genetic algorithm (section 3.5, Algorithm 2) as a global
// planner. A chromosome is a chain of via-points; its path is the polyline
// start -> via_1 -> ... -> via_n -> goal. Equation (4) gives the fitness of
// one via-point y between the start and the goal g,
//   f = 1 / (d(start, y) + d(y, g)),
// here generalised to the chain, with a penalty for segments that are not
// collision free (segment_check.h: cell by cell, the A*'s corner rule):
//   f = 1 / (sum_k d(p_k, p_k+1) + P * blocked cells),
// d the segment's length weighted by the cells' cost (PlannerOptions), P
// larger than any chain's length, so that a collision-free chain always
// beats one that collides. The result is never a colliding path: when no
// chain in the budget is collision free, Plan reports kNoPath.
//
// The population starts from the direct segment and from random walks and
// RRT-Connect chains (chain_seeds.h); each generation keeps the elites,
// picks parents by tournament, crosses them over where their chains come
// closest and mutates the children: move, insert or delete a via-point,
// and now and again replace a stretch of the chain by a random walk (a way
// through another door). No shortest-path search is used. Deterministic for
// a seed unless the time budget cuts a run short. docs/navigation.md says
// why these choices.
//
// The returned GridPath's cells are the chain (straight segments between
// them); length is the polyline's; grid_length the same path as 8-connected
// moves (GridMovesAlong), the figure comparable with the A*'s optimum.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/nav/global_planner.h"
#include "engine/nav/chain_seeds.h"

namespace classmate::nav {

struct GeneticPlannerOptions {
  PlannerOptions planner;     ///< passability, cost weight and the seed
  int population = 40;        ///< chromosomes per generation
  int elites = 2;             ///< best chromosomes copied unchanged into the next generation
  int tournament = 3;         ///< candidates per parent selection
  double crossover_rate = 0.7;  ///< share of children made from two parents
  double mutation_rate = 0.9;   ///< chance of a first mutation; each further one has half that chance
  int max_generations = 400;
  int stall_generations = 60;  ///< stop after this many generations without a better chromosome
  double time_budget_ms = 0.0;  ///< stop after this long (0: no limit; a limit hit makes runs differ)
  /// Longest chromosome mutation and crossover make (an initial chain may be
  /// longer: a maze needs a via-point at every turn).
  int max_via_points = 256;
  /// Share of mutations that replace a stretch of the chain by a random walk.
  double reroute_rate = 0.1;
  ChainSeedOptions seeding;  ///< the initial chains

  /// Empty when the options are usable, else what is wrong with them.
  std::string Validate() const;
};

class GeneticPlanner : public GlobalPlanner {
 public:
  /// Throws std::invalid_argument with Validate()'s message for bad options.
  explicit GeneticPlanner(GeneticPlannerOptions options = {});
  const char* name() const override { return "ga"; }
  GridPath Plan(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal) override;

  /// What the last Plan did (for benchmarks and tests).
  struct Stats {
    int generations = 0;
    int seed_walks_found = 0;     ///< random walks that reached the goal
    int seed_trees_found = 0;     ///< RRT-Connect chains that joined start and goal
    long segment_checks = 0;      ///< by the random trees
    bool no_path_proved = false;  ///< a walk searched the start's whole region
    bool time_budget_hit = false;
  };
  const Stats& last_stats() const { return stats_; }

 private:
  GeneticPlannerOptions options_;
  Stats stats_;
};

}  // namespace classmate::nav
