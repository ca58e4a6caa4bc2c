#include "engine/sim/texture.h"

#include <cmath>

namespace classmate::sim {
namespace {

const world::Rgb kPalette[] = {
    {230, 40, 40},  {250, 200, 30}, {40, 120, 220}, {40, 170, 70}, {250, 130, 20},
    {150, 60, 190}, {20, 20, 20},   {250, 250, 250}, {240, 110, 170}, {30, 190, 200},
};
constexpr std::uint32_t kColours = sizeof(kPalette) / sizeof(kPalette[0]);

std::uint32_t Cell(float v, float size) {
  return static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(v / size)) + 100000);
}

}  // namespace

world::Rgb PosterColor(std::uint32_t seed, float s, float t) {
  // A white margin, then a grid of blocks; each block holds an inner square or
  // a dot of another colour, so corners and blobs appear at two scales.
  const float margin = 0.04f;
  if (s < margin || t < margin) return {245, 245, 240};
  const float cell = 0.10f + 0.04f * static_cast<float>(seed % 3);
  const float u = s - margin, v = t - margin;
  const std::uint32_t ci = Cell(u, cell), cj = Cell(v, cell);
  const std::uint32_t h = Hash3(seed, ci, cj);
  const world::Rgb outer = kPalette[h % kColours];
  const float fu = u / cell - std::floor(u / cell), fv = v / cell - std::floor(v / cell);
  // A thin dark frame line around every block.
  if (fu < 0.06f || fv < 0.06f) return {35, 35, 40};
  const world::Rgb inner = kPalette[(h >> 8) % kColours];
  switch ((h >> 16) % 4) {
    case 0:  // inner square
      if (fu > 0.3f && fu < 0.75f && fv > 0.3f && fv < 0.75f) return inner;
      break;
    case 1: {  // dot
      const float du = fu - 0.55f, dv = fv - 0.55f;
      if (du * du + dv * dv < 0.06f) return inner;
      break;
    }
    case 2:  // half split
      if (fu > 0.55f) return inner;
      break;
    default:  // corner square
      if (fu < 0.5f && fv < 0.5f) return inner;
      break;
  }
  return outer;
}

}  // namespace classmate::sim
