#pragma once
// CARMEN log reader: ODOM and FLASER lines (see ../shared/data/README.md).
//   ODOM x y theta tv rv accel timestamp host logger_timestamp
//   FLASER n r_1..r_n x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
// A header comment "# laser: angle_min A angle_max B angle_increment C
// range_max R" sets the beam geometry; without it beams span 180 degrees
// centred on the x axis. Other message types are ignored.

#include <istream>
#include <string>

#include "engine/io/log_data.h"

namespace classmate::io {

/// Reads a CARMEN log file, gzipped or plain. Throws LogReadError when the
/// file cannot be opened or holds no laser scan, or (strict) on a bad line.
LogData ReadCarmenLog(const std::string& path, const ReadOptions& options = {});

/// Parses CARMEN text from a stream; `name` prefixes the warnings.
LogData ParseCarmenLog(std::istream& in, const std::string& name, const ReadOptions& options = {});

/// Writes scans and odometry as a CARMEN log (plain text), merged by stamp.
void WriteCarmenLog(const LogData& data, std::ostream& out);

}  // namespace classmate::io
