#include "engine/perception/mapped_structure.h"

namespace classmate::perception {

bool OnMappedStructure(const Obstacle& o, const OccupancyGrid& map,
                       const MappedStructureConfig& config) {
  const double step = map.limits.resolution;
  if (map.empty() || step <= 0.0) return false;
  const int r = config.tolerance_cells;
  int samples = 0, occupied = 0;
  for (double x = o.min.x(); x <= o.max.x() + 1e-9; x += step) {
    for (double y = o.min.y(); y <= o.max.y() + 1e-9; y += step) {
      const Eigen::Array2i c = map.limits.CellOf({x, y});
      bool hit = false;
      for (int dy = -r; dy <= r && !hit; ++dy)
        for (int dx = -r; dx <= r && !hit; ++dx)
          hit = map.at({c.x() + dx, c.y() + dy}) >= config.occupied;
      ++samples;
      occupied += hit;
    }
  }
  return samples > 0 && occupied >= config.fraction * samples;
}

}  // namespace classmate::perception
