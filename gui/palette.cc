#include "gui/palette.h"

namespace classmate::gui {

Colour MapColour(world::ObjectClass cls) {
  using world::ObjectClass;
  switch (cls) {
    case ObjectClass::kWall:
    case ObjectClass::kPoster: return palette::kWall;
    case ObjectClass::kGlass: return palette::kGlass;
    case ObjectClass::kToy:
    case ObjectClass::kMat:
    case ObjectClass::kBook: return palette::kLow;
    case ObjectClass::kChild: return palette::kChild;
    case ObjectClass::kNone:
    case ObjectClass::kFloor: return palette::kFree;
    default: return palette::kFurniture;
  }
}

std::vector<std::uint8_t> RenderFloorPlanRgb(const world::World& world,
                                             const world::FloorPlan& plan) {
  std::vector<std::uint8_t> rgb(plan.cells.size() * 3);
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    const int id = plan.cells[i];
    const Colour c = id == world::FloorPlan::kOutside ? palette::kUnknown
                     : id == world::FloorPlan::kFree  ? palette::kFree
                                                      : MapColour(world.objects[id].cls);
    rgb[3 * i] = c.r;
    rgb[3 * i + 1] = c.g;
    rgb[3 * i + 2] = c.b;
  }
  return rgb;
}

}  // namespace classmate::gui
