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

Colour OccupancyColour(std::int8_t percent) {
  constexpr int kFreeMax = 49, kOccupiedMin = 65;
  if (percent < 0) return palette::kUnknown;
  if (percent <= kFreeMax) return palette::kFree;
  if (percent >= kOccupiedMin) return palette::kOccupied;
  const int t = (percent - kFreeMax) * 256 / (kOccupiedMin - kFreeMax);  // 0..256
  auto mix = [t](std::uint8_t free, std::uint8_t occupied) {
    return static_cast<std::uint8_t>((free * (256 - t) + occupied * t) / 256);
  };
  const Colour f = palette::kFree, o = palette::kOccupied;
  return {mix(f.r, o.r), mix(f.g, o.g), mix(f.b, o.b)};
}

std::vector<std::uint8_t> RenderFloorPlanRgba(const world::World& world, const world::FloorPlan& plan,
                                              bool translucent) {
  std::vector<std::uint8_t> rgba(plan.cells.size() * 4);
  for (std::size_t i = 0; i < plan.cells.size(); ++i) {
    const int id = plan.cells[i];
    const bool outside = id == world::FloorPlan::kOutside, free = id == world::FloorPlan::kFree;
    const Colour c = outside ? palette::kUnknown : free ? palette::kFree : MapColour(world.objects[id].cls);
    rgba[4 * i] = c.r;
    rgba[4 * i + 1] = c.g;
    rgba[4 * i + 2] = c.b;
    rgba[4 * i + 3] = outside ? 0 : !translucent ? 255 : free ? 0 : palette::kOverlayAlpha;
  }
  return rgba;
}

}  // namespace classmate::gui
