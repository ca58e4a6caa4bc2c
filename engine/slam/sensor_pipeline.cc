#include "engine/slam/sensor_pipeline.h"

namespace classmate::slam {

SensorPipeline::SensorPipeline(double window, OnOdometry on_odometry, OnScan on_scan)
    : on_odometry_(std::move(on_odometry)),
      on_scan_(std::move(on_scan)),
      collator_(window, [this](int, Reading&& r) { Dispatch(std::move(r)); }) {
  odometry_channel_ = collator_.AddChannel("odometry", /*interpolation=*/true);
  scan_channel_ = collator_.AddChannel("scan");
}

void SensorPipeline::AddOdometry(const OdometryReading& reading) {
  collator_.Add(odometry_channel_, reading.stamp, reading);
}

void SensorPipeline::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  collator_.Add(scan_channel_, scan.stamp, ScanInput{scan, base_from_laser});
}

void SensorPipeline::Flush() { collator_.Flush(); }

void SensorPipeline::Dispatch(Reading&& reading) {
  if (const auto* odometry = std::get_if<OdometryReading>(&reading)) {
    on_odometry_(*odometry);
    return;
  }
  const ScanInput& input = std::get<ScanInput>(reading);
  on_scan_(input.scan, input.base_from_laser);
}

}  // namespace classmate::slam
