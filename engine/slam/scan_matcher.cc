#include "engine/slam/scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace classmate::slam {
namespace {

struct Normal {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double cost = 0.0;
};

// Cost, gradient and Gauss-Newton Hessian of
//   (1/N) sum_i [1 - M(S_i(eps))]^2 + wt^2 |t - t0|^2 + wr^2 (theta - theta0)^2.
Normal Linearize(const ProbabilityGrid& grid, const PointCloud& points, const Rigid2& pose,
                 const MatchOptions& o, bool need_derivatives) {
  Normal n;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double inv_n = 1.0 / static_cast<double>(std::max<std::size_t>(1, points.size()));
  Eigen::Vector2d grad;
  for (const Eigen::Vector2d& p : points) {
    // Equation (3): S_i(eps) = R(theta) p_i + t.
    const Eigen::Vector2d q(c * p.x() - s * p.y() + pose.x, s * p.x() + c * p.y() + pose.y);
    const double m = o.bicubic ? grid.InterpolateBicubic(q, need_derivatives ? &grad : nullptr)
                               : grid.Interpolate(q, need_derivatives ? &grad : nullptr);
    const double r = 1.0 - m;
    n.cost += r * r * inv_n;
    if (!need_derivatives) continue;
    // dr/deps = -grad M . dS/deps, dS/dtheta = (-s px - c py, c px - s py).
    const Eigen::Vector3d J(-grad.x(), -grad.y(),
                            -(grad.x() * (-s * p.x() - c * p.y()) + grad.y() * (c * p.x() - s * p.y())));
    n.H += inv_n * J * J.transpose();
    n.g += inv_n * r * J;
  }
  const double wt2 = o.translation_weight * o.translation_weight;
  const double wr2 = o.rotation_weight * o.rotation_weight;
  const double dx = pose.x - o.prior.x, dy = pose.y - o.prior.y;
  const double dth = NormalizeAngle(pose.theta - o.prior.theta);
  n.cost += wt2 * (dx * dx + dy * dy) + wr2 * dth * dth;
  n.H(0, 0) += wt2;
  n.H(1, 1) += wt2;
  n.H(2, 2) += wr2;
  n.g += Eigen::Vector3d(wt2 * dx, wt2 * dy, wr2 * dth);
  return n;
}

}  // namespace

double ScorePose(const ProbabilityGrid& grid, const PointCloud& points, const Rigid2& pose) {
  if (points.empty()) return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector2d& p : points) sum += grid.Interpolate(pose * p);
  return sum / static_cast<double>(points.size());
}

MatchResult MatchGaussNewton(const ProbabilityGrid& grid, const PointCloud& points, const Rigid2& initial,
                             const MatchOptions& options) {
  Rigid2 pose = initial;
  double lambda = 1e-3;
  Normal n = Linearize(grid, points, pose, options, true);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    // Levenberg-Marquardt damping of the Gauss-Newton step (seed 001 step 16:
    // eps <- eps + delta eps while the cost decreases).
    Eigen::Matrix3d A = n.H;
    A.diagonal() += lambda * (n.H.diagonal().array() + 1e-9).matrix();
    const Eigen::Vector3d delta = A.ldlt().solve(-n.g);
    if (!delta.allFinite()) break;
    const Rigid2 trial(pose.x + delta.x(), pose.y + delta.y(), NormalizeAngle(pose.theta + delta.z()));
    const Normal t = Linearize(grid, points, trial, options, true);
    if (t.cost < n.cost) {
      pose = trial;
      const bool converged = delta.head<2>().norm() < 1e-4 && std::abs(delta.z()) < 1e-4;
      n = t;
      lambda = std::max(1e-6, lambda * 0.3);
      if (converged) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e4) break;
    }
  }
  return {pose, ScorePose(grid, points, pose)};
}

MatchResult MatchMultiResolution(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                                 const Rigid2& initial, const MatchOptions& options) {
  MatchResult result{initial, 0.0};
  for (auto level = levels.rbegin(); level != levels.rend(); ++level) {
    result = MatchGaussNewton(*level, points, result.pose, options);
  }
  return result;
}

MatchResult MatchMultiResolution(const Submap& submap, const PointCloud& points, const Rigid2& initial,
                                 const MatchOptions& options) {
  return MatchMultiResolution(submap.grids(), points, initial, options);
}

