// Prepare(): depth pyramid, vertex and normal maps, ORB features with depth.

#include "engine/rgbd/prepared_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace classmate::rgbd {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Two depths belong to one surface if they differ by less than this (the
// sensor's noise at that range, with room).
bool SameSurface(float a, float b) {
  const float z = std::max(a, b);
  return std::abs(a - b) < 0.03f + 0.03f * z;
}

std::vector<float> DepthInMetres(const RgbdFrame& frame, const OdometryConfig& config) {
  std::vector<float> z(frame.depth.size(), kNaN);
  const double per_unit = 1.0 / frame.depth_scale;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double d = frame.depth[i] * per_unit;
    if (frame.depth[i] != 0 && d >= config.min_depth && d <= config.max_depth)
      z[i] = static_cast<float>(d);
  }
  return z;
}

// 2x2 blocks: the mean of a block's valid depths when they lie on one
// surface, else nothing (averaging across an edge invents a surface).
std::vector<float> HalveDepth(const std::vector<float>& z, int width, int height) {
  const int w = width / 2, h = height / 2;
  std::vector<float> out(static_cast<std::size_t>(w) * h, kNaN);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      float lo = std::numeric_limits<float>::max(), hi = 0.0f, sum = 0.0f;
      int n = 0;
      for (int dv = 0; dv < 2; ++dv) {
        for (int du = 0; du < 2; ++du) {
          const float d = z[static_cast<std::size_t>(2 * v + dv) * width + (2 * u + du)];
          if (std::isnan(d)) continue;
          lo = std::min(lo, d);
          hi = std::max(hi, d);
          sum += d;
          ++n;
        }
      }
      if (n > 0 && SameSurface(lo, hi))
        out[static_cast<std::size_t>(v) * w + u] = sum / static_cast<float>(n);
    }
  }
  return out;
}

PyramidLevel MakeLevel(const Pinhole& camera, const std::vector<float>& z) {
  PyramidLevel level;
  level.camera = camera;
  const int w = camera.width, h = camera.height;
  const Eigen::Vector3f none(kNaN, kNaN, kNaN);
  level.vertices.assign(z.size(), none);
  level.normals.assign(z.size(), none);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (!std::isnan(z[i])) level.vertices[i] = camera.BackProject(u, v, z[i]);
    }
  }
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float c = z[i];
      const float l = z[i - 1], r = z[i + 1], t = z[i - w], b = z[i + w];
      if (std::isnan(c) || std::isnan(l) || std::isnan(r) || std::isnan(t) || std::isnan(b))
        continue;
      if (!SameSurface(l, c) || !SameSurface(r, c) || !SameSurface(t, c) || !SameSurface(b, c))
        continue;
      Eigen::Vector3f n = (level.vertices[i + 1] - level.vertices[i - 1])
                              .cross(level.vertices[i + w] - level.vertices[i - w]);
      const float norm = n.norm();
      if (!(norm > 0.0f)) continue;
      n /= norm;
      if (n.dot(level.vertices[i]) > 0.0f) n = -n;  // towards the camera
      level.normals[i] = n;
      ++level.valid;
    }
  }
  return level;
}

// Grey levels in [0, 1]: the full image, then 2x2 means per level.
std::vector<float> GreyLevels(const RgbdFrame& frame) {
  std::vector<float> grey(frame.depth.size());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    const std::uint8_t* c = &frame.rgb[3 * i];
    grey[i] = (0.299f * c[0] + 0.587f * c[1] + 0.114f * c[2]) / 255.0f;
  }
  return grey;
}

std::vector<float> HalveGrey(const std::vector<float>& g, int width, int height) {
  const int w = width / 2, h = height / 2;
  std::vector<float> out(static_cast<std::size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t a = static_cast<std::size_t>(2 * v) * width + 2 * u;
      out[static_cast<std::size_t>(v) * w + u] =
          0.25f * (g[a] + g[a + 1] + g[a + width] + g[a + width + 1]);
    }
  }
  return out;
}

void SetIntensity(std::vector<float> grey, PyramidLevel* level) {
  const int w = level->camera.width, h = level->camera.height;
  level->grad_u.assign(grey.size(), 0.0f);
  level->grad_v.assign(grey.size(), 0.0f);
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      level->grad_u[i] = 0.5f * (grey[i + 1] - grey[i - 1]);
      level->grad_v[i] = 0.5f * (grey[i + w] - grey[i - w]);
    }
  }
  level->intensity = std::move(grey);
}

