#pragma once
// Nathan Sturtevant's Moving AI grid benchmark (../shared/data/README.md):
// `.map` files ("type octile", "height H", "width W", "map", then H rows of
// W characters; `.` `G` `S` passable, `@` `O` `T` `W` blocked) and `.scen`
// files ("version 1", then "bucket map width height start_x start_y goal_x
// goal_y optimal_length", tab separated). Coordinates are the file's: x is
// the column, y the row counted from the top. Readers throw
// std::runtime_error naming the file and line.

#include <cstdint>
#include <string>
#include <vector>

namespace classmate::io {

struct MovingAiMap {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> passable;  ///< row-major, row y = 0 first (the file's first row)
  bool Passable(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && passable[static_cast<std::size_t>(y) * width + x] != 0;
  }
};

struct MovingAiQuery {
  int bucket = 0;
  std::string map;  ///< the map name the scenario file gives
  int map_width = 0;
  int map_height = 0;
  int start_x = 0, start_y = 0;
  int goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;
};

MovingAiMap ReadMovingAiMap(const std::string& path);
/// `map`, when given, must have the size every query states.
std::vector<MovingAiQuery> ReadMovingAiScenarios(const std::string& path, const MovingAiMap* map = nullptr);

}  // namespace classmate::io
