#include "engine/nav/genetic_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "engine/nav/planner_random.h"
#include "engine/nav/random_walk.h"
#include "engine/nav/segment_check.h"

namespace classmate::nav {
namespace {

using Chain = std::vector<Eigen::Array2i>;  // the via-points, start and goal excluded

struct Individual {
  Chain via;
  double distance = 0.0;  // sum of the weighted segment lengths
  int blocked = 0;
  double fitness = 0.0;
};

// The operators of one run: a costmap, a query and the random stream.
class Evolution {
 public:
  Evolution(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
            const GeneticPlannerOptions& options, PlannerRandom* random)
      : costmap_(costmap), start_(start), goal_(goal), options_(options), random_(random) {
    const double diagonal = std::hypot(costmap.limits.width, costmap.limits.height);
    // Larger than any chain's distance: fitness ranks by blocked cells first.
    penalty_ = (options.max_via_points + 1) * diagonal * (1.0 + options.planner.cost_weight) + 1.0;
    max_sigma_ = std::max(2.0, 0.125 * std::max(costmap.limits.width, costmap.limits.height));
  }

  long evaluations() const { return evaluations_; }

  const Eigen::Array2i& Node(const Chain& via, std::size_t k) const {
    return k == 0 ? start_ : k <= via.size() ? via[k - 1] : goal_;
  }

  // Equation (4) over the chain, with the collision penalty.
  void Evaluate(Individual* ind) {
    ++evaluations_;
    ind->distance = 0.0;
    ind->blocked = 0;
    for (std::size_t k = 0; k <= ind->via.size(); ++k) {
      const SegmentCheck s = CheckSegment(costmap_, Node(ind->via, k), Node(ind->via, k + 1), options_.planner);
      ind->distance += s.cost;
      ind->blocked += s.blocked;
    }
    ind->fitness = 1.0 / (ind->distance + penalty_ * ind->blocked + 1e-12);
  }

  // Drops repeated via-points and via-points on the start or the goal.
  void Tidy(Chain* via) const {
    Chain out;
    out.reserve(via->size());
    Eigen::Array2i previous = start_;
    for (const Eigen::Array2i& v : *via) {
      if ((v == previous).all() || (v == goal_).all()) continue;
      out.push_back(v);
      previous = v;
    }
    if (out.size() > static_cast<std::size_t>(options_.max_via_points)) out.resize(options_.max_via_points);
    *via = std::move(out);
  }

  const Individual& Tournament(const std::vector<Individual>& population) {
    const Individual* best = &population[static_cast<std::size_t>(random_->Index(static_cast<int>(population.size())))];
    for (int k = 1; k < options_.tournament; ++k) {
      const Individual& other = population[static_cast<std::size_t>(random_->Index(static_cast<int>(population.size())))];
      if (other.fitness > best->fitness) best = &other;
    }
    return *best;
  }

  // One-point crossover where the parents come closest: a's chain up to a
  // random node, then b's from its node nearest to that one.
  Chain Crossover(const Chain& a, const Chain& b) {
    const std::size_t i = static_cast<std::size_t>(random_->Index(static_cast<int>(a.size()) + 1));  // 0 = start
    const Eigen::Array2i& cut = Node(a, i);
    std::size_t j = b.size() + 1;  // the goal
    double nearest = (goal_ - cut).cast<double>().matrix().squaredNorm();
    for (std::size_t k = 1; k <= b.size(); ++k) {
      const double d2 = (b[k - 1] - cut).cast<double>().matrix().squaredNorm();
      if (d2 < nearest) {
        nearest = d2;
        j = k;
      }
    }
    Chain child(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i));
    if (j <= b.size()) child.insert(child.end(), b.begin() + static_cast<std::ptrdiff_t>(j - 1), b.end());
    return child;
  }

  // A step of 1 .. max_sigma cells, spread evenly over the scales.
  double Scale(double max_sigma) { return std::pow(max_sigma, random_->Uniform()); }

  bool Near(const Eigen::Vector2d& centre, double sigma, Eigen::Array2i* cell) {
    for (int attempt = 0; attempt < 4; ++attempt) {
      const Eigen::Array2i c(static_cast<int>(std::lround(centre.x() + sigma * random_->Normal())),
                             static_cast<int>(std::lround(centre.y() + sigma * random_->Normal())));
      if (Passable(costmap_, c, options_.planner)) {
        *cell = c;
        return true;
      }
    }
    return false;
  }

