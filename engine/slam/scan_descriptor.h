#pragma once
// A place signature of a scan for global loop-closure search: the
// distribution of distances between pairs of its points (Osada et al.'s D2
// shape distribution) and the distribution of their ranges from the sensor.
// Both are invariant to the robot's heading, so a place revisited after the
// local SLAM frame has drifted or turned (beyond any search window) still
// looks alike; cheap enough to compare a new node with every node of the map.

#include <array>

#include "engine/slam/submap.h"

namespace classmate::slam {

struct ScanDescriptor {
  static constexpr int kPairBins = 32;   ///< pairwise distance, 0..16 m
  static constexpr int kRangeBins = 16;  ///< range, 0..16 m
  std::array<float, kPairBins + kRangeBins> bins{};  ///< each part sums to 1
  int points = 0;
};

/// `points` in the base frame, `origin` the sensor's position in it.
ScanDescriptor ComputeScanDescriptor(const PointCloud& points, const Eigen::Vector2d& origin);

/// Distance between two signatures (half the L1 distance of each part,
/// averaged): 0 identical, 1 disjoint.
double DescriptorDistance(const ScanDescriptor& a, const ScanDescriptor& b);

}  // namespace classmate::slam
