#pragma once
// The camera's half of Fusion SLAM's pose graph (seed 001): RGB-D odometry
// between keyframes, reduced to the plane, as relative-pose constraints
// between the base poses at two frames' stamps. Where the laser degenerates
// (a bare corridor: localizability.h) these and wheel odometry are what the
// graph knows along the corridor.
//
// A frame becomes a keyframe once the motion estimate says the robot moved
// keyframe_distance or turned keyframe_angle_deg since the last one; it is
// then registered against that keyframe (rgbd_odometry.h, the estimate's
// motion as the prior that gates hypotheses). A failed registration is no
// link, and the new frame starts the next pair.
//
// The estimate should be the laser's (local SLAM's pose, or the laser-only
// trajectory), not wheel odometry's: the gate allows 2 degrees, and the
// corridor's simulated wheels (radii 1 % off either way) drift 3 degrees in
// 0.3 m, which failed 72 of 186 registrations.

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/rgbd/rgbd_odometry.h"

namespace classmate::rgbd {

struct VisualLinkConfig {
  double keyframe_distance = 0.3;  ///< metres moved (by the motion estimate) between keyframes
  double keyframe_angle_deg = 15.0;
  /// Keyframes further apart in time are not registered (the view changed
  /// while the robot was carried, or frames were lost).
  double max_gap_seconds = 5.0;
  // The link's standard deviations. ICP's own covariance (J^T J)^-1 is
  // known to be far too confident (it assumes independent, unbiased
  // residuals); a fixed model like Cartographer's odometry weights is used
  // instead: sigma_t = translation_sigma + translation_sigma_per_m * |t|.
  double translation_sigma = 0.005;       ///< metres
  double translation_sigma_per_m = 0.02;  ///< metres per metre between the keyframes
  double rotation_sigma_deg = 1.0;
  /// In standard deviations: a wrong registration cannot wreck the graph.
  double huber_scale = 3.0;
  OdometryConfig odometry;
};

/// A relative-pose constraint: the base at `stamp_to` in the frame of the
/// base at `stamp_from`.
struct VisualLink {
  double stamp_from = 0.0;
  double stamp_to = 0.0;
  Rigid2 from_from_to;
  double translation_sigma = 0.0;  ///< metres
  double rotation_sigma = 0.0;     ///< radians
  double huber_scale = 0.0;
};

struct VisualLinkStats {
  int frames = 0;     ///< frames offered
  int keyframes = 0;  ///< registered (or tried)
  int links = 0;
  int failures = 0;  ///< registrations that found no pose
};

class VisualLinker {
 public:
  /// @throws std::invalid_argument for a configuration OdometryConfig::Validate refuses.
  explicit VisualLinker(const VisualLinkConfig& config = {});
  ~VisualLinker();
  VisualLinker(const VisualLinker&) = delete;
  VisualLinker& operator=(const VisualLinker&) = delete;

  /// A frame, its camera's mount on the base, and the base's pose at the
  /// frame's stamp by the best motion estimate at hand, in any frame that
  /// does not jump (the laser's; wheel odometry's at worst). Returns the link
  /// to the previous keyframe when this frame became one and registered.
  /// @throws std::invalid_argument for a frame whose buffers do not match its intrinsics.
  std::optional<VisualLink> Add(const RgbdFrame& frame, const Eigen::Isometry3d& base_from_camera,
                                const Rigid2& estimate);

  const VisualLinkStats& stats() const { return stats_; }

 private:
  VisualLinkConfig config_;
  std::shared_ptr<const PreparedFrame> keyframe_;
  double keyframe_stamp_ = 0.0;
  Rigid2 keyframe_estimate_;
  VisualLinkStats stats_;
};

/// The planar part of a base motion (x, y and the yaw about the base's z).
Rigid2 PlanarPart(const Eigen::Isometry3d& motion);

}  // namespace classmate::rgbd
