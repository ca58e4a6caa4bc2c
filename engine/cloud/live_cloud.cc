#include "engine/cloud/live_cloud.h"

#include <algorithm>
#include <cmath>

namespace classmate::cloud {

namespace {

// A keyframe's own filter: the composed cloud's voxels, unbounded (one frame
// is at most width*height/stride^2 points).
rgbd::VoxelCloudConfig KeyframeFilter(rgbd::VoxelCloudConfig c) {
  c.max_voxels = static_cast<std::size_t>(-1);
  return c;
}

bool Moved(const Rigid2& a, const Rigid2& b, double distance, double angle_rad) {
  const Rigid2 d = Between(a, b);
  return d.translation().norm() > distance || std::abs(d.theta) > angle_rad;
}

}  // namespace

LiveCloud::LiveCloud(LiveCloudConfig config) : config_(config), composed_(config.voxel) {}

Eigen::Isometry3d LiveCloud::MapFromCamera(const Keyframe& k) const {
  return Lift(k.map_from_base) * k.base_from_camera;
}

bool LiveCloud::Offer(const RgbdFrame& frame, const Eigen::Isometry3d& base_from_camera,
                      const Rigid2& map_from_base, int anchor, const Rigid2& map_from_anchor,
                      const std::vector<rgbd::ExcludedDisc>& exclude) {
  ++stats_.frames_offered;
  if (last_keyframe_pose_ && !Moved(*last_keyframe_pose_, map_from_base, config_.keyframe_distance,
                                    config_.keyframe_angle_deg * M_PI / 180.0)) {
    ++stats_.frames_too_close;
    return false;
  }
  Keyframe k;
  k.anchor = anchor;
  k.anchor_from_base = map_from_anchor.inverse() * map_from_base;
  k.map_from_base = map_from_base;
  k.base_from_camera = base_from_camera;
  const Eigen::Isometry3d map_from_camera = MapFromCamera(k);
  // Filtered in the map frame (where the people to leave out are), kept in the camera's.
  rgbd::VoxelCloud filter(KeyframeFilter(config_.voxel));
  filter.AddFrame(frame, map_from_camera, exclude);
  k.points = filter.Points();
  const Eigen::Isometry3f camera_from_map = map_from_camera.inverse().cast<float>();
  for (ColouredPoint& p : k.points) p.xyz = camera_from_map * p.xyz;
  last_keyframe_pose_ =
      map_from_base;  // also for a frame refused below: it was looked at from here
  if (k.points.empty() || static_cast<double>(composed_.CountNew(k.points, map_from_camera)) <
                              config_.min_new_share * static_cast<double>(k.points.size())) {
    ++stats_.frames_nothing_new;
    return false;
  }
  if (stats_.keyframe_points + k.points.size() > config_.max_keyframe_points) {
    ++stats_.frames_no_room;
    return false;
  }
  composed_.AddPoints(k.points, map_from_camera);
  stats_.keyframe_points += k.points.size();
  keyframes_.push_back(std::move(k));
  ++version_;
  return true;
}

bool LiveCloud::Reposition(const NodeLookup& lookup) {
  const double angle_tolerance = 0.5 * M_PI / 180.0;
  bool moved = false;
  for (Keyframe& k : keyframes_) {
    if (k.anchor < 0) continue;
    const std::optional<Rigid2> map_from_anchor = lookup(k.anchor);
    if (!map_from_anchor) continue;  // the node was trimmed: the keyframe stays where it was last
    const Rigid2 now = *map_from_anchor * k.anchor_from_base;
    if (Moved(k.map_from_base, now, config_.reposition_tolerance, angle_tolerance)) moved = true;
    k.map_from_base = now;
  }
  if (moved) Compose();
  return moved;
}

void LiveCloud::Compose() {
  composed_.Clear();
  for (const Keyframe& k : keyframes_) composed_.AddPoints(k.points, MapFromCamera(k));
  ++stats_.recompositions;
  ++version_;
}

void LiveCloud::Detach() {
  for (Keyframe& k : keyframes_) k.anchor = -1;
}

void LiveCloud::Clear() {
  keyframes_.clear();
  composed_.Clear();
  last_keyframe_pose_.reset();
  stats_ = LiveCloudStats();
  ++version_;
}

LiveCloudStats LiveCloud::stats() const {
  LiveCloudStats s = stats_;
  s.keyframes = static_cast<int>(keyframes_.size());
  s.points = composed_.size();
  s.dropped_points = composed_.dropped();
  return s;
}

std::vector<Eigen::Isometry3d> LiveCloud::KeyframePoses() const {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(keyframes_.size());
  for (const Keyframe& k : keyframes_) out.push_back(MapFromCamera(k));
  return out;
}

}  // namespace classmate::cloud
