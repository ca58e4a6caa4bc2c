#include "engine/localization/visual_landmarks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace classmate::localization {
namespace {

std::uint64_t Key3(std::int64_t i, std::int64_t j, std::int64_t k) {
  return (static_cast<std::uint64_t>(i & 0x1fffff) << 42) |
         (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
         static_cast<std::uint64_t>(k & 0x1fffff);
}

std::int64_t Floor(double v, double cell) {
  return static_cast<std::int64_t>(std::floor(v / cell));
}

int Nibble(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

constexpr char kHeader[] = "classmate-landmarks 1";

}  // namespace

FrameFeatures ExtractFeatures(const RgbdFrame& frame, const FeatureOptions& options) {
  FrameFeatures out;
  out.stamp = frame.stamp;
  out.intrinsics = frame.intrinsics;
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  if (w <= 0 || h <= 0 ||
      frame.rgb.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3) {
    return out;
  }
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  // Small images: a smaller edge margin and patch, so features reach the borders.
  const int patch = std::max(15, std::min(31, std::min(w, h) / 8));
  cv::Ptr<cv::ORB> orb =
      cv::ORB::create(options.max_features, 1.2f, 6, patch, 0, 2, cv::ORB::HARRIS_SCORE, patch);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  orb->detectAndCompute(grey, cv::noArray(), keypoints, descriptors);
  const bool has_depth =
      frame.depth.size() == static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 0; k < keypoints.size(); ++k) {
    const cv::Point2f& pt = keypoints[k].pt;
    const int u = std::clamp(static_cast<int>(std::lround(pt.x)), 0, w - 1);
    const int v = std::clamp(static_cast<int>(std::lround(pt.y)), 0, h - 1);
    Eigen::Vector3f point(nan, nan, nan);
    if (has_depth) {
      const std::uint16_t raw =
          frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
                      static_cast<std::size_t>(u)];
      const double z = raw / frame.depth_scale;
      if (raw != 0 && z >= options.min_depth && z <= options.max_depth) {
        const CameraIntrinsics& c = frame.intrinsics;
        point =
            Eigen::Vector3f(static_cast<float>((pt.x - c.cx) * z / c.fx),
                            static_cast<float>((pt.y - c.cy) * z / c.fy), static_cast<float>(z));
      }
    }
    Descriptor d{};
    std::copy(descriptors.ptr<std::uint8_t>(static_cast<int>(k)),
              descriptors.ptr<std::uint8_t>(static_cast<int>(k)) + 32, d.begin());
    out.pixels.emplace_back(pt.x, pt.y);
    out.points.push_back(point);
    out.descriptors.push_back(d);
  }
  return out;
}

LandmarkMap::LandmarkMap(const LandmarkMapOptions& options) : options_(options) {
  if (!(options_.merge_radius > 0.0))
    throw std::invalid_argument("LandmarkMap: merge_radius must be positive");
}

std::uint64_t LandmarkMap::CellKey(const Eigen::Vector2d& p) const {
  return Key3(Floor(p.x(), cell_), Floor(p.y(), cell_), 0);
}

void LandmarkMap::Index(int landmark) {
  const Eigen::Vector3f& p = landmarks_[static_cast<std::size_t>(landmark)].position;
  coarse_[CellKey(p.head<2>().cast<double>())].push_back(landmark);
}

void LandmarkMap::AddFrame(const FrameFeatures& features,
                           const Eigen::Isometry3d& map_from_camera) {
  const double r = options_.merge_radius;
  for (std::size_t k = 0; k < features.size(); ++k) {
    if (!std::isfinite(features.points[k].z())) continue;
    const Eigen::Vector3d p = map_from_camera * features.points[k].cast<double>();
    const std::int64_t i = Floor(p.x(), r), j = Floor(p.y(), r), l = Floor(p.z(), r);
    int best = -1, best_distance = options_.merge_distance + 1;
    for (std::int64_t di = -1; di <= 1; ++di) {
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        for (std::int64_t dl = -1; dl <= 1; ++dl) {
          const auto it = fine_.find(Key3(i + di, j + dj, l + dl));
          if (it == fine_.end()) continue;
          for (int m : it->second) {
            const Landmark& lm = landmarks_[static_cast<std::size_t>(m)];
            if ((lm.position.cast<double>() - p).norm() > r) continue;
            const int d = Hamming(lm.descriptor, features.descriptors[k]);
            if (d < best_distance) best = m, best_distance = d;
          }
        }
      }
    }
    if (best >= 0) {
      Landmark& lm = landmarks_[static_cast<std::size_t>(best)];
      sums_[static_cast<std::size_t>(best)] += p;
      ++lm.observations;
      lm.position = (sums_[static_cast<std::size_t>(best)] / lm.observations).cast<float>();
      continue;
    }
    Landmark lm;
    lm.position = p.cast<float>();
    lm.descriptor = features.descriptors[k];
    lm.observations = 1;
    landmarks_.push_back(lm);
    sums_.push_back(p);
    fine_[Key3(i, j, l)].push_back(static_cast<int>(landmarks_.size()) - 1);
  }
}

