#pragma once
// Occupancy maps in ROS map_server format: an 8-bit PGM and a YAML file with
// image, resolution, origin, negate, occupied_thresh and free_thresh — the
// format Nav2's map_server and slam_toolbox load.

#include <cstdint>
#include <string>
#include <vector>

namespace classmate::io {

/// Row 0 of `occupancy` is the bottom row (y = origin_y), as in
/// nav_msgs/OccupancyGrid: values 0..100 are occupancy percent, -1 unknown.
struct OccupancyImage {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< metres per cell
  double origin_x = 0.0;     ///< map coordinates of the lower-left cell corner
  double origin_y = 0.0;
  std::vector<std::int8_t> occupancy;
};

/// Writes `<stem>.pgm` beside `yaml_path` and the YAML that names it, each
/// atomically. Free cells are 254, occupied 0, unknown 205 (map_saver's
/// trinary convention). Throws std::runtime_error.
void WriteRosMap(const std::string& yaml_path, const OccupancyImage& map, double occupied_thresh = 0.65,
                 double free_thresh = 0.196);

}  // namespace classmate::io
