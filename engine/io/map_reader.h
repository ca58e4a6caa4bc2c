#pragma once
// Reads occupancy maps in ROS map_server format — the YAML + PGM pair that
// WriteRosMap (map_writer.h), map_saver and slam_toolbox write — into the one
// grid type, OccupancyGrid. Values follow ROS 1 map_server's image_loader:
// with p the pixel scaled to 0..255 (p = 255 - p if negate) and
// occ = (255 - p) / 255,
//   trinary: occ > occupied_thresh -> 100, occ < free_thresh -> 0, else -1;
//   scale:   as trinary, but between the thresholds 1 + 98 (occ - free_thresh)
//            / (occupied_thresh - free_thresh), truncated;
//   raw:     p itself when 0..100, else -1.

#include <stdexcept>
#include <string>

#include "engine/common/grid.h"

namespace classmate::io {

/// A map that cannot be used; what() names the file (the YAML, or the image
/// it names) and what is wrong.
class MapFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads `yaml_path` and the PGM (P5 or P2) its `image` key names, relative
/// to the YAML's folder unless absolute. Required keys, as map_server
/// requires them: image, resolution, origin [x, y, yaw], negate,
/// occupied_thresh, free_thresh; `mode` (trinary, scale, raw) defaults to
/// trinary. A rotated origin (yaw != 0) is rejected: MapLimits are
/// axis-aligned.
/// @throws MapFormatError
OccupancyGrid ReadRosMap(const std::string& yaml_path);

}  // namespace classmate::io
