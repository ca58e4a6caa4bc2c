#include "engine/eval/map_score.h"

#include <stdexcept>
#include <vector>

namespace classmate::eval {
namespace {

using Mask = std::vector<std::uint8_t>;

template <typename Predicate>
Mask MaskOf(const OccupancyGrid& grid, Predicate is) {
  Mask m(grid.cells.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = is(grid.cells[i]) ? 1 : 0;
  return m;
}

// The cells within one cell of a masked cell (3 x 3 dilation).
Mask Near(const MapLimits& limits, const Mask& mask) {
  Mask near(mask.size(), 0);
  for (int r = 0; r < limits.height; ++r) {
    for (int c = 0; c < limits.width; ++c) {
      if (!mask[limits.Index({c, r})]) continue;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const Eigen::Array2i n(c + dc, r + dr);
          if (limits.Contains(n)) near[limits.Index(n)] = 1;
        }
      }
    }
  }
  return near;
}

double Ratio(int numerator, int denominator) {
  return denominator > 0 ? static_cast<double>(numerator) / denominator : 0.0;
}

}  // namespace

MapScore ScoreMap(const OccupancyGrid& map, const OccupancyGrid& reference) {
  const MapLimits& l = map.limits;
  const MapLimits& rl = reference.limits;
  if (l.width != rl.width || l.height != rl.height || l.resolution != rl.resolution || l.origin != rl.origin ||
      map.cells.size() != l.num_cells() || reference.cells.size() != rl.num_cells()) {
    throw std::invalid_argument("the map and its reference must share their cells");
  }
  const Mask map_occupied = MaskOf(map, IsOccupied);
  const Mask map_free = MaskOf(map, IsFree);
  const Mask ref_occupied = MaskOf(reference, IsOccupied);
  const Mask ref_free = MaskOf(reference, IsFree);
  const Mask near_ref_occupied = Near(l, ref_occupied);
  const Mask near_map_occupied = Near(l, map_occupied);
  const Mask near_map_free = Near(l, map_free);

  MapScore s;
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    if (map_occupied[i]) {
      ++s.map_occupied;
      s.map_occupied_near_reference += near_ref_occupied[i];
    }
    if (ref_occupied[i]) {
      ++s.reference_occupied;
      if (near_map_free[i]) {
        ++s.reference_observable;
        s.reference_observable_found += near_map_occupied[i];
      }
    }
    if (ref_free[i] && !near_ref_occupied[i] && (map_free[i] || map_occupied[i])) {
      ++s.reference_free;
      s.false_occupied += map_occupied[i];
    }
  }
  s.precision = Ratio(s.map_occupied_near_reference, s.map_occupied);
  s.recall = Ratio(s.reference_observable_found, s.reference_observable);
  s.f1 = s.precision + s.recall > 0.0 ? 2.0 * s.precision * s.recall / (s.precision + s.recall) : 0.0;
  s.false_occupied_fraction = Ratio(s.false_occupied, s.reference_free);
  return s;
}

}  // namespace classmate::eval
