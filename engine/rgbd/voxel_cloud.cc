// VoxelCloud: a hash of voxel keys (21 bits per axis, +-20 km at 2 cm) to
// running sums.

#include "engine/rgbd/voxel_cloud.h"

#include <algorithm>
#include <cmath>

namespace classmate::rgbd {
namespace {

constexpr std::int64_t kHalfRange = 1 << 20;  // 21 bits per axis

bool Key(const Eigen::Vector3d& p, double voxel, std::uint64_t* key) {
  std::uint64_t k = 0;
  for (int a = 0; a < 3; ++a) {
    const double c = std::floor(p[a] / voxel);
    if (!(c > -kHalfRange && c < kHalfRange)) return false;  // also NaN
    k = (k << 21) | static_cast<std::uint64_t>(static_cast<std::int64_t>(c) + kHalfRange);
  }
  *key = k;
  return true;
}

}  // namespace

void VoxelCloud::AddFrame(const RgbdFrame& frame, const Eigen::Isometry3d& map_from_camera,
                          const std::vector<ExcludedDisc>& exclude) {
  const CameraIntrinsics& k = frame.intrinsics;
  const std::size_t pixels = static_cast<std::size_t>(std::max(0, k.width)) *
                             static_cast<std::size_t>(std::max(0, k.height));
  if (k.fx == 0.0 || k.fy == 0.0 || frame.depth.size() != pixels || !(frame.depth_scale > 0.0))
    return;
  const bool colour = frame.rgb.size() == 3 * pixels;
  const int stride = std::max(1, config_.stride);
  for (int v = 0; v < k.height; v += stride) {
    for (int u = 0; u < k.width; u += stride) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                            static_cast<std::size_t>(u);
      if (frame.depth[i] == 0) continue;
      const double z = frame.depth[i] / frame.depth_scale;
      if (z < config_.min_depth || z > config_.max_depth) continue;
      const Eigen::Vector3d p =
          map_from_camera * Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z);
      const bool excluded = std::any_of(exclude.begin(), exclude.end(), [&](const ExcludedDisc& d) {
        return (p.head<2>() - d.center).squaredNorm() <= d.radius * d.radius;
      });
      if (excluded) continue;
      Accumulate(p, colour ? frame.rgb[3 * i] : 160, colour ? frame.rgb[3 * i + 1] : 160,
                 colour ? frame.rgb[3 * i + 2] : 160);
    }
  }
}

void VoxelCloud::Accumulate(const Eigen::Vector3d& p, std::uint32_t r, std::uint32_t g, std::uint32_t b) {
  std::uint64_t key = 0;
  if (!Key(p, config_.voxel, &key)) return;
  auto it = voxels_.find(key);
  if (it == voxels_.end()) {
    if (voxels_.size() >= config_.max_voxels) {
      ++dropped_;
      return;
    }
    it = voxels_.emplace(key, Sum{}).first;
  }
  Sum& s = it->second;
  s.x += static_cast<float>(p.x()), s.y += static_cast<float>(p.y()), s.z += static_cast<float>(p.z());
  s.r += r, s.g += g, s.b += b;
  ++s.n;
}

void VoxelCloud::AddPoints(const std::vector<ColouredPoint>& points, const Eigen::Isometry3d& map_from_points) {
  for (const ColouredPoint& q : points) Accumulate(map_from_points * q.xyz.cast<double>(), q.r, q.g, q.b);
}

void VoxelCloud::RemovePoints(const std::vector<ColouredPoint>& points, const Eigen::Isometry3d& map_from_points) {
  for (const ColouredPoint& q : points) {
    const Eigen::Vector3d p = map_from_points * q.xyz.cast<double>();
    std::uint64_t key = 0;
    if (!Key(p, config_.voxel, &key)) continue;
    const auto it = voxels_.find(key);
    if (it == voxels_.end()) continue;
    Sum& s = it->second;
    if (s.n <= 1) {
      voxels_.erase(it);
      continue;
    }
    s.x -= static_cast<float>(p.x()), s.y -= static_cast<float>(p.y()), s.z -= static_cast<float>(p.z());
    s.r -= std::min(s.r, static_cast<std::uint32_t>(q.r)), s.g -= std::min(s.g, static_cast<std::uint32_t>(q.g));
    s.b -= std::min(s.b, static_cast<std::uint32_t>(q.b));
    --s.n;
  }
}

std::size_t VoxelCloud::CountNew(const std::vector<ColouredPoint>& points,
                                 const Eigen::Isometry3d& map_from_points) const {
  std::size_t n = 0;
  for (const ColouredPoint& q : points) {
    std::uint64_t key = 0;
    if (Key(map_from_points * q.xyz.cast<double>(), config_.voxel, &key) && voxels_.count(key) == 0) ++n;
  }
  return n;
}

std::vector<ColouredPoint> VoxelCloud::Points() const {
  std::vector<std::uint64_t> keys;
  keys.reserve(voxels_.size());
  for (const auto& entry : voxels_) keys.push_back(entry.first);
  std::sort(keys.begin(), keys.end());
  std::vector<ColouredPoint> out;
  out.reserve(voxels_.size());
  for (const std::uint64_t key : keys) {
    const Sum& s = voxels_.at(key);
    const float n = static_cast<float>(s.n);
    out.push_back({Eigen::Vector3f(s.x / n, s.y / n, s.z / n), static_cast<std::uint8_t>(s.r / s.n),
                   static_cast<std::uint8_t>(s.g / s.n), static_cast<std::uint8_t>(s.b / s.n)});
  }
  return out;
}

}  // namespace classmate::rgbd
