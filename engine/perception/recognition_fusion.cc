#include "engine/perception/recognition_fusion.h"

#include <algorithm>
#include <cmath>

namespace classmate::perception {

bool ProjectBox(const Obstacle& o, const Eigen::Isometry3d& map_from_camera,
                const CameraIntrinsics& k, ImageBox* out) {
  const Eigen::Isometry3d camera_from_map = map_from_camera.inverse();
  float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
  int in_front = 0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? o.max.x() : o.min.x(), (c & 2) ? o.max.y() : o.min.y(),
                                 (c & 4) ? o.max.z() : o.min.z());
    const Eigen::Vector3d p = camera_from_map * corner;
    if (p.z() < 0.05) continue;
    ++in_front;
    const auto u = static_cast<float>(k.fx * p.x() / p.z() + k.cx);
    const auto v = static_cast<float>(k.fy * p.y() / p.z() + k.cy);
    x0 = std::min(x0, u);
    y0 = std::min(y0, v);
    x1 = std::max(x1, u);
    y1 = std::max(y1, v);
  }
  if (in_front == 0) return false;
  const auto w = static_cast<float>(k.width), h = static_cast<float>(k.height);
  *out = {std::clamp(x0, 0.0f, w), std::clamp(y0, 0.0f, h), std::clamp(x1, 0.0f, w),
          std::clamp(y1, 0.0f, h)};
  return out->width() > 0 && out->height() > 0;
}

bool LiftDetection(const ImageDetection& d, const Eigen::Isometry3d& map_from_camera,
                   const RgbdFrame& frame, const FusionConfig& config, Obstacle* out) {
  const CameraIntrinsics& k = frame.intrinsics;
  if (k.fx == 0.0 || k.fy == 0.0) return false;
  const int W = k.width, H = k.height;
  // Depths in the box's centre: the middle 60 % across, 20..80 % down.
  const int u0 = std::clamp(static_cast<int>(d.box.x0 + 0.2f * d.box.width()), 0, W - 1);
  const int u1 = std::clamp(static_cast<int>(d.box.x1 - 0.2f * d.box.width()), u0, W - 1);
  const int v0 = std::clamp(static_cast<int>(d.box.y0 + 0.2f * d.box.height()), 0, H - 1);
  const int v1 = std::clamp(static_cast<int>(d.box.y1 - 0.2f * d.box.height()), v0, H - 1);
  std::vector<float> z;
  if (frame.depth.size() >= static_cast<std::size_t>(W) * static_cast<std::size_t>(H) &&
      frame.depth_scale > 0) {
    const int step = std::max(1, std::max(u1 - u0, v1 - v0) / 24);
    for (int v = v0; v <= v1; v += step) {
      for (int u = u0; u <= u1; u += step) {
        const std::uint16_t raw =
            frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(W) +
                        static_cast<std::size_t>(u)];
        if (raw != 0) z.push_back(static_cast<float>(raw / frame.depth_scale));
      }
    }
  }
  double depth = 0.0;
  std::uint8_t sources = kSourceDetector;
  if (static_cast<int>(z.size()) >= config.min_depth_pixels) {
    const auto nth = z.begin() + static_cast<std::ptrdiff_t>(config.depth_percentile *
                                                             static_cast<double>(z.size() - 1));
    std::nth_element(z.begin(), nth, z.end());
    depth = *nth;
    sources |= kSourceDepth;
  } else {
    // Where the box's bottom edge meets the floor (z = 0 in the map).
    const Eigen::Vector3d ray =
        map_from_camera.linear() *
        Eigen::Vector3d((0.5 * (d.box.x0 + d.box.x1) - k.cx) / k.fx, (d.box.y1 - k.cy) / k.fy, 1.0);
    const Eigen::Vector3d c = map_from_camera.translation();
    if (ray.z() >= -1e-6) return false;
    depth = -c.z() / ray.z();  // along the optical axis: the ray has z_cam = 1
  }
  if (depth <= 0.05 || depth > config.max_range) return false;
  // The box's front face at that depth, and as deep as it is wide.
  const double half_w = 0.5 * d.box.width() * depth / k.fx;
  Obstacle o;
  o.min = Eigen::Vector3d::Constant(1e9);
  o.max = -o.min;
  const double us[2] = {d.box.x0, d.box.x1}, vs[2] = {d.box.y0, d.box.y1};
  for (const double zc : {depth, depth + 2.0 * half_w}) {
    for (const double u : us) {
      for (const double v : vs) {
        const Eigen::Vector3d p =
            map_from_camera * Eigen::Vector3d((u - k.cx) * zc / k.fx, (v - k.cy) * zc / k.fy, zc);
        o.min = o.min.cwiseMin(p);
        o.max = o.max.cwiseMax(p);
      }
    }
  }
  o.min.z() = std::max(0.0, o.min.z());
  o.max.z() = std::max(o.min.z() + 0.02, o.max.z());
  o.sources = sources;
  o.cls = d.cls;
  o.confidence = d.score;
  o.has_image_box = true;
  o.image_box = d.box;
  *out = o;
  return true;
}

std::vector<Obstacle> FuseDetections(const std::vector<Obstacle>& geometric,
                                     const std::vector<ImageDetection>& detections,
                                     const Eigen::Isometry3d& map_from_camera,
                                     const RgbdFrame& frame, const FusionConfig& config) {
  std::vector<Obstacle> out = geometric;
  std::vector<ImageBox> projected(out.size());
  std::vector<bool> visible(out.size(), false);
  for (std::size_t i = 0; i < out.size(); ++i)
    visible[i] = ProjectBox(out[i], map_from_camera, frame.intrinsics, &projected[i]);
  for (const ImageDetection& d : detections) {
    Obstacle lifted;
    const bool placed = LiftDetection(d, map_from_camera, frame, config, &lifted);
    bool matched = false;
    for (std::size_t i = 0; i < geometric.size(); ++i) {  // not the unmatched boxes added below
      Obstacle& o = out[i];
      bool hit = visible[i] && IoU(projected[i], d.box) >= config.min_iou;
      if (!hit && placed) {
        const Eigen::Vector2d c = lifted.centre2d();
        const Eigen::Vector2d lo = o.min.head<2>().array() - config.match_distance;
        const Eigen::Vector2d hi = o.max.head<2>().array() + config.match_distance;
        hit = (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all();
      }
      if (!hit) continue;
      matched = true;
      if (d.score > o.confidence) {  // the best box labels it
        o.cls = d.cls;
        o.confidence = d.score;
        o.has_image_box = true;
        o.image_box = d.box;
      }
      o.sources |= kSourceDetector;
    }
    if (!matched && placed && d.score >= config.new_obstacle_score) out.push_back(lifted);
  }
  return out;
}

}  // namespace classmate::perception
