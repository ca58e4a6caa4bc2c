#pragma once
// The sensor path shared by every estimator (batch and online mapping,
// localization): a collator that orders odometry and scans arriving on
// separate channels. Odometry is the collator's interpolation channel: a
// scan is handed on once the odometry reading at or after its stamp is in
// (or odometry has been silent for the collator's window, or the data ends),
// so the consumer can interpolate the odometry pose at the scan rather than
// extrapolate it, whenever the robot sends odometry. Not thread-safe: one
// thread calls it.

#include <functional>
#include <variant>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/slam/sensor_collator.h"

namespace classmate::slam {

class SensorPipeline {
 public:
  using OnOdometry = std::function<void(const OdometryReading& reading)>;
  using OnScan = std::function<void(const LaserScan& scan, const Rigid2& base_from_laser)>;

  /// `window`: seconds of sensor time a reading waits for the other channels.
  SensorPipeline(double window, OnOdometry on_odometry, OnScan on_scan);

  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  /// Hands on everything still queued (end of data).
  void Flush();

  /// Readings dropped because they came later than the collator's window.
  std::uint64_t dropped() const { return collator_.dropped(); }

 private:
  struct ScanInput {
    LaserScan scan;
    Rigid2 base_from_laser;
  };
  using Reading = std::variant<OdometryReading, ScanInput>;
  void Dispatch(Reading&& reading);

  OnOdometry on_odometry_;
  OnScan on_scan_;
  SensorCollator<Reading> collator_;
  int odometry_channel_ = -1, scan_channel_ = -1;
};

}  // namespace classmate::slam
