#pragma once
// The layered costmap's inflation, recomputed only where it can have
// changed. The distance transform of a whole map is what a control cycle
// spent most of its time on (a 644×589 classroom map: 3–4 ms of a 4 ms
// costmap update, while a child walking by changes a few hundred cells).
//
// Between two updates, the cells whose composed value or source flag
// changed span a box B. A cell farther than the inflation radius from B
// keeps its cost: its nearest source within the radius is not in B, and no
// cell of B can come within the radius. Inside B grown by the radius R, a
// cell's distance, where it matters (up to R), comes from a source within R
// of it: the transform of B grown by 2R gives it exactly. So the result is
// the same, cell for cell, as inflating the whole map again
// (`Inflation.UpdatesInAWindowAsAWholeMapWould`); a change that spans most
// of the map (a new SLAM map) is inflated whole.

#include <cstdint>
#include <vector>

#include "engine/common/grid.h"
#include "engine/nav/costmap.h"

namespace classmate::nav {

struct InflationParams {
  double inscribed_radius = 0.0;     ///< m: kInscribedObstacle within
  double inflation_radius = 0.6;     ///< m: the cost reaches 0 here
  double cost_scaling_factor = 6.0;  ///< 1/m
};

class Inflation {
 public:
  explicit Inflation(InflationParams params = {}) : p_(params) {}

  /// The inflated costmap of `base` (kLethalObstacle, kFreeSpace or
  /// kNoInformation per cell; unknown stays unknown) with the cells where
  /// `source` is 1 as the obstacles distances are measured to. Recomputes
  /// only around what changed since the last call on the same limits.
  const Costmap& Inflate(const MapLimits& limits, const std::vector<std::uint8_t>& base,
                         const std::vector<std::uint8_t>& source);
  /// The next Inflate() inflates the whole map.
  void Invalidate() { valid_ = false; }
  /// Cells the last Inflate() recomputed (0: nothing had changed).
  std::size_t last_recomputed() const { return last_recomputed_; }

 private:
  void Recompute(int x0, int y0, int x1, int y1, int margin);

  InflationParams p_;
  bool valid_ = false;
  MapLimits limits_;
  std::vector<std::uint8_t> base_, source_;
  Costmap out_;
  std::size_t last_recomputed_ = 0;
};

}  // namespace classmate::nav
