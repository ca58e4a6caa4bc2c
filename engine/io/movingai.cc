#include "engine/io/movingai.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace classmate::io {
namespace {

// std::getline without a trailing '\r' (files written on Windows).
bool GetLine(std::ifstream& in, std::string* text) {
  if (!std::getline(in, *text)) return false;
  if (!text->empty() && text->back() == '\r') text->pop_back();
  return true;
}

[[noreturn]] void Fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

// "key value" header line.
int HeaderValue(std::ifstream& in, const std::string& path, int* line, const std::string& key) {
  std::string text;
  if (!GetLine(in, &text)) Fail(path, *line + 1, "file ends before '" + key + "'");
  ++*line;
  std::istringstream fields(text);
  std::string got;
  int value = 0;
  std::string rest;
  if (!(fields >> got >> value) || got != key || (fields >> rest)) Fail(path, *line, "expected '" + key + " N'");
  return value;
}

}  // namespace

MovingAiMap ReadMovingAiMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  int line = 0;
  std::string text;
  if (!GetLine(in, &text)) Fail(path, 1, "empty file");
  ++line;
  if (text.rfind("type ", 0) != 0) Fail(path, line, "expected 'type octile'");
  MovingAiMap map;
  map.height = HeaderValue(in, path, &line, "height");
  map.width = HeaderValue(in, path, &line, "width");
  constexpr int kMaxSide = 1 << 15;
  if (map.width <= 0 || map.height <= 0 || map.width > kMaxSide || map.height > kMaxSide) {
    Fail(path, line, "map size " + std::to_string(map.width) + " x " + std::to_string(map.height) +
                         " outside 1.." + std::to_string(kMaxSide));
  }
  if (!GetLine(in, &text) || (++line, text != "map")) Fail(path, line, "expected 'map'");
  map.passable.assign(static_cast<std::size_t>(map.width) * map.height, 0);
  for (int y = 0; y < map.height; ++y) {
    if (!GetLine(in, &text)) Fail(path, line + 1, "file ends at row " + std::to_string(y) + " of " + std::to_string(map.height));
    ++line;
    if (static_cast<int>(text.size()) != map.width) {
      Fail(path, line, "row of " + std::to_string(text.size()) + " characters, expected " + std::to_string(map.width));
    }
    for (int x = 0; x < map.width; ++x) {
      const char c = text[static_cast<std::size_t>(x)];
      if (c == '.' || c == 'G' || c == 'S') {
        map.passable[static_cast<std::size_t>(y) * map.width + x] = 1;
      } else if (c != '@' && c != 'O' && c != 'T' && c != 'W') {
        Fail(path, line, std::string("unknown terrain '") + c + "' at column " + std::to_string(x));
      }
    }
  }
  return map;
}

std::vector<MovingAiQuery> ReadMovingAiScenarios(const std::string& path, const MovingAiMap* map) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string text;
  int line = 0;
  if (!GetLine(in, &text)) Fail(path, 1, "empty file");
  ++line;
  if (text != "version 1" && text != "version 1.0") Fail(path, line, "expected 'version 1'");
  std::vector<MovingAiQuery> queries;
  while (GetLine(in, &text)) {
    ++line;
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream fields(text);
    MovingAiQuery q;
    std::string rest;
    if (!(fields >> q.bucket >> q.map >> q.map_width >> q.map_height >> q.start_x >> q.start_y >> q.goal_x >> q.goal_y >>
          q.optimal_length) ||
        (fields >> rest)) {
      Fail(path, line, "expected 'bucket map width height start_x start_y goal_x goal_y optimal_length'");
    }
    if (!(q.optimal_length >= 0.0)) Fail(path, line, "negative optimal length");
    if (map != nullptr) {
      if (q.map_width != map->width || q.map_height != map->height) {
        Fail(path, line, "scenario for a " + std::to_string(q.map_width) + " x " + std::to_string(q.map_height) +
                             " map, the map is " + std::to_string(map->width) + " x " + std::to_string(map->height));
      }
      if (!map->Passable(q.start_x, q.start_y) || !map->Passable(q.goal_x, q.goal_y)) {
        Fail(path, line, "start or goal is not a passable cell of the map");
      }
    }
    queries.push_back(std::move(q));
  }
  return queries;
}

}  // namespace classmate::io
