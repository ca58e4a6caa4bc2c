#pragma once
// Procedural textures: posters with blocks, frames and dots in saturated
// colours (corners for ORB), and a tiled floor. Deterministic functions of
// the pattern seed and the position on the face, in metres.

#include <cstdint>

#include "engine/world/world.h"

namespace classmate::sim {

/// Colour of a poster with pattern `seed` at (s, t) metres from its corner.
world::Rgb PosterColor(std::uint32_t seed, float s, float t);
/// Colour of the floor at map point (x, y) for a base colour.
world::Rgb FloorColor(world::Rgb base, float x, float y);

inline std::uint32_t Hash3(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::uint32_t h = a * 0x9E3779B1u ^ (b + 0x7F4A7C15u) * 0x85EBCA77u ^ (c + 0x165667B1u) * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

}  // namespace classmate::sim
