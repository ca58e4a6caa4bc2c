#include "engine/slam/local_pipeline.h"


namespace classmate::slam {

LocalPipeline::LocalPipeline(const SlamConfig& config, OnResult on_result)
    : local_(config),
      on_result_(std::move(on_result)),
      collator_(config.collator_window, [this](int, Reading&& r) { Dispatch(std::move(r)); }) {
  odometry_channel_ = collator_.AddChannel("odometry", /*interpolation=*/true);
  scan_channel_ = collator_.AddChannel("scan");
}

void LocalPipeline::AddOdometry(const OdometryReading& reading) {
  collator_.Add(odometry_channel_, reading.stamp, reading);
}

void LocalPipeline::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  collator_.Add(scan_channel_, scan.stamp, ScanInput{scan, base_from_laser});
}

void LocalPipeline::Flush() { collator_.Flush(); }

void LocalPipeline::Dispatch(Reading&& reading) {
  if (auto* odometry = std::get_if<OdometryReading>(&reading)) {
    local_.AddOdometry(*odometry);
    return;
  }
  const ScanInput& input = std::get<ScanInput>(reading);
  on_result_(local_.AddScan(input.scan, input.base_from_laser));
}

}  // namespace classmate::slam
