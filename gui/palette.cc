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
  // map_server's thresholds: free up to 19.6 %, occupied from 65 %; in
  // between the evidence is weak (a cell seen once or twice), so the colour
  // moves from free through the unknown grey (at 50 %) to occupied.
  constexpr int kFreeMax = 19, kEven = 50, kOccupiedMin = 65;
  if (percent < 0) return palette::kUnknown;
  if (percent <= kFreeMax) return palette::kFree;
  if (percent >= kOccupiedMin) return palette::kOccupied;
  auto mix = [](const Colour& a, const Colour& b, int t) {  // t in 0..256
    auto m = [t](std::uint8_t x, std::uint8_t y) { return static_cast<std::uint8_t>((x * (256 - t) + y * t) / 256); };
    return Colour{m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
  };
  if (percent <= kEven) return mix(palette::kFree, palette::kUnknown, (percent - kFreeMax) * 256 / (kEven - kFreeMax));
  return mix(palette::kUnknown, palette::kOccupied, (percent - kEven) * 256 / (kOccupiedMin - kEven));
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
