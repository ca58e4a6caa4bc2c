#include "engine/localization/visual_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace classmate::localization {
namespace {

Eigen::Isometry3d CameraInMap(const Rigid2& map_from_base,
                              const Eigen::Isometry3d& base_from_camera) {
  return Lift(map_from_base) * base_from_camera;
}

// Where a map point lands in the image of a camera at camera_from_map; false behind it.
bool Project(const Eigen::Isometry3d& camera_from_map, const CameraIntrinsics& c,
             const Eigen::Vector3d& p, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d q = camera_from_map * p;
  if (q.z() < 0.1) return false;
  *pixel = {c.fx * q.x() / q.z() + c.cx, c.fy * q.y() / q.z() + c.cy};
  return true;
}

}  // namespace

VisualModel::VisualModel(std::shared_ptr<const LandmarkMap> map,
                         const Eigen::Isometry3d& base_from_camera, const VisualModelParams& params)
    : map_(std::move(map)), base_from_camera_(base_from_camera), p_(params) {
  if (!map_) throw std::invalid_argument("VisualModel: no landmark map");
  const std::vector<Landmark>& landmarks = map_->landmarks();
  unguided_.resize(landmarks.size());
  for (std::size_t m = 0; m < landmarks.size(); ++m) unguided_[m] = static_cast<int>(m);
  const std::size_t keep =
      std::min(unguided_.size(), static_cast<std::size_t>(std::max(0, p_.unguided_candidates)));
  std::partial_sort(unguided_.begin(), unguided_.begin() + static_cast<std::ptrdiff_t>(keep),
                    unguided_.end(), [&](int a, int b) {
                      return landmarks[static_cast<std::size_t>(a)].observations >
                             landmarks[static_cast<std::size_t>(b)].observations;
                    });
  unguided_.resize(keep);
}

double VisualModel::V1(double pixel_error) const {
  const double e = pixel_error / p_.pixel_sigma;
  return std::exp(-0.5 * e * e);
}

std::vector<VisualMatch> VisualModel::Match(const FrameFeatures& features,
                                            const std::optional<Rigid2>& estimate) const {
  const std::vector<Landmark>& landmarks = map_->landmarks();
  const CameraIntrinsics& c = features.intrinsics;
  // Candidates: every landmark, or those that project into the image near
  // the estimate (with their projections).
  std::vector<int> candidates;
  std::vector<Eigen::Vector2d> projected;
  if (estimate) {
    const Eigen::Isometry3d camera_from_map = CameraInMap(*estimate, base_from_camera_).inverse();
    const Eigen::Vector3d eye = CameraInMap(*estimate, base_from_camera_).translation();
    const double margin = p_.guide_radius;
    for (int m : map_->Near(eye.head<2>(), p_.search_radius)) {
      Eigen::Vector2d px;
      if (!Project(camera_from_map, c,
                   landmarks[static_cast<std::size_t>(m)].position.cast<double>(), &px))
        continue;
      if (px.x() < -margin || px.y() < -margin || px.x() > c.width + margin ||
          px.y() > c.height + margin)
        continue;
      candidates.push_back(m);
      projected.push_back(px);
    }
  } else {
    candidates = unguided_;
  }
  std::vector<VisualMatch> matches;
  const double guide_sq = p_.guide_radius * p_.guide_radius;
  for (std::size_t k = 0; k < features.size(); ++k) {
    int best = -1, d1 = 257, d2 = 257;
    for (std::size_t n = 0; n < candidates.size(); ++n) {
      if (estimate && (projected[n] - features.pixels[k].cast<double>()).squaredNorm() > guide_sq)
        continue;
      const int d = Hamming(landmarks[static_cast<std::size_t>(candidates[n])].descriptor,
                            features.descriptors[k]);
      if (d < d1) {
        d2 = d1, d1 = d, best = candidates[n];
      } else if (d < d2) {
        d2 = d;
      }
    }
    if (best < 0 || d1 > p_.max_hamming || d1 >= p_.ratio * std::min(d2, p_.max_hamming + 1))
      continue;
    VisualMatch match;
    match.landmark = landmarks[static_cast<std::size_t>(best)].position.cast<double>();
    match.pixel = features.pixels[k].cast<double>();
    match.confidence =
        std::clamp(1.0 - static_cast<double>(d1) / std::min(d2, p_.max_hamming + 1), 0.0, 1.0);
    matches.push_back(match);
  }
  if (static_cast<int>(matches.size()) > p_.max_matches) {
    std::nth_element(
        matches.begin(), matches.begin() + p_.max_matches, matches.end(),
        [](const VisualMatch& a, const VisualMatch& b) { return a.confidence > b.confidence; });
    matches.resize(static_cast<std::size_t>(p_.max_matches));
  }
  return matches;
}

double VisualModel::LogLikelihood(const Rigid2& map_from_base,
                                  const std::vector<VisualMatch>& matches,
                                  const CameraIntrinsics& intrinsics, bool guided) const {
  const Eigen::Isometry3d camera_from_map = CameraInMap(map_from_base, base_from_camera_).inverse();
  double sum = 0.0;
  for (const VisualMatch& m : matches) {
    Eigen::Vector2d px;
    const double v1 =
        Project(camera_from_map, intrinsics, m.landmark, &px) ? V1((px - m.pixel).norm()) : 0.0;
    const double v2 = m.confidence;
    sum += std::log(v2 * v1 + (1.0 - v2) * p_.wrong_match + p_.floor);
  }
  return (guided ? p_.exponent : p_.unguided_exponent) * sum;
}

}  // namespace classmate::localization
