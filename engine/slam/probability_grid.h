#pragma once
// A probability grid that grows to fit what is inserted, with bilinear
// interpolation of the map value and its gradient (seed 001, Algorithm 1
// step 6). Cell (i, j) covers [origin + i*r, origin + (i+1)*r) in x and the
// same in y; its value is sampled at the cell centre.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/common/grid.h"

namespace classmate::slam {

/// Value read for a cell that was never observed.
constexpr float kUnknownProbability = 0.1f;
constexpr float kMinProbability = 0.1f;
constexpr float kMaxProbability = 0.9f;

class ProbabilityGrid {
 public:
  explicit ProbabilityGrid(double resolution);

  double resolution() const { return resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Eigen::Vector2d origin() const { return origin_; }
  bool empty() const { return width_ == 0; }
  MapLimits limits() const { return MapLimits(resolution_, origin_, width_, height_); }

  /// Cell holding point p (may lie outside the grid).
  Eigen::Array2i CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d CenterOf(const Eigen::Array2i& cell) const;
  bool Contains(const Eigen::Array2i& cell) const {
    return cell.x() >= 0 && cell.y() >= 0 && cell.x() < width_ && cell.y() < height_;
  }

  /// Probability of a cell; kUnknownProbability outside or unobserved.
  float Probability(const Eigen::Array2i& cell) const {
    if (!Contains(cell)) return kUnknownProbability;
    const float p = cells_[Index(cell)];
    return p == 0.0f ? kUnknownProbability : p;
  }
  bool IsKnown(const Eigen::Array2i& cell) const { return Contains(cell) && cells_[Index(cell)] != 0.0f; }
  void SetProbability(const Eigen::Array2i& cell, float p);

  /// Enlarges the grid (keeping contents) so that [lo, hi] lies inside.
  void GrowToInclude(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  /// Bayesian odds update: odds(p) <- odds(p) * odds(hit_or_miss), clamped.
  /// Each cell is updated at most once per `update_stamp`.
  void Update(const Eigen::Array2i& cell, float observation_probability, std::uint32_t update_stamp);

  /// Bilinear interpolation of M at metric point p, and of its gradient
  /// (dM/dx, dM/dy) in 1/metre when `gradient` is not null (seed 001 step 6).
  double Interpolate(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const;

  /// Bicubic (Catmull-Rom) interpolation over the 4 x 4 closest cell centres,
  /// with its gradient: for smooth grids (BuildHitDensityGrid), whose peaks
  /// it places between cell centres where bilinear interpolation cannot.
  double InterpolateBicubic(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const;

  /// Drops bookkeeping needed only while inserting (call when a submap is finished).
  void FreezeUpdates();
  /// A copy without the insertion bookkeeping (a snapshot of an active submap).
  ProbabilityGrid CopyForReading() const;

  /// A frozen map as a grid to match against: occupancy percent v becomes
  /// probability v/100 clamped to [kMinProbability, kMaxProbability],
  /// unknown stays unknown.
  static ProbabilityGrid FromOccupancy(const OccupancyGrid& map);
  /// A grid with these limits and cells (row-major, 0 unknown).
  static ProbabilityGrid FromCells(const MapLimits& limits, std::vector<float> cells);
  /// Half the resolution: each cell the maximum of the 2 x 2 cells it covers
  /// (a thin wall stays a wall on the coarse level).
  ProbabilityGrid Coarsened() const;

  const std::vector<float>& cells() const { return cells_; }  ///< row-major, 0 = unknown

 private:
  std::size_t Index(const Eigen::Array2i& c) const {
    return static_cast<std::size_t>(c.y()) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c.x());
  }

  double resolution_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int width_ = 0;
  int height_ = 0;
  std::vector<float> cells_;
  std::vector<std::uint32_t> stamps_;
};

}  // namespace classmate::slam
