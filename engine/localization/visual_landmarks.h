#pragma once
// The visual map seed 000's model V matches against: ORB features with 3D
// positions in the map frame, built while mapping from the RGB-D frames at
// the poses SLAM gave them. A feature seen again near where a landmark
// already is, with a similar descriptor, strengthens that landmark; one seen
// in a single frame (a child walking by, a reflection) is dropped when the
// map is finished.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/common/sensor_data.h"

namespace classmate::localization {

using Descriptor = std::array<std::uint8_t, 32>;  ///< ORB, 256 bits

inline int Hamming(const Descriptor& a, const Descriptor& b) {
  int d = 0;
  for (std::size_t k = 0; k < 32; k += 8) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, a.data() + k, 8);
    std::memcpy(&y, b.data() + k, 8);
    d += __builtin_popcountll(x ^ y);
  }
  return d;
}

/// ORB features of one frame: pixel, descriptor, and the point in the
/// optical frame where the depth has one (NaN otherwise).
struct FrameFeatures {
  double stamp = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<Eigen::Vector2f> pixels;
  std::vector<Eigen::Vector3f> points;
  std::vector<Descriptor> descriptors;
  std::size_t size() const { return pixels.size(); }
};

struct FeatureOptions {
  int max_features = 500;
  double min_depth = 0.3, max_depth = 5.0;  ///< m: points outside read NaN
};

/// ORB (OpenCV) on the frame's grey image, depth looked up at each keypoint.
FrameFeatures ExtractFeatures(const RgbdFrame& frame, const FeatureOptions& options = {});

struct Landmark {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< map frame, z up from the floor
  Descriptor descriptor{};
  int observations = 0;
};

struct LandmarkMapOptions {
  double merge_radius = 0.05;  ///< m: a feature this near a landmark ...
  int merge_distance = 50;     ///< ... and this similar (Hamming) is the same landmark
  int min_observations = 2;    ///< kept when Finish()ed
};

class LandmarkMap {
 public:
  explicit LandmarkMap(const LandmarkMapOptions& options = {});

  /// A frame's features with depth, placed by `map_from_camera`.
  void AddFrame(const FrameFeatures& features, const Eigen::Isometry3d& map_from_camera);
  /// Landmarks of a finished map (a saved map being continued): features
  /// added afterwards that match one strengthen it, as if it were built here.
  void AddLandmarks(const std::vector<Landmark>& landmarks);
  /// Drops landmarks seen fewer than min_observations times.
  void Finish();
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  std::size_t size() const { return landmarks_.size(); }
  /// Indices of the landmarks within `radius` of `centre` in the plane.
  std::vector<int> Near(const Eigen::Vector2d& centre, double radius) const;

  /// A text file: a header line, then "x y z observations hex-descriptor" per landmark.
  std::string ToText() const;
  /// @throws std::runtime_error for text that is not a landmark map, or is cut short.
  static LandmarkMap FromText(const std::string& text);

 private:
  std::uint64_t CellKey(const Eigen::Vector2d& p) const;
  void Index(int landmark);

  LandmarkMapOptions options_;
  double cell_ = 0.5;  ///< m, the plane index's cells
  std::vector<Landmark> landmarks_;
  std::vector<Eigen::Vector3d> sums_;                         ///< position sums while building
  std::unordered_map<std::uint64_t, std::vector<int>> fine_;  ///< merge lookup, merge_radius cells
  std::unordered_map<std::uint64_t, std::vector<int>> coarse_;  ///< Near(), cell_ cells
};

}  // namespace classmate::localization
