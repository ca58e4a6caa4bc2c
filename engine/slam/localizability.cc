#include "engine/slam/localizability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>

namespace classmate::slam {
namespace {

// Neighbours looked at on either side of a point in the cloud's order.
constexpr int kHalfWindow = 4;
// A neighbourhood is line-like when its spread across the fitted line is
// below this share of the spread along it (range noise on a flat wall).
constexpr double kMaxLineFlatness = 0.05;
// The neighbourhood's radius is at least this share of the point's range.
constexpr double kRangeShare = 0.1;

}  // namespace

Localizability ScanLocalizability(const PointCloud& points, double radius, int min_normals) {
  Localizability out;
  const int n = static_cast<int>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    // Far surfaces are sampled sparsely (a beam's spacing grows with range):
    // the neighbourhood grows with the range, so a far end wall counts too.
    const double gate = std::max(radius, kRangeShare * points[i].norm());
    const double radius2 = gate * gate;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    int count = 0;
    const int lo = std::max(0, i - kHalfWindow), hi = std::min(n - 1, i + kHalfWindow);
    for (int j = lo; j <= hi; ++j) {
      if ((points[j] - points[i]).squaredNorm() > radius2) continue;
      mean += points[j];
      ++count;
    }
    if (count < 4) continue;
    mean /= count;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int j = lo; j <= hi; ++j) {
      if ((points[j] - points[i]).squaredNorm() > radius2) continue;
      const Eigen::Vector2d d = points[j] - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const double across = eig.eigenvalues()(0), along = eig.eigenvalues()(1);
    if (!(along > 0.0) || across > kMaxLineFlatness * along) continue;
    const Eigen::Vector2d normal = eig.eigenvectors().col(0);
    scatter += normal * normal.transpose();
    ++out.normals;
  }
  if (out.normals < min_normals) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  out.weak_axis = eig.eigenvectors().col(0).normalized();
  out.weak_share = eig.eigenvalues()(0) / std::max(1e-12, eig.eigenvalues().sum());
  return out;
}

Eigen::Vector2d DegenerateAxis(const PointCloud& points, double max_weak_share, double radius) {
  if (!(max_weak_share > 0.0)) return Eigen::Vector2d::Zero();
  return DegenerateAxis(ScanLocalizability(points, radius), max_weak_share);
}

Eigen::Vector2d DegenerateAxis(const Localizability& l, double max_weak_share) {
  return max_weak_share > 0.0 && l.weak_share < max_weak_share ? l.weak_axis : Eigen::Vector2d::Zero();
}

Rigid2 KeepPriorAlong(const Rigid2& matched, const Rigid2& prior,
                      const Eigen::Vector2d& weak_axis) {
  if (!(weak_axis.squaredNorm() > 0.0)) return matched;
  const Eigen::Vector2d axis = Eigen::Rotation2Dd(matched.theta) * weak_axis.normalized();
  const Eigen::Vector2d t =
      matched.translation() + axis * axis.dot(prior.translation() - matched.translation());
  return Rigid2(t.x(), t.y(), matched.theta);
}

}  // namespace classmate::slam
