#pragma once
// Occupancy maps in ROS map_server format: an 8-bit PGM and a YAML file with
// image, resolution, origin, negate, occupied_thresh and free_thresh — the
// format Nav2's map_server and slam_toolbox load.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/grid.h"

namespace classmate::io {

/// Writes `<stem>.pgm` beside `yaml_path` and the YAML that names it, each
/// atomically. Free cells are 254, occupied 0, unknown 205 (map_saver's
/// trinary convention). Throws std::runtime_error.
void WriteRosMap(const std::string& yaml_path, const OccupancyGrid& map, double occupied_thresh = 0.65,
                 double free_thresh = 0.196);

/// The same file pair from raw pixels (one per cell, row 0 = the grid's
/// lowest row; 0 black .. 255 white) and a map_server `mode` ("trinary",
/// "scale" or "raw"): what Nav2's costmap filter masks are (nav/filter_masks.h).
void WriteRosImageMap(const std::string& yaml_path, const MapLimits& limits, const std::vector<std::uint8_t>& pixels,
                      const std::string& mode, double occupied_thresh, double free_thresh);

}  // namespace classmate::io
