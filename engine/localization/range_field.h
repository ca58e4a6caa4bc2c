#pragma once
// A saved map prepared for a particle filter: every cell's distance to the
// nearest occupied cell (a Euclidean distance transform). It answers the two
// questions the observation models ask of the map, fast:
//   - where does a beam from here first meet an obstacle (the beam model's
//     expected range z*), by sphere tracing: each step is as long as the
//     free distance around the point, then a bisection on the cell that is hit;
//   - how far is a point from the nearest obstacle (the likelihood field).
// Unknown cells do not stop a beam; leaving the map does (z_max).

#include <Eigen/Core>
#include <vector>

#include "engine/common/grid.h"

namespace classmate::localization {

class RangeField {
 public:
  /// Cells >= `occupied_threshold` percent are obstacles; <= `free_threshold` known free.
  explicit RangeField(const OccupancyGrid& map, int occupied_threshold = 65,
                      int free_threshold = 25);

  const MapLimits& limits() const { return limits_; }
  /// Metres from p to the nearest occupied cell's centre; `outside` off the map.
  float Distance(const Eigen::Vector2d& p, float outside) const {
    const Eigen::Array2i c = limits_.CellOf(p);
    return limits_.Contains(c) ? distance_[limits_.Index(c)] : outside;
  }
  bool Occupied(const Eigen::Array2i& c) const {
    return limits_.Contains(c) && distance_[limits_.Index(c)] == 0.0f;
  }
  /// Range along the unit direction `dir` from `origin` to the first occupied
  /// cell, or z_max when there is none within z_max (or the beam leaves the map).
  double ExpectedRange(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                       double z_max) const;
  /// Centres of the known-free cells at least `clearance` m from any obstacle.
  std::vector<Eigen::Vector2d> FreeCells(double clearance) const;
  bool KnownFree(const Eigen::Vector2d& p) const {
    const Eigen::Array2i c = limits_.CellOf(p);
    return limits_.Contains(c) && free_[limits_.Index(c)] != 0;
  }

 private:
  MapLimits limits_;
  std::vector<float> distance_;      ///< m, 0 in occupied cells
  std::vector<unsigned char> free_;  ///< known free
};

}  // namespace classmate::localization
