#pragma once
// Colours of the console's views, one place for the 2D map, the 3D scene and
// the screenshot tests.

#include <cstdint>
#include <vector>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"

namespace classmate::gui {

struct Colour {
  std::uint8_t r, g, b;
};

namespace palette {
constexpr Colour kUnknown{205, 205, 205};  ///< outside the floor (ROS map grey)
constexpr Colour kFree{250, 250, 246};     ///< free floor
constexpr Colour kWall{38, 42, 54};        ///< walls: occupied
constexpr Colour kGlass{70, 160, 220};     ///< glass panes
constexpr Colour kFurniture{150, 120, 95}; ///< tables, chairs, shelves, cubbies
constexpr Colour kLow{225, 170, 60};       ///< below the LiDAR plane: toys, mats, books
constexpr Colour kChild{235, 90, 70};
constexpr Colour kBackground3d{46, 52, 64};
}  // namespace palette

/// Colour of an object class in the top-down map.
Colour MapColour(world::ObjectClass cls);

/// RGB image of the floor plan, row 0 at the lowest y (as the plan's cells).
std::vector<std::uint8_t> RenderFloorPlanRgb(const world::World& world,
                                             const world::FloorPlan& plan);

}  // namespace classmate::gui
