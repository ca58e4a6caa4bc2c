#include "engine/nav/filter_masks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/map_writer.h"
#include "engine/io/trajectory_io.h"

namespace classmate::nav {

std::uint8_t ScaleModePixel(int value) {
  value = std::clamp(value, 0, 100);
  return static_cast<std::uint8_t>(255 - std::lround(value * 2.55));
}

void WriteNav2FilterMasks(const std::string& stem, const LayeredCostmap& costmap) {
  const MapLimits& limits = costmap.limits();
  const std::size_t n = limits.num_cells();
  std::vector<std::uint8_t> keepout(n), speed(n);
  for (std::size_t i = 0; i < n; ++i) {
    keepout[i] = costmap.keepout()[i] != 0 ? 0 : 254;
    const float limit = costmap.speed_limits()[i];
    int value = 0;  // no limit
    if (std::isfinite(limit)) value = std::clamp(static_cast<int>(std::floor(limit / kSpeedMaskMultiplier)), 1, 100);
    speed[i] = ScaleModePixel(value);
  }
  io::WriteRosImageMap(stem + "_keepout.yaml", limits, keepout, "trinary", 0.65, 0.196);
  io::WriteRosImageMap(stem + "_speed.yaml", limits, speed, "scale", 1.0, 0.0);
  const std::size_t slash = stem.rfind('/');
  const std::string name = slash == std::string::npos ? stem : stem.substr(slash + 1);
  char info[1024];
  std::snprintf(info, sizeof(info),
                "# Nav2 costmap_filter_info_server parameters for %s_keepout.yaml and %s_speed.yaml\n"
                "keepout_filter_info_server:\n  ros__parameters:\n    type: 0\n"
                "    filter_info_topic: \"keepout_filter_info\"\n    mask_topic: \"keepout_filter_mask\"\n"
                "    base: 0.0\n    multiplier: 1.0\n"
                "speed_filter_info_server:\n  ros__parameters:\n    type: 2\n"
                "    filter_info_topic: \"speed_filter_info\"\n    mask_topic: \"speed_filter_mask\"\n"
                "    base: 0.0\n    multiplier: %.2f\n",
                name.c_str(), name.c_str(), kSpeedMaskMultiplier);
  io::WriteFileAtomically(stem + "_filter_info.yaml", info);
}

}  // namespace classmate::nav
