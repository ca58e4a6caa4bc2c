#pragma once
// A local submap: multi-resolution probability grids built from a bounded
// number of consecutive scans (seed 001, Algorithm 1 steps 1-2: "calculate
// probability of an absorbed grid", "divide the grid map"). Grids are kept in
// the local SLAM frame; `local_from_submap` is the pose of the first scan.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/slam/probability_grid.h"

namespace classmate::slam {

using PointCloud = std::vector<Eigen::Vector2d>;

/// Returns in the local frame and the sensor origin they were measured from.
struct RangeData {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  PointCloud returns;
};

/// Max-pooled copies of a finished submap's finest grid for branch and bound:
/// level d at cell c holds the maximum of the fine grid over the 2^d x 2^d
/// cells starting at c (Hess et al. 2016, "precomputation grids").
class PrecomputationStack {
 public:
  PrecomputationStack(const ProbabilityGrid& grid, int depth);
  int depth() const { return static_cast<int>(levels_.size()) - 1; }
  /// Value in [0, 1] of level d at fine-grid cell (x, y); 0 outside.
  float Get(int d, int x, int y) const {
    const Level& l = levels_[static_cast<std::size_t>(d)];
    const int u = x + l.offset, v = y + l.offset;
    if (u < 0 || v < 0 || u >= l.width || v >= l.height) return 0.0f;
    return l.cells[static_cast<std::size_t>(v) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(u)] *
           (1.0f / 255.0f);
  }

 private:
  struct Level {
    int offset = 0, width = 0, height = 0;
    std::vector<std::uint8_t> cells;
  };
  std::vector<Level> levels_;
};

class Submap {
 public:
  /// `resolutions` finest first.
  Submap(const Rigid2& local_from_submap, const std::vector<double>& resolutions, float hit_probability,
         float miss_probability);

  const Rigid2& local_from_submap() const { return local_from_submap_; }
  int num_insertions() const { return num_insertions_; }
  bool finished() const { return finished_; }
  int num_levels() const { return static_cast<int>(grids_.size()); }
  const ProbabilityGrid& grid(int level = 0) const { return grids_[static_cast<std::size_t>(level)]; }
  const std::vector<ProbabilityGrid>& grids() const { return grids_; }  ///< finest first

  /// Ray-casts the range data into every level: the end cell is a hit, cells
  /// crossed on the way are misses.
  void Insert(const RangeData& range_data);

  /// Stops insertions and frees the coarse levels and the bookkeeping only
  /// insertion needs; the submap is immutable from then on.
  void Finish();

  /// A finished submap from a saved map: its finest grid and insertion count.
  static std::shared_ptr<const Submap> Restore(const Rigid2& local_from_submap, ProbabilityGrid grid,
                                               int num_insertions);

 private:
  Rigid2 local_from_submap_;
  std::vector<ProbabilityGrid> grids_;
  float hit_probability_;
  float miss_probability_;
  int num_insertions_ = 0;
  bool finished_ = false;
};

}  // namespace classmate::slam
