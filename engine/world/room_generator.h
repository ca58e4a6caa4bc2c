#pragma once
// Random classrooms for training and scoring a detector: a rectangular (or
// L-shaped) room with tables, chairs, shelves and cubbies against the walls,
// toys, mats and books on the floor, posters, children of different sizes
// and clothes, and random lighting. A room is written as world YAML
// (docs/worlds.md) and parsed by the world loader, so a generated room is
// exactly a world file: `classmate world generate` saves it for a look in
// the console. The same seed gives the same room on every machine (the
// generator draws from its own splitmix64, not from <random>'s
// implementation-defined distributions).

#include <cstdint>
#include <string>

#include "engine/world/world.h"

namespace classmate::world {

struct RoomOptions {
  double min_side = 5.0, max_side = 10.0;  ///< m, the room's sides
  int min_tables = 1, max_tables = 4;
  int min_chairs = 2, max_chairs = 10;
  int min_storage = 1, max_storage = 4;  ///< shelves and cubbies on the walls
  int min_toys = 3, max_toys = 12;
  int min_children = 2, max_children = 6;
};

/// The room of `seed` as world YAML.
std::string GenerateRoomYaml(std::uint64_t seed, const RoomOptions& options = {});

/// The room of `seed`, parsed (its source_path reads "generated:SEED").
World GenerateRoom(std::uint64_t seed, const RoomOptions& options = {});

}  // namespace classmate::world
