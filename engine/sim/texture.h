#pragma once
// Procedural textures: posters with blocks, frames and dots in saturated
// colours (corners for ORB), and a tiled floor. Deterministic functions of
// the pattern seed and the position on the face, in metres.

#include <cstdint>

#include "engine/world/world.h"

namespace classmate::sim {

/// Colour of a poster with pattern `seed` at (s, t) metres from its corner.
world::Rgb PosterColor(std::uint32_t seed, float s, float t);

inline std::uint32_t Hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

/// Colour of the floor at map point (x, y) for a base colour: 0.4 m tiles
/// in a checker of two tones, each tile slightly tinted. Inline: it runs for
/// half the pixels of every frame.
inline world::Rgb FloorColor(world::Rgb base, float x, float y) {
  // Truncation of a shifted value is floor() for |x| < 4000 m, without libm.
  const auto i = static_cast<std::uint32_t>(static_cast<std::int32_t>(x * 2.5f + 10000.0f));
  const auto j = static_cast<std::uint32_t>(static_cast<std::int32_t>(y * 2.5f + 10000.0f));
  const std::uint32_t h = Hash3(7u, i, j);
  const int shift = (((i + j) & 1u) ? 28 : -18) + static_cast<int>(h % 21) - 10;
  auto clamp = [](int c) { return static_cast<std::uint8_t>(c < 0 ? 0 : c > 255 ? 255 : c); };
  return {clamp(base.r + shift), clamp(base.g + shift), clamp(base.b + shift)};
}

}  // namespace classmate::sim