void LandmarkMap::AddLandmarks(const std::vector<Landmark>& landmarks) {
  const double r = options_.merge_radius;
  for (const Landmark& lm : landmarks) {
    const Eigen::Vector3d p = lm.position.cast<double>();
    landmarks_.push_back(lm);
    landmarks_.back().observations = std::max(1, lm.observations);
    sums_.push_back(p * landmarks_.back().observations);
    fine_[Key3(Floor(p.x(), r), Floor(p.y(), r), Floor(p.z(), r))].push_back(
        static_cast<int>(landmarks_.size()) - 1);
  }
}

void LandmarkMap::Finish() {
  std::vector<Landmark> kept;
  for (const Landmark& lm : landmarks_) {
    if (lm.observations >= options_.min_observations) kept.push_back(lm);
  }
  landmarks_ = std::move(kept);
  sums_.clear();
  fine_.clear();
  coarse_.clear();
  for (std::size_t m = 0; m < landmarks_.size(); ++m) Index(static_cast<int>(m));
}

std::vector<int> LandmarkMap::Near(const Eigen::Vector2d& centre, double radius) const {
  std::vector<int> out;
  const std::int64_t i0 = Floor(centre.x() - radius, cell_), i1 = Floor(centre.x() + radius, cell_);
  const std::int64_t j0 = Floor(centre.y() - radius, cell_), j1 = Floor(centre.y() + radius, cell_);
  for (std::int64_t i = i0; i <= i1; ++i) {
    for (std::int64_t j = j0; j <= j1; ++j) {
      const auto it = coarse_.find(Key3(i, j, 0));
      if (it == coarse_.end()) continue;
      for (int m : it->second) {
        if ((landmarks_[static_cast<std::size_t>(m)].position.head<2>().cast<double>() - centre)
                .norm() <= radius) {
          out.push_back(m);
        }
      }
    }
  }
  return out;
}

std::string LandmarkMap::ToText() const {
  std::ostringstream out;
  out << kHeader << ' ' << landmarks_.size() << '\n';
  char hex[65];
  for (const Landmark& lm : landmarks_) {
    for (int k = 0; k < 32; ++k)
      std::snprintf(hex + 2 * k, 3, "%02x", lm.descriptor[static_cast<std::size_t>(k)]);
    char line[160];
    std::snprintf(line, sizeof line, "%.4f %.4f %.4f %d %s\n", lm.position.x(), lm.position.y(),
                  lm.position.z(), lm.observations, hex);
    out << line;
  }
  return out.str();
}

LandmarkMap LandmarkMap::FromText(const std::string& text) {
  std::istringstream in(text);
  std::string magic, version;
  std::size_t count = 0;
  if (!(in >> magic >> version >> count) || magic + " " + version != kHeader) {
    throw std::runtime_error("not a classmate landmark map (expected \"" + std::string(kHeader) +
                             "\")");
  }
  LandmarkMap map;
  map.landmarks_.reserve(count);
  for (std::size_t n = 0; n < count; ++n) {
    Landmark lm;
    std::string hex;
    if (!(in >> lm.position.x() >> lm.position.y() >> lm.position.z() >> lm.observations >> hex) ||
        hex.size() != 64) {
      throw std::runtime_error("landmark map cut short or malformed at landmark " +
                               std::to_string(n + 1) + " of " + std::to_string(count));
    }
    for (std::size_t k = 0; k < 32; ++k) {
      const int hi = Nibble(hex[2 * k]), lo = Nibble(hex[2 * k + 1]);
      if (hi < 0 || lo < 0)
        throw std::runtime_error("landmark " + std::to_string(n + 1) +
                                 ": a descriptor that is not hex");
      lm.descriptor[k] = static_cast<std::uint8_t>(16 * hi + lo);
    }
    map.landmarks_.push_back(lm);
  }
  for (std::size_t m = 0; m < map.landmarks_.size(); ++m) map.Index(static_cast<int>(m));
  return map;
}

}  // namespace classmate::localization
