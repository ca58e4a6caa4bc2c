#include "engine/io/map_writer.h"

#include <cstdio>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::io {

void WriteRosMap(const std::string& yaml_path, const OccupancyGrid& map, double occupied_thresh,
                 double free_thresh) {
  const MapLimits& limits = map.limits;
  if (map.empty() || map.cells.size() != limits.num_cells()) {
    throw std::runtime_error(yaml_path + ": empty or inconsistent map");
  }
  std::string stem = yaml_path;
  const std::size_t dot = stem.rfind('.');
  const std::size_t slash = stem.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  const std::string pgm_path = stem + ".pgm";
  const std::string pgm_name = slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);

  std::string pgm = "P5\n# classmate slam map\n" + std::to_string(limits.width) + " " +
                    std::to_string(limits.height) + "\n255\n";
  const std::size_t header = pgm.size();
  pgm.resize(header + map.cells.size());
  for (int row = 0; row < limits.height; ++row) {
    // PGM rows run top to bottom; the grid's row 0 is the bottom.
    const std::size_t src = static_cast<std::size_t>(limits.height - 1 - row) * static_cast<std::size_t>(limits.width);
    for (int col = 0; col < limits.width; ++col) {
      const int v = map.cells[src + static_cast<std::size_t>(col)];
      unsigned char pixel = 205;
      if (v >= 0) pixel = v >= occupied_thresh * 100 ? 0 : (v <= free_thresh * 100 ? 254 : 205);
      pgm[header + static_cast<std::size_t>(row) * static_cast<std::size_t>(limits.width) +
          static_cast<std::size_t>(col)] = static_cast<char>(pixel);
    }
  }
  WriteFileAtomically(pgm_path, pgm);

  char yaml[512];
  std::snprintf(yaml, sizeof(yaml),
                "image: %s\nmode: trinary\nresolution: %.4f\norigin: [%.4f, %.4f, 0.0]\nnegate: 0\n"
                "occupied_thresh: %.3f\nfree_thresh: %.3f\n",
                pgm_name.c_str(), limits.resolution, limits.origin.x(), limits.origin.y(), occupied_thresh, free_thresh);
  WriteFileAtomically(yaml_path, yaml);
}

}  // namespace classmate::io
