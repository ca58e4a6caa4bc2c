#pragma once
// Distance from each floor cell to the nearest obstacle, for collisions, the
// children's walking and the route driver. Obstacles are the static solids
// that overlap a height band (e.g. 0.04 m .. body height) and everything off
// the floor.

#include <Eigen/Core>
#include <vector>

#include "engine/world/world.h"

namespace classmate::sim {

class ClearanceMap {
 public:
  ClearanceMap(const world::World& world, double resolution, double z_min, double z_max);

  /// Metres from p to the nearest obstacle (0 inside one or off the map).
  double Clearance(const Eigen::Vector2d& p) const;
  /// True when a disc of `radius` can slide from a to b without touching anything.
  bool SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) const;

  double resolution() const { return resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  double at(int col, int row) const { return dist_[static_cast<std::size_t>(row) * width_ + col]; }
  Eigen::Vector2d CellCenter(int col, int row) const {
    return origin_ + resolution_ * Eigen::Vector2d(col + 0.5, row + 0.5);
  }
  bool CellOf(const Eigen::Vector2d& p, int* col, int* row) const;

 private:
  double resolution_;
  Eigen::Vector2d origin_;
  int width_ = 0, height_ = 0;
  std::vector<float> dist_;
};

}  // namespace classmate::sim
