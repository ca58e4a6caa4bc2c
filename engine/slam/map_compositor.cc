#include "engine/slam/map_compositor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace classmate::slam {

OccupancyGrid ComposeSubmaps(const std::vector<SubmapSlice>& submaps, double resolution) {
  OccupancyGrid out;
  out.limits.resolution = resolution;
  Eigen::AlignedBox2d box;
  for (const SubmapSlice& s : submaps) {
    if (!s.grid || s.grid->empty()) continue;
    const MapLimits g = s.grid->limits();
    for (const Eigen::Vector2d& corner : {g.origin, Eigen::Vector2d(g.max().x(), g.origin.y()), g.max(),
                                          Eigen::Vector2d(g.origin.x(), g.max().y())}) {
      box.extend(s.map_from_grid * corner);
    }
  }
  if (box.isEmpty()) return out;
  MapLimits& limits = out.limits;
  limits.origin = Eigen::Vector2d(std::floor(box.min().x() / resolution), std::floor(box.min().y() / resolution)) *
                  resolution;
  limits.width = static_cast<int>(std::ceil((box.max().x() - limits.origin.x()) / resolution));
  limits.height = static_cast<int>(std::ceil((box.max().y() - limits.origin.y()) / resolution));
  std::vector<float> log_odds(limits.num_cells(), 0.0f);
  std::vector<std::uint8_t> seen(limits.num_cells(), 0);

  for (const SubmapSlice& s : submaps) {
    if (!s.grid || s.grid->empty()) continue;
    const ProbabilityGrid& grid = *s.grid;
    const MapLimits g = grid.limits();
    Eigen::AlignedBox2d footprint;
    for (const Eigen::Vector2d& corner : {g.origin, Eigen::Vector2d(g.max().x(), g.origin.y()), g.max(),
                                          Eigen::Vector2d(g.origin.x(), g.max().y())}) {
      footprint.extend(s.map_from_grid * corner);
    }
    const Eigen::Array2i lo = limits.CellOf(footprint.min()).max(Eigen::Array2i(0, 0));
    const Eigen::Array2i hi = limits.CellOf(footprint.max()).min(Eigen::Array2i(limits.width - 1, limits.height - 1));
    // Walk the map cells under the submap in its grid frame: the centre of
    // map cell (x, y) is grid_from_map * centre, linear in x and y.
    const Rigid2 grid_from_map = s.map_from_grid.inverse();
    const double c = std::cos(grid_from_map.theta), sn = std::sin(grid_from_map.theta);
    const Eigen::Vector2d step_x(c * resolution, sn * resolution);  // one map cell along x, in the grid frame
    const std::vector<float>& cells = grid.cells();
    for (int y = lo.y(); y <= hi.y(); ++y) {
      Eigen::Vector2d p = grid_from_map * limits.CenterOf({lo.x(), y});
      for (int x = lo.x(); x <= hi.x(); ++x, p += step_x) {
        const Eigen::Array2i cell = g.CellOf(p);
        if (!g.Contains(cell)) continue;
        const float prob = cells[g.Index(cell)];
        if (prob == 0.0f) continue;  // unknown in this submap
        const std::size_t i = limits.Index({x, y});
        log_odds[i] += std::log(prob / (1.0f - prob));
        seen[i] = 1;
      }
    }
  }
  out.cells.assign(limits.num_cells(), OccupancyGrid::kUnknown);
  for (std::size_t i = 0; i < out.cells.size(); ++i) {
    if (!seen[i]) continue;
    const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds[i])));
    out.cells[i] = static_cast<std::int8_t>(std::lround(100.0 * p));
  }
  return out;
}

OccupancyGrid ComposeArchive(const MapArchive& archive, double resolution) {
  std::vector<SubmapSlice> slices;
  for (const ArchivedSubmap& a : archive.submaps) {
    if (a.cells.size() != a.limits.num_cells()) continue;
    slices.push_back({a.id, a.num_insertions, true, a.map_from_submap * a.local_from_submap.inverse(),
                      std::make_shared<const ProbabilityGrid>(ProbabilityGrid::FromCells(a.limits, a.cells))});
  }
  return ComposeSubmaps(slices, resolution);
}

}  // namespace classmate::slam
