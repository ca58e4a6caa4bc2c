#include "engine/perception/pipeline.h"

#include <chrono>
#include <cmath>

namespace classmate::perception {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PerceptionPipeline::PerceptionPipeline(PipelineConfig config,
                                       std::unique_ptr<YoloDetector> detector)
    : config_(config),
      detector_(std::move(detector)),
      geometry_(config.geometry),
      tracker_(config.tracker) {}

PerceptionPipeline::~PerceptionPipeline() = default;

void PerceptionPipeline::AddScan(const Rigid2& map_from_laser, const LaserScan& scan) {
  laser_ = geometry_.FromScan(map_from_laser, scan);
  laser_stamp_ = scan.stamp;
}

PerceptionStep PerceptionPipeline::AddFrame(const Eigen::Isometry3d& map_from_camera,
                                            const RgbdFrame& frame) {
  const auto t0 = std::chrono::steady_clock::now();
  PerceptionStep step;
  step.stamp = frame.stamp;
  if (std::abs(frame.stamp - laser_stamp_) <= config_.max_scan_age) step.lidar = laser_;
  step.depth = geometry_.FromDepth(map_from_camera, frame);
  step.fused = geometry_.Fuse(step.lidar, step.depth);
  if (detector_) {
    const auto td = std::chrono::steady_clock::now();
    step.boxes = detector_->Detect(frame);
    step.detector_ms = MsSince(td);
    step.recognised =
        FuseDetections(step.fused, step.boxes, map_from_camera, frame, config_.fusion);
  } else {
    step.recognised = step.fused;
  }
  if (map_) {
    std::vector<Obstacle> news;
    news.reserve(step.recognised.size());
    for (const Obstacle& o : step.recognised) {
      if (o.cls < 0 && OnMappedStructure(o, *map_, config_.mapped))
        ++step.mapped_dropped;
      else
        news.push_back(o);
    }
    step.tracks = tracker_.Update(frame.stamp, news);
  } else {
    step.tracks = tracker_.Update(frame.stamp, step.recognised);
  }
  step.total_ms = MsSince(t0);
  return step;
}

void PerceptionPipeline::Reset() {
  tracker_.Clear();
  laser_.clear();
  laser_stamp_ = -1e9;
}

}  // namespace classmate::perception
