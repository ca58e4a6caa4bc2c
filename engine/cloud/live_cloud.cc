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
  // The older views of the same things: the new one also sees what they did not.
  std::vector<bool> replaced(keyframes_.size(), false);
  std::size_t replaced_points = 0;
  std::optional<rgbd::VoxelCloud> view;  // built only if an older keyframe is near
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    if (!SamePlace(keyframes_[i], map_from_base)) continue;
    if (!view) {
      rgbd::VoxelCloudConfig coarse = KeyframeFilter(config_.voxel);
      coarse.voxel = config_.replace_overlap_voxel;
      view.emplace(coarse);
      view->AddPoints(k.points, map_from_camera);
    }
    replaced[i] = SeenAgain(*view, keyframes_[i]);
    if (replaced[i]) replaced_points += keyframes_[i].points.size();
  }
  if (stats_.keyframe_points - replaced_points + k.points.size() > config_.max_keyframe_points) {
    ++stats_.frames_no_room;
    return false;
  }
  // What only the replaced views held leaves the cloud: taken back where
  // each was added (exact unless the composed cloud once ran out of room).
  const bool exact = composed_.dropped() == 0;
  const std::size_t before = keyframes_.size();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < before; ++i) {
    if (replaced[i]) {
      if (exact) composed_.RemovePoints(keyframes_[i].points, keyframes_[i].composed_from);
      continue;
    }
    if (kept != i) keyframes_[kept] = std::move(keyframes_[i]);  // never onto itself: that empties it
    ++kept;
  }
  keyframes_.resize(kept);
  stats_.keyframes_replaced += before - kept;
  stats_.keyframe_points += k.points.size() - replaced_points;
  k.composed_from = map_from_camera;
  keyframes_.push_back(std::move(k));
  if (exact || kept == before) {
    composed_.AddPoints(keyframes_.back().points, map_from_camera);
  } else {
    Compose();
  }
  ++version_;
  return true;
}

bool LiveCloud::SamePlace(const Keyframe& old, const Rigid2& map_from_base) const {
  return !Moved(old.map_from_base, map_from_base, config_.replace_distance, config_.replace_angle_deg * M_PI / 180.0);
}

bool LiveCloud::SeenAgain(const rgbd::VoxelCloud& view, const Keyframe& old) const {
  const auto unseen = static_cast<double>(view.CountNew(old.points, MapFromCamera(old)));
  return unseen <= (1.0 - config_.replace_min_overlap) * static_cast<double>(old.points.size());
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
  if (moved) {
    Compose();
    ++stats_.recompositions;
    ++version_;
  }
  return moved;
}

void LiveCloud::Compose() {
  composed_.Clear();
  for (Keyframe& k : keyframes_) {
    k.composed_from = MapFromCamera(k);
    composed_.AddPoints(k.points, k.composed_from);
  }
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