MatchResult CorrelativeSearch(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                              const Rigid2& center, const SearchWindow& window) {
  const ProbabilityGrid& coarse = levels.back();
  const ProbabilityGrid& fine = levels.front();
  struct Candidate {
    double score;
    double theta;
    Eigen::Vector2d t;
  };
  std::vector<Candidate> best;
  const int num_angles = static_cast<int>(std::ceil(window.angular / window.angular_step));
  const double step = coarse.resolution();
  const int num_linear = static_cast<int>(std::ceil(window.linear / step));
  std::vector<Eigen::Array2i> cells(points.size());
  const double inv_n = 1.0 / static_cast<double>(std::max<std::size_t>(1, points.size()));
  for (int a = -num_angles; a <= num_angles; ++a) {
    const double theta = center.theta + a * window.angular_step;
    const Rigid2 rotation(center.x, center.y, theta);
    for (std::size_t i = 0; i < points.size(); ++i) cells[i] = coarse.CellOf(rotation * points[i]);
    for (int ix = -num_linear; ix <= num_linear; ++ix) {
      for (int iy = -num_linear; iy <= num_linear; ++iy) {
        double score = 0.0;
        for (const Eigen::Array2i& c : cells) score += coarse.Probability(c + Eigen::Array2i(ix, iy));
        score *= inv_n * std::exp(-window.translation_cost_weight * step * step * (ix * ix + iy * iy) -
                                  window.rotation_cost_weight * (theta - center.theta) * (theta - center.theta));
        best.push_back({score, theta, Eigen::Vector2d(center.x + ix * step, center.y + iy * step)});
      }
    }
  }
  // Refine the best coarse candidates on the finest grid, +- one coarse cell.
  const std::size_t keep = std::min<std::size_t>(best.size(), 8);
  std::partial_sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(keep), best.end(),
                    [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  MatchResult result{center, -1.0};
  const double fine_step = fine.resolution();
  const int n_fine = static_cast<int>(std::round(step / fine_step));
  for (std::size_t k = 0; k < keep; ++k) {
    for (int da = -1; da <= 1; ++da) {
      const double theta = best[k].theta + 0.5 * da * window.angular_step;
      const Rigid2 rotation(best[k].t.x(), best[k].t.y(), theta);
      for (std::size_t i = 0; i < points.size(); ++i) cells[i] = fine.CellOf(rotation * points[i]);
      for (int ix = -n_fine; ix <= n_fine; ++ix) {
        for (int iy = -n_fine; iy <= n_fine; ++iy) {
          double score = 0.0;
          for (const Eigen::Array2i& c : cells) score += fine.Probability(c + Eigen::Array2i(ix, iy));
          const Eigen::Vector2d t(best[k].t.x() + ix * fine_step, best[k].t.y() + iy * fine_step);
          const double dth = theta - center.theta;
          score *= inv_n * std::exp(-window.translation_cost_weight * (t - center.translation()).squaredNorm() -
                                    window.rotation_cost_weight * dth * dth);
          if (score > result.score) {
            result.score = score;
            result.pose = Rigid2(t.x(), t.y(), theta);
          }
        }
      }
    }
  }
  return result;
}

MatchResult MatchWithRecovery(const Submap& submap, const PointCloud& points, const std::vector<Rigid2>& seeds,
                              const MatchOptions& options, const SearchWindow& window, double min_score,
                              bool force_search, bool* searched, const PointCloud* search_points) {
  return MatchWithRecovery(submap.grids(), points, seeds, options, window, min_score, force_search, searched,
                           search_points);
}

MatchResult MatchWithRecovery(const std::vector<ProbabilityGrid>& levels, const PointCloud& points,
                              const std::vector<Rigid2>& seeds, const MatchOptions& options,
                              const SearchWindow& window, double min_score, bool force_search, bool* searched,
                              const PointCloud* search_points) {
  MatchOptions o = options;
  o.prior = seeds.front();
  MatchResult result = MatchMultiResolution(levels, points, seeds.front(), o);
  const bool search = result.score < min_score || force_search;
  if (searched != nullptr) *searched = search;
  if (!search) return result;
  for (const Rigid2& seed : seeds) {
    o.prior = seed;
    const MatchResult coarse =
        CorrelativeSearch(levels, search_points != nullptr ? *search_points : points, seed, window);
    const MatchResult refined = MatchMultiResolution(levels, points, coarse.pose, o);
    if (refined.score > result.score) result = refined;
  }
  return result;
}

}  // namespace classmate::slam
