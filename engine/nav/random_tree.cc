#include "engine/nav/random_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/nav/segment_check.h"

namespace classmate::nav {
namespace {

struct Tree {
  std::vector<Eigen::Array2i> cells;
  std::vector<int> parent;

  void Add(const Eigen::Array2i& cell, int from) {
    cells.push_back(cell);
    parent.push_back(from);
  }
  int Nearest(const Eigen::Array2i& q) const {
    int best = 0;
    std::int64_t best_d2 = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const std::int64_t dx = cells[k].x() - q.x(), dy = cells[k].y() - q.y();
      const std::int64_t d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = static_cast<int>(k);
      }
    }
    return best;
  }
  /// Root first, `node` last.
  std::vector<Eigen::Array2i> Branch(int node) const {
    std::vector<Eigen::Array2i> out;
    for (int k = node; k != -1; k = parent[static_cast<std::size_t>(k)]) out.push_back(cells[static_cast<std::size_t>(k)]);
    std::reverse(out.begin(), out.end());
    return out;
  }
};

class Grower {
 public:
  Grower(const Costmap& costmap, const PlannerOptions& planner_options, const RandomTreeOptions& options,
         long* checks)
      : costmap_(costmap), planner_options_(planner_options), options_(options), checks_(checks) {}

  bool Free(const Eigen::Array2i& a, const Eigen::Array2i& b) {
    ++*checks_;
    return CheckSegment(costmap_, a, b, planner_options_).blocked == 0;
  }

  /// Grows `tree` from its node nearest `target` by at most max_step towards
  /// it, halving the step while the segment is blocked. The new node's index,
  /// or -1.
  int Extend(Tree* tree, const Eigen::Array2i& target) {
    const int near = tree->Nearest(target);
    const Eigen::Array2i from = tree->cells[static_cast<std::size_t>(near)];
    const Eigen::Vector2d delta = (target - from).cast<double>().matrix();
    const double distance = delta.norm();
    if (distance == 0.0) return -1;
    for (double step = std::min<double>(options_.max_step, distance); step >= 1.0; step *= 0.5) {
      const Eigen::Vector2d p = from.cast<double>().matrix() + delta * (step / distance);
      const Eigen::Array2i cell(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
      if ((cell == from).all() || !Passable(costmap_, cell, planner_options_) || !Free(from, cell)) continue;
      tree->Add(cell, near);
      return static_cast<int>(tree->cells.size()) - 1;
    }
    return -1;
  }

 private:
  const Costmap& costmap_;
  const PlannerOptions& planner_options_;
  const RandomTreeOptions& options_;
  long* checks_;
};

}  // namespace

Eigen::Array2i RandomPassableCell(const Costmap& costmap, const PlannerOptions& options, PlannerRandom* random,
                                  const Eigen::Array2i& fallback) {
  for (int attempt = 0; attempt < 64; ++attempt) {
    const Eigen::Array2i cell(random->Index(costmap.limits.width), random->Index(costmap.limits.height));
    if (Passable(costmap, cell, options)) return cell;
  }
  return fallback;
}

std::vector<Eigen::Array2i> RandomTreeChain(const Costmap& costmap, const Eigen::Array2i& start,
                                            const Eigen::Array2i& goal, const PlannerOptions& planner_options,
                                            const RandomTreeOptions& options, PlannerRandom* random,
                                            long* segment_checks) {
  long checks = 0;
  Grower grower(costmap, planner_options, options, &checks);
  Tree from_start, from_goal;
  from_start.Add(start, -1);
  from_goal.Add(goal, -1);
  Tree* a = &from_start;
  Tree* b = &from_goal;
  std::vector<Eigen::Array2i> chain;
  for (int sample = 0; sample < options.max_samples && chain.empty(); ++sample) {
    // Extend one tree towards a random cell, then try to join the other to
    // the new node with one straight segment, else grow it one step closer.
    const int added = grower.Extend(a, RandomPassableCell(costmap, planner_options, random, goal));
    if (added >= 0) {
      const Eigen::Array2i& cell = a->cells[static_cast<std::size_t>(added)];
      const int near = b->Nearest(cell);
      if (grower.Free(b->cells[static_cast<std::size_t>(near)], cell)) {
        std::vector<Eigen::Array2i> head = a->Branch(added), tail = b->Branch(near);
        if (a != &from_start) std::swap(head, tail);
        chain = std::move(head);
        chain.insert(chain.end(), tail.rbegin(), tail.rend());
      } else {
        grower.Extend(b, cell);
      }
    }
    std::swap(a, b);
  }
  if (segment_checks) *segment_checks += checks;
  return chain;
}

}  // namespace classmate::nav
