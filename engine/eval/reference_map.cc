#include "engine/eval/reference_map.h"

#include "engine/world/floor_plan.h"

namespace classmate::eval {

OccupancyGrid ReferenceMap(const world::World& world, const MapLimits& limits, const Rigid2& world_from_map,
                           double laser_height) {
  const world::FloorPlan plan = world::RasterizeFloorPlan(
      world, limits, world_from_map, laser_height - kLaserBandHalfHeight, laser_height + kLaserBandHalfHeight);
  OccupancyGrid reference;
  reference.limits = limits;
  reference.cells.resize(plan.cells.size());
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    const int id = plan.cells[i];
    reference.cells[i] = id == world::FloorPlan::kOutside ? OccupancyGrid::kUnknown
                         : id == world::FloorPlan::kFree  ? std::int8_t{0}
                                                          : std::int8_t{100};
  }
  return reference;
}

}  // namespace classmate::eval