void DetectFeatures(const RgbdFrame& frame, const OdometryConfig& config, const PyramidLevel& full,
                    PreparedFrame* out) {
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  if (frame.rgb.empty() || config.max_features <= 0) return;
  // The frame's bytes are only read: cv::Mat wraps them without a copy.
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  cv::Ptr<cv::ORB> orb = cv::ORB::create(config.max_features, 1.2f, 8, 31, 0, 2,
                                         cv::ORB::HARRIS_SCORE, 31, config.fast_threshold);
  orb->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  std::vector<std::size_t> order(keypoints.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keypoints[a].response > keypoints[b].response;
  });
  std::vector<int> quick, all;
  for (std::size_t k : order) {
    const int u = static_cast<int>(std::lround(keypoints[k].pt.x));
    const int v = static_cast<int>(std::lround(keypoints[k].pt.y));
    if (u < 0 || v < 0 || u >= w || v >= h) continue;
    const std::size_t i = static_cast<std::size_t>(v) * w + u;
    const float z = full.vertices[i].z();
    if (std::isnan(z)) continue;
    const Eigen::Vector3f p = full.camera.BackProject(keypoints[k].pt.x, keypoints[k].pt.y, z);
    out->all.points.push_back(p);
    all.push_back(static_cast<int>(k));
    // A keypoint sits on an intensity edge, often a depth edge too, where its
    // depth may be the background's: the quick set takes only those with a
    // normal (no depth edge under them).
    if (full.Valid(static_cast<int>(i)) && static_cast<int>(quick.size()) < config.quick_features) {
      out->quick.points.push_back(p);
      quick.push_back(static_cast<int>(k));
    }
  }
  auto copy_rows = [&](const std::vector<int>& rows, cv::Mat* to) {
    to->create(static_cast<int>(rows.size()), descriptors.cols, descriptors.type());
    for (std::size_t r = 0; r < rows.size(); ++r)
      descriptors.row(rows[r]).copyTo(to->row(static_cast<int>(r)));
  };
  copy_rows(quick, &out->quick.descriptors);
  copy_rows(all, &out->all.descriptors);
}

}  // namespace

Pinhole Pinhole::HalfSize() const {
  // Pixel centres: u_half = (u + 0.5) / 2 - 0.5.
  return {width / 2, height / 2, fx / 2, fy / 2, (cx + 0.5) / 2 - 0.5, (cy + 0.5) / 2 - 0.5};
}

std::shared_ptr<const PreparedFrame> Prepare(const RgbdFrame& frame, const OdometryConfig& config) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(std::max(k.width, 0)) *
                             static_cast<std::size_t>(std::max(k.height, 0));
  if (k.width <= 0 || k.height <= 0 || k.fx == 0.0 || k.fy == 0.0 || !std::isfinite(k.fx) ||
      !std::isfinite(k.fy))
    throw std::invalid_argument("rgbd: degenerate intrinsics");
  if (frame.depth.size() != pixels)
    throw std::invalid_argument("rgbd: depth image does not match the intrinsics' size");
  if (!frame.rgb.empty() && frame.rgb.size() != pixels * 3)
    throw std::invalid_argument("rgbd: colour image does not match the intrinsics' size");
  if (!(frame.depth_scale > 0.0)) throw std::invalid_argument("rgbd: depth scale must be positive");

  auto out = std::make_shared<PreparedFrame>();
  Pinhole camera{k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  std::vector<float> z = DepthInMetres(frame, config);
  std::vector<float> grey;
  if (!frame.rgb.empty()) grey = GreyLevels(frame);
  for (int l = 0; l < std::max(config.pyramid_levels, 1); ++l) {
    if (l > 0) {
      if (camera.width < 16 || camera.height < 16) break;
      z = HalveDepth(z, camera.width, camera.height);
      if (!grey.empty()) grey = HalveGrey(grey, camera.width, camera.height);
      camera = camera.HalfSize();
    }
    out->levels.push_back(MakeLevel(camera, z));
    if (!grey.empty()) SetIntensity(grey, &out->levels.back());
  }
  DetectFeatures(frame, config, out->levels[0], out.get());
  return out;
}

}  // namespace classmate::rgbd