  // Move, insert or delete a via-point.
  void Mutate(Chain* via) {
    const int op = via->empty() ? 1 : random_->Index(3);
    if (op == 0) {  // move
      Eigen::Array2i& v = (*via)[static_cast<std::size_t>(random_->Index(static_cast<int>(via->size())))];
      Near(v.cast<double>().matrix(), Scale(max_sigma_), &v);
    } else if (op == 1) {  // insert on a segment, near a random point of it
      if (via->size() >= static_cast<std::size_t>(options_.max_via_points)) return;
      const std::size_t k = static_cast<std::size_t>(random_->Index(static_cast<int>(via->size()) + 1));
      const Eigen::Vector2d a = Node(*via, k).cast<double>().matrix(), b = Node(*via, k + 1).cast<double>().matrix();
      const double length = (b - a).norm();
      Eigen::Array2i cell;
      if (Near(a + random_->Uniform() * (b - a), Scale(std::max(2.0, 0.5 * length)), &cell)) {
        via->insert(via->begin() + static_cast<std::ptrdiff_t>(k), cell);
      }
    } else {  // delete
      via->erase(via->begin() + random_->Index(static_cast<int>(via->size())));
    }
  }

  Individual Make(Chain via) {
    Individual ind;
    ind.via = std::move(via);
    Tidy(&ind.via);
    Evaluate(&ind);
    return ind;
  }

  Individual Child(const std::vector<Individual>& population) {
    Chain via = Tournament(population).via;
    if (random_->Chance(options_.crossover_rate)) via = Crossover(via, Tournament(population).via);
    for (double p = options_.mutation_rate; random_->Chance(p); p *= 0.5) Mutate(&via);
    return Make(std::move(via));
  }

  PlannerRandom* random() { return random_; }

 private:
  const Costmap& costmap_;
  const Eigen::Array2i start_, goal_;
  const GeneticPlannerOptions& options_;
  PlannerRandom* random_;
  double penalty_ = 0.0;
  double max_sigma_ = 2.0;
  long evaluations_ = 0;
};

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
  if (seed_walks < 0 || seed_trees < 0) return "seed_walks and seed_trees must not be negative";
  if (!(walk_noise >= 0.0)) return "walk_noise must not be negative";
  if (max_walk_steps < 0) return "max_walk_steps must not be negative";
  if (random_tree.max_samples < 0 || random_tree.max_step < 1) return "random_tree needs max_samples >= 0, max_step >= 1";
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
  Evolution evolution(costmap, start, goal, options_, &random);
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

  // Initial population: the direct segment, random walks (the first one
  // straight for the goal, the others by way of a random cell), RRT-Connect
  // chains, and mutated copies of those (random chains when none got there).
  std::vector<Individual> population;
  population.push_back(evolution.Make({}));
  std::vector<Chain> seeds;
  const auto out_of_time = [&] {
    return options_.time_budget_ms > 0.0 &&
           std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() >=
               options_.time_budget_ms;
  };
  const auto add_seed = [&](const std::vector<Eigen::Array2i>& chain) {
    seeds.emplace_back(chain.begin() + 1, chain.end() - 1);
    population.push_back(evolution.Make(seeds.back()));
  };
  const long walk_steps =
      options_.max_walk_steps > 0 ? options_.max_walk_steps : 4 * static_cast<long>(costmap.limits.num_cells());
  for (int k = 0; k < options_.seed_walks && !out_of_time(); ++k) {
    const auto walk = [&](const Eigen::Array2i& from, const Eigen::Array2i& to) {
      return WalkTowards(costmap, from, to, options_.planner, options_.walk_noise, walk_steps, &random);
    };
    std::vector<Eigen::Array2i> cells;
    if (k == 0) {
      RandomWalk straight = walk(start, goal);
      if (straight.exhausted) {  // the start's whole region searched: no chain can be collision free
        stats_.no_path_proved = true;
        path.status = PlanStatus::kNoPath;
        path.cells.clear();
        return path;
      }
      cells = std::move(straight.cells);
    } else {
      const Eigen::Array2i via = RandomPassableCell(costmap, options_.planner, &random, goal);
      cells = walk(start, via).cells;
      const std::vector<Eigen::Array2i> rest = cells.empty() ? cells : walk(via, goal).cells;
      if (rest.empty()) continue;
      cells.insert(cells.end(), rest.begin() + 1, rest.end());
    }
    if (cells.empty()) continue;
    add_seed(ChainAlong(costmap, cells, options_.planner));
    ++stats_.seed_walks_found;
  }
  for (int k = 0; k < options_.seed_trees && !out_of_time(); ++k) {
    const Chain chain = RandomTreeChain(costmap, start, goal, options_.planner, options_.random_tree, &random,
                                        &stats_.segment_checks);
    if (chain.empty()) break;  // the budget did not suffice once: it will not the next time
    add_seed(chain);
    ++stats_.seed_trees_found;
  }
  while (population.size() < static_cast<std::size_t>(options_.population)) {
    Chain via;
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
