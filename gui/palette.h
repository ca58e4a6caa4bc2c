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
// The SLAM map uses the floor plan's colours: unknown, free, occupied (= wall).
constexpr Colour kOccupied = kWall;
constexpr Colour kRobot{26, 140, 64};
constexpr Colour kPath{140, 60, 200};       ///< the planned path and the goal
constexpr Colour kTrajectory{40, 110, 210};
constexpr Colour kScan{217, 26, 26};
constexpr Colour kCameraObstacle{240, 140, 20};  ///< what the camera sees and the laser does not
constexpr Colour kPlace{89, 64, 166};
constexpr Colour kNoGo{205, 35, 35};        ///< no-go zones and virtual walls
constexpr Colour kSlowZone{230, 150, 20};   ///< speed-limit zones
constexpr Colour kDraft{20, 20, 20};        ///< a zone or wall being drawn
constexpr Colour kDetectedPerson{255, 40, 190};    ///< a child perception recognised (magenta: not the scan's red)
constexpr Colour kDetectedUnknown{170, 170, 180};  ///< an obstacle perception tracks but did not recognise
/// Opacity of the ground-truth overlay's objects over a SLAM map (0..255).
constexpr std::uint8_t kOverlayAlpha = 150;
}  // namespace palette

/// Colour of an occupancy cell (percent, -1 unknown): free up to 19 %, occupied
/// from 65 % (map_server's thresholds, as the saved map), and in between
/// blended from free through the unknown grey (50 %) to occupied.
Colour OccupancyColour(std::int8_t percent);

/// Colour of an object class in the top-down map.
Colour MapColour(world::ObjectClass cls);

/// RGBA image of the floor plan, row 0 at the lowest y (as the plan's cells).
/// Outside the floor is clear. Opaque, it is the world as a map; translucent
/// (an overlay on a SLAM map), the free floor is clear too and objects are
/// drawn at palette::kOverlayAlpha.
std::vector<std::uint8_t> RenderFloorPlanRgba(const world::World& world, const world::FloorPlan& plan,
                                              bool translucent);

}  // namespace classmate::gui
