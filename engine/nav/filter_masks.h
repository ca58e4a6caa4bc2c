#pragma once
// The zones as Nav2 costmap-filter masks, so that a ROS user reuses them
// with Nav2's KeepoutFilter and SpeedFilter:
//   STEM_keepout.yaml/.pgm  trinary mask, zone and wall cells black (100)
//   STEM_speed.yaml/.pgm    scale mask (free_thresh 0, occupied_thresh 1):
//                           0 no limit, v in 1..100 a limit of v x 0.01 m/s
//   STEM_filter_info.yaml   the two costmap_filter_info_server parameter
//                           sets (keepout type 0; speed type 2, base 0,
//                           multiplier 0.01) that decode them.
// Every file is written atomically.

#include <string>

#include "engine/nav/layered_costmap.h"

namespace classmate::nav {

/// The speed mask's unit: a mask value v means v x this many m/s.
inline constexpr double kSpeedMaskMultiplier = 0.01;

/// The pixel that map_server's "scale" mode (free 0, occupied 1) reads as
/// occupancy `value` (0..100): rint((255 - pixel) / 255 * 100) == value.
std::uint8_t ScaleModePixel(int value);

/// Writes the three files above for the costmap's zones. @throws std::runtime_error.
void WriteNav2FilterMasks(const std::string& stem, const LayeredCostmap& costmap);

}  // namespace classmate::nav
