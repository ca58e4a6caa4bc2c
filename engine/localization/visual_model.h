#pragma once
// Seed 000's visual observation probability V = prod_n (V1 * V2) over the
// feature points of a frame matched to the landmark map:
//   V1 — projection error: the landmark projected through the particle's
//        camera pose lands e pixels from the feature; V1 = exp(-e^2 / 2 sigma^2);
//   V2 — matching confidence of the descriptor match, from Lowe's ratio:
//        V2 = 1 - d_best / d_second (0 for an ambiguous match, -> 1 for a distinctive one).
// Taken literally, V2 is the same for every particle and cancels when the
// weights are normalised, and one wrong match (V1 ~ 0) zeroes every
// particle. We keep both factors and read V2 as the probability that the
// match is right: each feature contributes V2 V1 + (1 - V2) f + f0, a
// mixture of "right, and this far off" and "wrong, anywhere" (f, f0 small
// constants), so wrong matches cost a particle little and confident ones
// decide. The features of one frame are tempered by `exponent`, as the beams.
//
// Matching is guided when the filter knows roughly where it is: landmarks
// near the estimate are projected through it and each feature is compared
// only with those within `guide_radius` pixels; without an estimate every
// landmark is a candidate (global localization), and such matches count
// for less (`unguided_exponent`).

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/localization/visual_landmarks.h"

namespace classmate::localization {

struct VisualModelParams {
  double pixel_sigma = 3.0;   ///< px, V1's spread
  double wrong_match = 0.05;  ///< f: a wrong match's factor
  double floor = 0.01;        ///< f0: keeps every factor above zero
  double exponent = 0.5;
  /// Unguided matches (no estimate) are mostly wrong in a room of repeated
  /// textures: they count this much instead.
  double unguided_exponent = 0.1;
  /// Unguided, a feature is compared with this many landmarks at most: the
  /// most often seen (the cost of a global match stays bounded in a big room).
  int unguided_candidates = 3000;
  int max_hamming = 64;        ///< a match no further than this ...
  double ratio = 0.8;          ///< ... and better than this share of the second best
  double search_radius = 6.0;  ///< m around the camera for candidates (guided)
  double guide_radius = 40.0;  ///< px (guided)
  int max_matches = 150;       ///< the most confident kept
};

struct VisualMatch {
  Eigen::Vector3d landmark;  ///< map frame
  Eigen::Vector2d pixel;
  double confidence = 0.0;  ///< V2
};

class VisualModel {
 public:
  /// @throws std::invalid_argument without a map.
  VisualModel(std::shared_ptr<const LandmarkMap> map, const Eigen::Isometry3d& base_from_camera,
              const VisualModelParams& params = {});

  /// The frame's features matched to the landmarks, guided by `estimate`
  /// (map_from_base) when there is one.
  std::vector<VisualMatch> Match(const FrameFeatures& features,
                                 const std::optional<Rigid2>& estimate) const;
  double V1(double pixel_error) const;
  /// log V for a particle at `map_from_base`; `guided`: the matches came
  /// from Match() with an estimate.
  double LogLikelihood(const Rigid2& map_from_base, const std::vector<VisualMatch>& matches,
                       const CameraIntrinsics& intrinsics, bool guided = true) const;
  const VisualModelParams& params() const { return p_; }
  const LandmarkMap& map() const { return *map_; }
  const Eigen::Isometry3d& base_from_camera() const { return base_from_camera_; }
  void SetBaseFromCamera(const Eigen::Isometry3d& base_from_camera) {
    base_from_camera_ = base_from_camera;
  }

 private:
  std::shared_ptr<const LandmarkMap> map_;
  std::vector<int> unguided_;  ///< the landmarks unguided matching compares with
  Eigen::Isometry3d base_from_camera_;
  VisualModelParams p_;
};

}  // namespace classmate::localization
