#include "engine/slam/local_pipeline.h"

#include <limits>

namespace classmate::slam {

LocalPipeline::LocalPipeline(const SlamConfig& config, OnResult on_result)
    : local_(config),
      window_(config.collator_window),
      on_result_(std::move(on_result)),
      collator_(config.collator_window, [this](int, Reading&& r) { Dispatch(std::move(r)); }) {
  odometry_channel_ = collator_.AddChannel("odometry");
  scan_channel_ = collator_.AddChannel("scan");
}

void LocalPipeline::AddOdometry(const OdometryReading& reading) {
  collator_.Add(odometry_channel_, reading.stamp, reading);
}

void LocalPipeline::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  collator_.Add(scan_channel_, scan.stamp, ScanInput{scan, base_from_laser});
}

void LocalPipeline::Flush() {
  collator_.Flush();
  ProcessPending(std::numeric_limits<double>::infinity());
}

void LocalPipeline::Dispatch(Reading&& reading) {
  if (auto* odometry = std::get_if<OdometryReading>(&reading)) {
    odometry_seen_ = true;
    local_.AddOdometry(*odometry);
    ProcessPending(odometry->stamp);
    return;
  }
  pending_.push_back(std::move(std::get<ScanInput>(reading)));
  // A robot without odometry has nothing to wait for; when odometry stalls,
  // a scan waits at most the collator's window.
  ProcessPending(odometry_seen_ ? pending_.back().scan.stamp - window_ : pending_.back().scan.stamp);
}

void LocalPipeline::ProcessPending(double up_to) {
  while (!pending_.empty() && pending_.front().scan.stamp <= up_to) {
    ScanInput input = std::move(pending_.front());
    pending_.pop_front();
    on_result_(local_.AddScan(input.scan, input.base_from_laser));
  }
}

}  // namespace classmate::slam
