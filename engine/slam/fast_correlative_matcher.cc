#include "engine/slam/fast_correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace classmate::slam {
namespace {

struct Candidate {
  int angle = 0;  // index into the rotated scans
  int x = 0;      // offset in fine cells
  int y = 0;
  double score = 0.0;
};

class Search {
 public:
  Search(const PrecomputationStack& stack, std::vector<std::vector<Eigen::Array2i>> scans, int linear_cells)
      : stack_(stack), scans_(std::move(scans)), linear_cells_(linear_cells) {}

  double Score(int depth, const Candidate& c) const {
    const std::vector<Eigen::Array2i>& cells = scans_[static_cast<std::size_t>(c.angle)];
    double sum = 0.0;
    for (const Eigen::Array2i& p : cells) sum += stack_.Get(depth, p.x() + c.x, p.y() + c.y);
    return sum / static_cast<double>(std::max<std::size_t>(1, cells.size()));
  }

  void ScoreAndSort(int depth, std::vector<Candidate>* candidates) const {
    for (Candidate& c : *candidates) c.score = Score(depth, c);
    std::sort(candidates->begin(), candidates->end(),
              [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  }

  // Hess et al. 2016, Algorithm 3: depth-first, best child first, prune every
  // candidate whose bound cannot beat the best leaf found so far.
  Candidate Branch(const std::vector<Candidate>& candidates, int depth, double min_score) const {
    Candidate best;
    best.score = min_score;
    if (depth == 0) {
      if (!candidates.empty() && candidates.front().score > min_score) return candidates.front();
      return best;
    }
    for (const Candidate& c : candidates) {
      if (c.score <= best.score) break;
      const int half = 1 << (depth - 1);
      std::vector<Candidate> children;
      for (int dx : {0, half}) {
        for (int dy : {0, half}) {
          if (c.x + dx > linear_cells_ || c.y + dy > linear_cells_) continue;
          children.push_back({c.angle, c.x + dx, c.y + dy, 0.0});
        }
      }
      ScoreAndSort(depth - 1, &children);
      const Candidate found = Branch(children, depth - 1, best.score);
      if (found.score > best.score) best = found;
    }
    return best;
  }

 private:
  const PrecomputationStack& stack_;
  std::vector<std::vector<Eigen::Array2i>> scans_;
  int linear_cells_;
};

}  // namespace

std::optional<MatchResult> MatchBranchAndBound(const ProbabilityGrid& grid, const PrecomputationStack& stack,
                                               const PointCloud& points, const Rigid2& initial,
                                               const BranchAndBoundWindow& window, double min_score) {
  if (points.empty()) return std::nullopt;
  const double r = grid.resolution();
  const double angular_step = r / window.angular_step_range;
  const int num_angles = static_cast<int>(std::ceil(window.angular / angular_step));
  const int linear_cells = static_cast<int>(std::ceil(window.linear / r));
  const int depth = stack.depth();

  std::vector<std::vector<Eigen::Array2i>> scans;
  scans.reserve(static_cast<std::size_t>(2 * num_angles + 1));
  for (int a = -num_angles; a <= num_angles; ++a) {
    const Rigid2 pose(initial.x, initial.y, initial.theta + a * angular_step);
    std::vector<Eigen::Array2i> cells;
    cells.reserve(points.size());
    for (const Eigen::Vector2d& p : points) cells.push_back(grid.CellOf(pose * p));
    scans.push_back(std::move(cells));
  }
  Search search(stack, std::move(scans), linear_cells);

  std::vector<Candidate> top;
  const int step = 1 << depth;
  for (int a = 0; a <= 2 * num_angles; ++a) {
    for (int x = -linear_cells; x <= linear_cells; x += step) {
      for (int y = -linear_cells; y <= linear_cells; y += step) top.push_back({a, x, y, 0.0});
    }
  }
  search.ScoreAndSort(depth, &top);
  const Candidate best = search.Branch(top, depth, min_score);
  if (best.score <= min_score) return std::nullopt;
  MatchResult result;
  result.pose = Rigid2(initial.x + best.x * r, initial.y + best.y * r,
                       NormalizeAngle(initial.theta + (best.angle - num_angles) * angular_step));
  result.score = best.score;
  return result;
}

}  // namespace classmate::slam
