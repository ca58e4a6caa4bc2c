#pragma once
// Replays a log's readings in stamp order, merging its odometry and scans as
// a robot would have streamed them (odometry first on equal stamps).

#include <cstddef>

#include "engine/io/log_data.h"

namespace classmate::io {

/// Calls on_odometry(const OdometryReading&) and on_scan(const LaserScan&)
/// in stamp order; stops early (returning false) when a callback returns false.
template <typename OnOdometry, typename OnScan>
bool ReplayInStampOrder(const LogData& log, OnOdometry&& on_odometry, OnScan&& on_scan) {
  std::size_t o = 0, s = 0;
  while (o < log.odometry.size() || s < log.scans.size()) {
    const bool odometry_next =
        s == log.scans.size() || (o < log.odometry.size() && log.odometry[o].stamp <= log.scans[s].stamp);
    if (odometry_next ? !on_odometry(log.odometry[o++]) : !on_scan(log.scans[s++])) return false;
  }
  return true;
}

}  // namespace classmate::io
