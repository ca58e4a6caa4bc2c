#include "engine/nav/depth_obstacle_layer.h"

#include <algorithm>
#include <cmath>

namespace classmate::nav {

void DepthObstacleLayer::SetLimits(const MapLimits& limits) {
  const MapLimits old = limits_;
  std::vector<std::uint8_t> evidence = std::move(evidence_);
  std::vector<float> lo = std::move(z_lo_), hi = std::move(z_hi_);
  limits_ = limits;
  evidence_.assign(limits.num_cells(), 0);
  z_lo_.assign(limits.num_cells(), 0.0f);
  z_hi_.assign(limits.num_cells(), 0.0f);
  if (evidence.empty() || old.resolution != limits.resolution) return;
  for (int y = 0; y < old.height; ++y) {
    for (int x = 0; x < old.width; ++x) {
      const std::size_t i = old.Index({x, y});
      if (evidence[i] == 0) continue;
      const Eigen::Array2i cell = limits.CellOf(old.CenterOf({x, y}));
      if (!limits.Contains(cell)) continue;
      const std::size_t j = limits.Index(cell);
      evidence_[j] = evidence[i];
      z_lo_[j] = lo[i];
      z_hi_[j] = hi[i];
    }
  }
}

std::vector<DepthMark> DepthObstacleLayer::Marks() const {
  std::vector<DepthMark> marks;
  for (int y = 0; y < limits_.height; ++y) {
    for (int x = 0; x < limits_.width; ++x) {
      const std::size_t i = limits_.Index({x, y});
      if (evidence_[i] > 0) marks.push_back({limits_.CenterOf({x, y}), z_lo_[i], z_hi_[i]});
    }
  }
  return marks;
}

void DepthObstacleLayer::AddMarks(const std::vector<DepthMark>& marks) {
  const auto mark = static_cast<std::uint8_t>(std::clamp(config_.clear_after, 1, 255));
  for (const DepthMark& m : marks) {
    const Eigen::Array2i cell = limits_.CellOf(m.at);
    if (!limits_.Contains(cell)) continue;
    const std::size_t i = limits_.Index(cell);
    if (evidence_[i] == 0) {
      z_lo_[i] = m.z_lo;
      z_hi_[i] = m.z_hi;
    } else {
      z_lo_[i] = std::min(z_lo_[i], m.z_lo);
      z_hi_[i] = std::max(z_hi_[i], m.z_hi);
    }
    evidence_[i] = mark;
  }
}

void DepthObstacleLayer::Reset(std::size_t i) {
  evidence_[i] = 0;
  z_lo_[i] = z_hi_[i] = 0.0f;
}

void DepthObstacleLayer::Clear() {
  for (std::size_t i = 0; i < evidence_.size(); ++i) Reset(i);
}

std::size_t DepthObstacleLayer::CountMarked() const {
  return static_cast<std::size_t>(std::count_if(evidence_.begin(), evidence_.end(), [](std::uint8_t e) { return e > 0; }));
}

void DepthObstacleLayer::ClearSeenThrough(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) {
  const CameraIntrinsics& k = frame.intrinsics;
  const Eigen::Isometry3d camera_from_map = map_from_camera.inverse();
  const Eigen::Vector2d eye = map_from_camera.translation().head<2>();
  const Eigen::Vector2d reach(config_.max_range, config_.max_range);
  const Eigen::Array2i lo = limits_.CellOf(eye - reach).max(Eigen::Array2i(0, 0));
  const Eigen::Array2i hi = limits_.CellOf(eye + reach).min(Eigen::Array2i(limits_.width - 1, limits_.height - 1));
  for (int y = lo.y(); y <= hi.y(); ++y) {
    for (int x = lo.x(); x <= hi.x(); ++x) {
      const std::size_t i = limits_.Index({x, y});
      if (evidence_[i] == 0) continue;
      const Eigen::Vector2d c = limits_.CenterOf({x, y});
      const Eigen::Vector3d p = camera_from_map * Eigen::Vector3d(c.x(), c.y(), 0.5 * (z_lo_[i] + z_hi_[i]));
      if (p.z() <= 0.1 || p.z() > config_.max_range) continue;
      const long u = std::lround(k.fx * p.x() / p.z() + k.cx), v = std::lround(k.fy * p.y() / p.z() + k.cy);
      if (u < 0 || v < 0 || u >= k.width || v >= k.height) continue;  // out of view: kept
      const std::uint16_t raw = frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                                            static_cast<std::size_t>(u)];
      if (raw == 0) continue;  // no depth there (glass, dark, too near): no news
      // Seen through: the camera sees past the point, or sees the floor along
      // its ray (a low toy's floor behind it is only a little farther).
      const double d = raw / frame.depth_scale;
      const double seen_height = (map_from_camera * (p * (d / p.z()))).z();
      const bool through = d > p.z() + config_.see_through_margin || seen_height < config_.min_height;
      if (through && --evidence_[i] == 0) Reset(i);
    }
  }
}

