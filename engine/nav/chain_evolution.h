#pragma once
// The genetic planner's operators on one query (genetic_planner.h): the
// fitness of equation (4) over a chain of via-points with its collision
// penalty, tournament selection, crossover and the mutations. A chain holds
// the via-points only; the start and the goal are the query's.

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "engine/nav/genetic_planner.h"
#include "engine/nav/planner_random.h"

namespace classmate::nav {

using ViaPoints = std::vector<Eigen::Array2i>;

struct Individual {
  ViaPoints via;
  double distance = 0.0;  ///< sum of the weighted segment lengths
  int blocked = 0;        ///< impassable cells the segments touch
  double fitness = 0.0;   ///< equation (4) with the penalty
};

class ChainEvolution {
 public:
  /// Keeps references to all four: they must outlive it.
  ChainEvolution(const Costmap& costmap, const Eigen::Array2i& start, const Eigen::Array2i& goal,
                 const GeneticPlannerOptions& options, PlannerRandom* random);

  /// The longest chromosome there will be (max_via_points or a longer
  /// initial chain); call before evaluating any, the penalty depends on it.
  void AllowViaPoints(std::size_t n);
  /// An evaluated individual of `via` (repeats and the ends dropped).
  Individual Make(ViaPoints via);
  /// A child of two tournament winners (or of one), mutated.
  Individual Child(const std::vector<Individual>& population);
  /// Move, insert or delete a via-point, or (reroute_rate) reroute a stretch.
  void Mutate(ViaPoints* via);

  long evaluations() const { return evaluations_; }

 private:
  /// Node k of the chain: 0 the start, 1..n the via-points, n + 1 the goal.
  const Eigen::Array2i& Node(const ViaPoints& via, std::size_t k) const {
    return k == 0 ? start_ : k <= via.size() ? via[k - 1] : goal_;
  }
  void Evaluate(Individual* ind);
  void Tidy(ViaPoints* via) const;
  const Individual& Tournament(const std::vector<Individual>& population);
  ViaPoints Crossover(const ViaPoints& a, const ViaPoints& b);
  /// A step of 1 .. max_sigma cells, spread evenly over the scales.
  double Scale(double max_sigma) { return std::pow(max_sigma, random_->Uniform()); }
  /// A passable cell drawn around `centre` (four tries).
  bool Near(const Eigen::Vector2d& centre, double sigma, Eigen::Array2i* cell);
  void Reroute(ViaPoints* via);

  const Costmap& costmap_;
  const Eigen::Array2i start_, goal_;
  const GeneticPlannerOptions& options_;
  PlannerRandom* random_;
  double penalty_ = 0.0;
  std::size_t max_vias_ = 0;
  double max_sigma_ = 2.0;
  long evaluations_ = 0;
};

}  // namespace classmate::nav
