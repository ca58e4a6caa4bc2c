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

#include <algorithm>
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
  /// The same with the layers given cell by cell: `cell(i, &base, &source)`
  /// for every cell index in order. Each cell is compared with the last
  /// call's as it comes, so composing the layers, finding what changed and
  /// keeping it for the next call is one pass over the map (a maze's 380 000
  /// cells took three, and two copies).
  template <typename CellFn>
  const Costmap& InflateCells(const MapLimits& limits, CellFn&& cell);
  /// The next Inflate() inflates the whole map.
  void Invalidate() { valid_ = false; }
  /// Cells the last Inflate() recomputed (0: nothing had changed).
  std::size_t last_recomputed() const { return last_recomputed_; }

 private:
  void Recompute(int x0, int y0, int x1, int y1, int margin);
  static bool SameLimits(const MapLimits& a, const MapLimits& b) {
    return a.resolution == b.resolution && a.origin == b.origin && a.width == b.width &&
           a.height == b.height;
  }
  /// base_ and source_ hold new limits' layers: inflate them whole.
  const Costmap& Restart(const MapLimits& limits);
  /// Inflates again around the box of changed cells (x1 < 0: none changed).
  const Costmap& Refresh(int x0, int y0, int x1, int y1);

  InflationParams p_;
  bool valid_ = false;
  MapLimits limits_;
  std::vector<std::uint8_t> base_, source_;
  Costmap out_;
  std::size_t last_recomputed_ = 0;
};

template <typename CellFn>
const Costmap& Inflation::InflateCells(const MapLimits& limits, CellFn&& cell) {
  const std::size_t n = limits.num_cells();
  if (!valid_ || !SameLimits(limits, limits_)) {
    base_.resize(n);
    source_.resize(n);
    for (std::size_t i = 0; i < n; ++i) cell(i, &base_[i], &source_[i]);
    return Restart(limits);
  }
  const int w = limits.width, h = limits.height;
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  std::size_t i = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x, ++i) {
      std::uint8_t b = 0, s = 0;
      cell(i, &b, &s);
      if (b == base_[i] && s == source_[i]) continue;
      base_[i] = b;
      source_[i] = s;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  return Refresh(x0, y0, x1, y1);
}

}  // namespace classmate::nav
