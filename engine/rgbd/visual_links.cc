#include "engine/rgbd/visual_links.h"

#include <cmath>
#include <stdexcept>

namespace classmate::rgbd {

VisualLinker::VisualLinker(const VisualLinkConfig& config) : config_(config) {
  const std::string problem = config_.odometry.Validate();
  if (!problem.empty()) throw std::invalid_argument("VisualLinker: " + problem);
}

VisualLinker::~VisualLinker() = default;

Rigid2 PlanarPart(const Eigen::Isometry3d& motion) {
  const Eigen::Matrix3d& r = motion.linear();
  return Rigid2(motion.translation().x(), motion.translation().y(), std::atan2(r(1, 0), r(0, 0)));
}

std::optional<VisualLink> VisualLinker::Add(const RgbdFrame& frame,
                                            const Eigen::Isometry3d& base_from_camera,
                                            const Rigid2& estimate) {
  ++stats_.frames;
  if (keyframe_) {
    const Rigid2 moved = Between(keyframe_estimate_, estimate);
    const bool far = moved.translation().norm() >= config_.keyframe_distance ||
                     std::abs(moved.theta) >= config_.keyframe_angle_deg * M_PI / 180.0;
    const bool stale = frame.stamp - keyframe_stamp_ > config_.max_gap_seconds;
    if (!far && !stale) return std::nullopt;
  }
  std::shared_ptr<const PreparedFrame> prepared = Prepare(frame, config_.odometry);
  std::optional<VisualLink> link;
  if (keyframe_ && frame.stamp - keyframe_stamp_ <= config_.max_gap_seconds) {
    ++stats_.keyframes;
    const Eigen::Isometry3d camera_from_base = base_from_camera.inverse();
    const Eigen::Isometry3d prior =
        camera_from_base * Lift(Between(keyframe_estimate_, estimate)) * base_from_camera;
    const OdometryResult r = EstimateOdometry(*keyframe_, *prepared, config_.odometry, &prior);
    if (r.ok) {
      VisualLink l;
      l.stamp_from = keyframe_stamp_;
      l.stamp_to = frame.stamp;
      l.from_from_to = PlanarPart(base_from_camera * r.i_from_j * camera_from_base);
      l.translation_sigma = config_.translation_sigma +
                            config_.translation_sigma_per_m * l.from_from_to.translation().norm();
      l.rotation_sigma = config_.rotation_sigma_deg * M_PI / 180.0;
      l.huber_scale = config_.huber_scale;
      link = l;
      ++stats_.links;
    } else {
      ++stats_.failures;
    }
  }
  keyframe_ = std::move(prepared);
  keyframe_stamp_ = frame.stamp;
  keyframe_estimate_ = estimate;
  return link;
}

}  // namespace classmate::rgbd
