#include "engine/slam/submap_trimmer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/common/grid.h"

namespace classmate::slam {

std::vector<int> RedundantSubmaps(std::vector<TrimCandidate> submaps, int fresh_count, double min_fresh_area,
                                  double cell_size, double min_evidence) {
  std::vector<int> redundant;
  if (submaps.empty() || fresh_count <= 0) return redundant;
  std::sort(submaps.begin(), submaps.end(), [](const TrimCandidate& a, const TrimCandidate& b) { return a.id > b.id; });
  // The raster spans every submap.
  Eigen::AlignedBox2d box;
  for (const TrimCandidate& s : submaps) {
    const MapLimits g = s.grid->limits();
    for (const Eigen::Vector2d& c : {g.origin, Eigen::Vector2d(g.max().x(), g.origin.y()), g.max(),
                                     Eigen::Vector2d(g.origin.x(), g.max().y())}) {
      box.extend(s.map_from_grid * c);
    }
  }
  const MapLimits raster(cell_size, box.min(),
                         static_cast<int>(std::ceil(box.sizes().x() / cell_size)) + 1,
                         static_cast<int>(std::ceil(box.sizes().y() / cell_size)) + 1);
  // Only kept submaps cover: a redundant one must not shadow older ones too.
  std::vector<std::uint16_t> coverage(raster.num_cells(), 0);
  std::vector<int> seen_by(raster.num_cells(), -1);  // last submap that sampled a raster cell
  std::vector<std::size_t> cells;
  const double area = cell_size * cell_size;
  for (const TrimCandidate& s : submaps) {
    const ProbabilityGrid& g = *s.grid;
    // Sample the submap about once per raster cell.
    const int stride = std::max(1, static_cast<int>(std::lround(cell_size / g.resolution())));
    cells.clear();
    for (int y = 0; y < g.height(); y += stride) {
      for (int x = 0; x < g.width(); x += stride) {
        if (!g.IsKnown({x, y}) || std::abs(g.Probability({x, y}) - 0.5f) < min_evidence) continue;
        const Eigen::Array2i c = raster.CellOf(s.map_from_grid * g.CenterOf({x, y}));
        if (!raster.Contains(c)) continue;
        const std::size_t i = raster.Index(c);
        if (seen_by[i] == s.id) continue;
        seen_by[i] = s.id;
        cells.push_back(i);
      }
    }
    double fresh = 0.0;
    for (std::size_t i : cells) fresh += coverage[i] < fresh_count ? area : 0.0;
    if (fresh < min_fresh_area) {
      redundant.push_back(s.id);
      continue;
    }
    for (std::size_t i : cells) coverage[i] = static_cast<std::uint16_t>(std::min(65535, coverage[i] + 1));
  }
  return redundant;
}

}  // namespace classmate::slam
