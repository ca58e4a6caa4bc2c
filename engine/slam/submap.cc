#include "engine/slam/submap.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

PrecomputationStack::PrecomputationStack(const ProbabilityGrid& grid, int depth) {
  Level base;
  base.width = grid.width();
  base.height = grid.height();
  base.cells.resize(static_cast<std::size_t>(base.width) * static_cast<std::size_t>(base.height));
  for (int y = 0; y < base.height; ++y) {
    for (int x = 0; x < base.width; ++x) {
      base.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(base.width) + static_cast<std::size_t>(x)] =
          static_cast<std::uint8_t>(std::lround(255.0f * grid.Probability({x, y})));
    }
  }
  levels_.push_back(std::move(base));
  for (int d = 1; d <= depth; ++d) {
    // Level d covers 2^d cells: the maximum of four level d-1 windows.
    const Level& prev = levels_.back();
    const int half = 1 << (d - 1);
    Level next;
    next.offset = (1 << d) - 1;
    next.width = grid.width() + next.offset;
    next.height = grid.height() + next.offset;
    next.cells.assign(static_cast<std::size_t>(next.width) * static_cast<std::size_t>(next.height), 0);
    auto prev_at = [&prev](int x, int y) -> std::uint8_t {
      const int u = x + prev.offset, v = y + prev.offset;
      if (u < 0 || v < 0 || u >= prev.width || v >= prev.height) return 0;
      return prev.cells[static_cast<std::size_t>(v) * static_cast<std::size_t>(prev.width) + static_cast<std::size_t>(u)];
    };
    for (int v = 0; v < next.height; ++v) {
      const int y = v - next.offset;
      for (int u = 0; u < next.width; ++u) {
        const int x = u - next.offset;
        next.cells[static_cast<std::size_t>(v) * static_cast<std::size_t>(next.width) + static_cast<std::size_t>(u)] =
            std::max({prev_at(x, y), prev_at(x + half, y), prev_at(x, y + half), prev_at(x + half, y + half)});
      }
    }
    levels_.push_back(std::move(next));
  }
}

Submap::Submap(const Rigid2& local_from_submap, const std::vector<double>& resolutions, float hit_probability,
               float miss_probability)
    : local_from_submap_(local_from_submap), hit_probability_(hit_probability), miss_probability_(miss_probability) {
  for (double r : resolutions) grids_.emplace_back(r);
}

void Submap::Insert(const RangeData& range_data) {
  if (finished_) return;
  ++num_insertions_;
  const auto stamp = static_cast<std::uint32_t>(num_insertions_);
  Eigen::Vector2d lo = range_data.origin, hi = range_data.origin;
  for (const Eigen::Vector2d& p : range_data.returns) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (ProbabilityGrid& grid : grids_) {
    grid.GrowToInclude(lo, hi);
    // Hits first, so that a cell hit by one beam is not cleared by another.
    for (const Eigen::Vector2d& p : range_data.returns) grid.Update(grid.CellOf(p), hit_probability_, stamp);
    const MapLimits limits = grid.limits();
    for (const Eigen::Vector2d& p : range_data.returns) {
      TraverseRay(limits, range_data.origin, p,
                  [&](const Eigen::Array2i& cell) { grid.Update(cell, miss_probability_, stamp); });
    }
  }
}

std::shared_ptr<const Submap> Submap::Restore(const Rigid2& local_from_submap, ProbabilityGrid grid,
                                              int num_insertions) {
  auto submap = std::make_shared<Submap>(local_from_submap, std::vector<double>{grid.resolution()}, 0.55f, 0.49f);
  submap->grids_.front() = std::move(grid);
  submap->num_insertions_ = num_insertions;
  submap->Finish();
  return submap;
}

void Submap::Finish() {
  if (finished_) return;
  finished_ = true;
  grids_.erase(grids_.begin() + 1, grids_.end());
  grids_.front().FreezeUpdates();
}

}  // namespace classmate::slam
