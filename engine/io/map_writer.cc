#include "engine/io/map_writer.h"

#include <cstdio>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::io {

void WriteRosMap(const std::string& yaml_path, const OccupancyGrid& map, double occupied_thresh,
                 double free_thresh) {
  if (map.empty() || map.cells.size() != map.limits.num_cells()) {
    throw std::runtime_error(yaml_path + ": empty or inconsistent map");
  }
  std::vector<std::uint8_t> pixels(map.cells.size());
  for (std::size_t i = 0; i < map.cells.size(); ++i) {
    const int v = map.cells[i];
    pixels[i] = v < 0 ? 205 : (v >= occupied_thresh * 100 ? 0 : (v <= free_thresh * 100 ? 254 : 205));
  }
  WriteRosImageMap(yaml_path, map.limits, pixels, "trinary", occupied_thresh, free_thresh);
}

void WriteRosImageMap(const std::string& yaml_path, const MapLimits& limits, const std::vector<std::uint8_t>& pixels,
                      const std::string& mode, double occupied_thresh, double free_thresh) {
  if (limits.width <= 0 || limits.height <= 0 || pixels.size() != limits.num_cells()) {
    throw std::runtime_error(yaml_path + ": empty or inconsistent map");
  }
  std::string stem = yaml_path;
  const std::size_t dot = stem.rfind('.');
  const std::size_t slash = stem.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  const std::string pgm_path = stem + ".pgm";
  const std::string pgm_name = slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);

  std::string pgm = "P5\n# classmate map\n" + std::to_string(limits.width) + " " + std::to_string(limits.height) +
                    "\n255\n";
  const std::size_t header = pgm.size();
  pgm.resize(header + pixels.size());
  const auto width = static_cast<std::size_t>(limits.width);
  for (int row = 0; row < limits.height; ++row) {
    // PGM rows run top to bottom; the grid's row 0 is the bottom.
    const std::size_t src = static_cast<std::size_t>(limits.height - 1 - row) * width;
    for (std::size_t col = 0; col < width; ++col) {
      pgm[header + static_cast<std::size_t>(row) * width + col] = static_cast<char>(pixels[src + col]);
    }
  }
  WriteFileAtomically(pgm_path, pgm);

  char yaml[512];
  std::snprintf(yaml, sizeof(yaml),
                "image: %s\nmode: %s\nresolution: %.4f\norigin: [%.4f, %.4f, 0.0]\nnegate: 0\n"
                "occupied_thresh: %.3f\nfree_thresh: %.3f\n",
                pgm_name.c_str(), mode.c_str(), limits.resolution, limits.origin.x(), limits.origin.y(),
                occupied_thresh, free_thresh);
  WriteFileAtomically(yaml_path, yaml);
}

}  // namespace classmate::io
