#include "engine/nav/chain_evolution.h"

#include <algorithm>
#include <cmath>

#include "engine/nav/random_walk.h"
#include "engine/nav/segment_check.h"

namespace classmate::nav {

ChainEvolution::ChainEvolution(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                               const GeneticPlannerOptions& options, PlannerRandom* random)
    : costmap_(costmap), start_(start), goal_(goal), options_(options), random_(random) {
  max_sigma_ = std::max(2.0, 0.125 * std::max(costmap.limits.width, costmap.limits.height));
  AllowViaPoints(static_cast<std::size_t>(options.max_via_points));
}

void ChainEvolution::AllowViaPoints(std::size_t n) {
  max_vias_ = std::max(n, static_cast<std::size_t>(options_.max_via_points));
  // Larger than any chain's distance: fitness ranks by blocked cells first.
  const double diagonal = std::hypot(costmap_.limits.width, costmap_.limits.height);
  penalty_ = static_cast<double>(max_vias_ + 1) * diagonal * (1.0 + options_.planner.cost_weight) + 1.0;
}

// Equation (4) over the chain, with the collision penalty.
void ChainEvolution::Evaluate(Individual* ind) {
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
void ChainEvolution::Tidy(ViaPoints* via) const {
  ViaPoints out;
  out.reserve(via->size());
  Eigen::Array2i previous = start_;
  for (const Eigen::Array2i& v : *via) {
    if ((v == previous).all() || (v == goal_).all()) continue;
    out.push_back(v);
    previous = v;
  }
  *via = std::move(out);
}

const Individual& ChainEvolution::Tournament(const std::vector<Individual>& population) {
  const Individual* best = &population[static_cast<std::size_t>(random_->Index(static_cast<int>(population.size())))];
  for (int k = 1; k < options_.tournament; ++k) {
    const Individual& other = population[static_cast<std::size_t>(random_->Index(static_cast<int>(population.size())))];
    if (other.fitness > best->fitness) best = &other;
  }
  return *best;
}

// One-point crossover where the parents come closest: a's chain up to a
// random node, then b's from its node nearest to that one.
ViaPoints ChainEvolution::Crossover(const ViaPoints& a, const ViaPoints& b) {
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
  const std::size_t size = i + (b.size() + 1 - j);
  if (size > a.size() && size > static_cast<std::size_t>(options_.max_via_points)) return a;  // too long
  ViaPoints child(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(i));
  if (j <= b.size()) child.insert(child.end(), b.begin() + static_cast<std::ptrdiff_t>(j - 1), b.end());
  return child;
}

bool ChainEvolution::Near(const Eigen::Vector2d& centre, double sigma, Eigen::Array2i* cell) {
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

// Replaces the via-points between two nodes of the chain (up to
// kRerouteSpan apart) by a random walk between them, made a chain by line
// of sight: a way through another gap that moving single via-points
// would not find.
void ChainEvolution::Reroute(ViaPoints* via) {
  constexpr int kRerouteSpan = 8;
  const int nodes = static_cast<int>(via->size()) + 2;
  const int i = random_->Index(nodes - 1);
  const int j = i + 1 + random_->Index(std::min(kRerouteSpan, nodes - 1 - i));
  const Eigen::Array2i from = Node(*via, static_cast<std::size_t>(i)), to = Node(*via, static_cast<std::size_t>(j));
  if ((from == to).all()) return;
  long budget = 16 * static_cast<long>(std::ceil((to - from).cast<double>().matrix().norm())) + 64;
  if (options_.seeding.max_walk_steps > 0) budget = std::min(budget, options_.seeding.max_walk_steps);
  const RandomWalk walk = WalkTowards(costmap_, from, to, options_.planner, options_.seeding.walk_noise, budget, random_);
  if (walk.cells.empty()) return;
  const std::vector<Eigen::Array2i> chain = ChainAlong(costmap_, walk.cells, options_.planner);
  const std::size_t size = via->size() - static_cast<std::size_t>(j - i - 1) + (chain.size() - 2);
  if (size > via->size() && size > static_cast<std::size_t>(options_.max_via_points)) return;  // too long
  ViaPoints out(via->begin(), via->begin() + i);
  out.insert(out.end(), chain.begin() + 1, chain.end() - 1);
  out.insert(out.end(), via->begin() + (j - 1), via->end());
  *via = std::move(out);
}

// Move, insert or delete a via-point, or now and again reroute a stretch.
void ChainEvolution::Mutate(ViaPoints* via) {
  if (random_->Chance(options_.reroute_rate)) return Reroute(via);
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

Individual ChainEvolution::Child(const std::vector<Individual>& population) {
  ViaPoints via = Tournament(population).via;
  if (random_->Chance(options_.crossover_rate)) via = Crossover(via, Tournament(population).via);
  for (double p = options_.mutation_rate; random_->Chance(p); p *= 0.5) Mutate(&via);
  return Make(std::move(via));
}

Individual ChainEvolution::Make(ViaPoints via) {
  Individual ind;
  ind.via = std::move(via);
  Tidy(&ind.via);
  Evaluate(&ind);
  return ind;
}

}  // namespace classmate::nav