std::vector<Eigen::Vector3d> DepthObstacleLayer::Points(const Eigen::Isometry3d& map_from_camera,
                                                        const RgbdFrame& frame) const {
  std::vector<Eigen::Vector3d> points;
  const CameraIntrinsics& k = frame.intrinsics;
  if (k.fx <= 0.0 || k.fy <= 0.0 ||
      frame.depth.size() != static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height)) {
    return points;
  }
  const int stride = std::max(1, config_.stride);
  for (int v = stride / 2; v < k.height; v += stride) {
    for (int u = stride / 2; u < k.width; u += stride) {
      const std::uint16_t raw = frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                                            static_cast<std::size_t>(u)];
      if (raw == 0) continue;
      const double z = raw / frame.depth_scale;
      if (z > config_.max_range) continue;
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);  // per metre of depth
      const Eigen::Vector3d p = map_from_camera * Eigen::Vector3d(ray * z);
      // A depth error dz moves the point by dz x ray, up or down by its z.
      const double vertical_sigma =
          config_.depth_noise_coefficient * z * z * std::abs((map_from_camera.linear() * ray).z());
      const double margin = config_.noise_sigmas * vertical_sigma;
      if (p.z() < config_.min_height + margin || p.z() > config_.max_height - margin) continue;
      points.push_back(p);
    }
  }
  return points;
}

void DepthObstacleLayer::MarkPoints(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<DepthExclusion>& exclude) {
  if (limits_.num_cells() == 0) return;
  std::vector<std::size_t> touched;
  const auto mark = static_cast<std::uint8_t>(std::clamp(config_.clear_after, 1, 255));
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d xy = p.head<2>();
    const bool excluded = std::any_of(exclude.begin(), exclude.end(), [&](const DepthExclusion& e) {
      return (xy - e.center).squaredNorm() <= e.radius * e.radius;
    });
    if (excluded) continue;
    const Eigen::Array2i cell = limits_.CellOf(xy);
    if (!limits_.Contains(cell)) continue;
    const std::size_t i = limits_.Index(cell);
    const auto h = static_cast<float>(p.z());
    if (evidence_[i] == 0) {
      z_lo_[i] = z_hi_[i] = h;
    } else {
      z_lo_[i] = std::min(z_lo_[i], h);
      z_hi_[i] = std::max(z_hi_[i], h);
    }
    evidence_[i] = mark;
    touched.push_back(i);
  }
  // What reaches across the laser's plane is the laser's (walls, legs,
  // children: the obstacle layer clears them when they go, the tracker
  // follows them); the depth layer keeps what lies wholly above or below it.
  const double top = config_.laser_height + config_.laser_band, bottom = config_.laser_height - config_.laser_band;
  for (const std::size_t i : touched) {
    if (evidence_[i] > 0 && z_lo_[i] <= top && z_hi_[i] >= bottom) Reset(i);
  }
}

void DepthObstacleLayer::AddFrame(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame,
                                  const std::vector<DepthExclusion>& exclude) {
  const CameraIntrinsics& k = frame.intrinsics;
  if (limits_.num_cells() == 0 || k.fx <= 0.0 || k.fy <= 0.0 ||
      frame.depth.size() != static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height)) {
    return;
  }
  ClearSeenThrough(map_from_camera, frame);
  MarkPoints(Points(map_from_camera, frame), exclude);
}

}  // namespace classmate::nav
