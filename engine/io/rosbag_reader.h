#pragma once
// A small reader for ROS1 bags (format 2.0; chunks uncompressed or bz2).
// Reads sensor_msgs/LaserScan and nav_msgs/Odometry messages, recognised by
// the connection's message type, from any topic, and base_from_laser from the
// tf2_msgs/TFMessage transforms on /tf_static (the odometry's child frame to
// the scans' frame; identity when the bag has no such chain). We parse the format
// ourselves rather than depend on librosbag-storage-dev (which pulls in
// the ROS1 C++ runtime and still needs message headers): the format is
// small and fully documented (wiki.ros.org/Bags/Format/2.0).

#include <string>

#include "engine/io/log_data.h"

namespace classmate::io {

/// Throws LogReadError when the file is not a readable bag 2.0 or holds no
/// LaserScan; damaged records are warnings (strict: errors).
LogData ReadRosBag(const std::string& path, const ReadOptions& options = {});

/// Writes a bag 2.0 with /scan, /odom and /tf_static (base_link -> laser,
/// from data.base_from_laser) in uncompressed chunks — used by the tests to
/// round-trip the reader.
void WriteRosBag(const LogData& data, const std::string& path);

}  // namespace classmate::io
