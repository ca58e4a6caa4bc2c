#include "engine/slam/scan_descriptor.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {
namespace {

constexpr double kMaxDistance = 16.0;
constexpr std::size_t kMaxPoints = 160;  // pairs grow with the square

}  // namespace

ScanDescriptor ComputeScanDescriptor(const PointCloud& points, const Eigen::Vector2d& origin) {
  ScanDescriptor d;
  // An even subsample keeps the cost bounded for dense scans.
  PointCloud sample;
  const std::size_t stride = (points.size() + kMaxPoints - 1) / kMaxPoints;
  for (std::size_t i = 0; i < points.size(); i += std::max<std::size_t>(1, stride)) sample.push_back(points[i]);
  d.points = static_cast<int>(sample.size());
  if (sample.size() < 2) return d;
  constexpr int kPair = ScanDescriptor::kPairBins, kRange = ScanDescriptor::kRangeBins;
  double pairs = 0.0, ranges = 0.0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    const double r = (sample[i] - origin).norm();
    if (r < kMaxDistance) {
      d.bins[static_cast<std::size_t>(kPair + static_cast<int>(r / kMaxDistance * kRange))] += 1.0f;
      ranges += 1.0;
    }
    for (std::size_t j = i + 1; j < sample.size(); ++j) {
      const double dist = (sample[i] - sample[j]).norm();
      if (dist >= kMaxDistance) continue;
      d.bins[static_cast<std::size_t>(dist / kMaxDistance * kPair)] += 1.0f;
      pairs += 1.0;
    }
  }
  for (int b = 0; b < kPair && pairs > 0; ++b) d.bins[static_cast<std::size_t>(b)] /= static_cast<float>(pairs);
  for (int b = kPair; b < kPair + kRange && ranges > 0; ++b) d.bins[static_cast<std::size_t>(b)] /= static_cast<float>(ranges);
  return d;
}

double DescriptorDistance(const ScanDescriptor& a, const ScanDescriptor& b) {
  double pair = 0.0, range = 0.0;
  for (int i = 0; i < ScanDescriptor::kPairBins; ++i) {
    pair += std::abs(a.bins[static_cast<std::size_t>(i)] - b.bins[static_cast<std::size_t>(i)]);
  }
  for (int i = ScanDescriptor::kPairBins; i < ScanDescriptor::kPairBins + ScanDescriptor::kRangeBins; ++i) {
    range += std::abs(a.bins[static_cast<std::size_t>(i)] - b.bins[static_cast<std::size_t>(i)]);
  }
  return 0.25 * (pair + range);
}

}  // namespace classmate::slam
