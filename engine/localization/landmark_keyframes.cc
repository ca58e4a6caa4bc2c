#include "engine/localization/landmark_keyframes.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::localization {

LandmarkKeyframes::LandmarkKeyframes(LandmarkKeyframesOptions options) : options_(options) {
  if (!(options_.keyframe_distance >= 0.0) || !(options_.keyframe_angle_deg >= 0.0))
    throw std::invalid_argument("LandmarkKeyframes: keyframe distance and angle must be >= 0");
}

bool LandmarkKeyframes::Wants(const Rigid2& map_from_base) const {
  if (keyframes_.size() >= options_.max_keyframes) return false;
  if (!last_) return true;
  const Rigid2 moved = last_->inverse() * map_from_base;
  return std::hypot(moved.x, moved.y) >= options_.keyframe_distance ||
         std::abs(moved.theta) >= options_.keyframe_angle_deg * M_PI / 180.0;
}

bool LandmarkKeyframes::Offer(const RgbdFrame& frame, const Eigen::Isometry3d& base_from_camera,
                              const Rigid2& map_from_base, int anchor,
                              const Rigid2& map_from_anchor,
                              const std::vector<ExcludedArea>& exclude) {
  ++stats_.frames_offered;
  if (keyframes_.size() >= options_.max_keyframes) {
    ++stats_.frames_no_room;
    return false;
  }
  if (!Wants(map_from_base)) {
    ++stats_.frames_too_close;
    return false;
  }
  const FrameFeatures features = ExtractFeatures(frame, options_.features);
  auto k = std::make_shared<FeatureKeyframe>();
  k->anchor = anchor;
  k->anchor_from_base = map_from_anchor.inverse() * map_from_base;
  k->placed = map_from_base;
  k->base_from_camera = base_from_camera;
  const Eigen::Isometry3d map_from_camera = Lift(map_from_base) * base_from_camera;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const Eigen::Vector3f& p = features.points[i];
    if (!std::isfinite(p.z())) continue;
    const Eigen::Vector2d in_map = (map_from_camera * p.cast<double>()).head<2>();
    bool on_person = false;
    for (const ExcludedArea& a : exclude) on_person |= (in_map - a.center).norm() <= a.radius;
    if (on_person) {
      ++stats_.features_on_people;
      continue;
    }
    k->points.push_back(p);
    k->descriptors.push_back(features.descriptors[i]);
  }
  last_ = map_from_base;
  keyframes_.push_back(std::move(k));
  return true;
}

void LandmarkKeyframes::Detach(const NodePoseLookup& lookup) {
  for (std::shared_ptr<const FeatureKeyframe>& k : keyframes_) {
    if (k->anchor < 0) continue;
    auto fixed = std::make_shared<FeatureKeyframe>(*k);
    if (const std::optional<Rigid2> node = lookup(k->anchor))
      fixed->placed = *node * k->anchor_from_base;
    fixed->anchor = -1;
    k = std::move(fixed);
  }
}

void LandmarkKeyframes::Clear() {
  keyframes_.clear();
  last_.reset();
  stats_ = LandmarkKeyframesStats();
}

LandmarkKeyframesStats LandmarkKeyframes::stats() const {
  LandmarkKeyframesStats s = stats_;
  s.keyframes = static_cast<int>(keyframes_.size());
  return s;
}

LandmarkMap BuildLandmarkMap(const FeatureKeyframes& keyframes, const NodePoseLookup& lookup,
                             const LandmarkMap* base, const LandmarkMapOptions& options) {
  LandmarkMap map(options);
  if (base != nullptr) map.AddLandmarks(base->landmarks());
  for (const std::shared_ptr<const FeatureKeyframe>& k : keyframes) {
    Rigid2 map_from_base = k->placed;
    if (k->anchor >= 0) {
      if (const std::optional<Rigid2> node = lookup(k->anchor))
        map_from_base = *node * k->anchor_from_base;
    }
    FrameFeatures f;
    f.points = k->points;
    f.descriptors = k->descriptors;
    f.pixels.resize(k->points.size(), Eigen::Vector2f::Zero());  // not used for placing
    map.AddFrame(f, Lift(map_from_base) * k->base_from_camera);
  }
  map.Finish();
  return map;
}

std::string LandmarkFileFor(const std::string& map_path) {
  for (const char* ext : {".cmap", ".yaml", ".yml", ".landmarks"}) {
    const std::string e(ext);
    if (map_path.size() > e.size() &&
        map_path.compare(map_path.size() - e.size(), e.size(), e) == 0) {
      return map_path.substr(0, map_path.size() - e.size()) + ".landmarks";
    }
  }
  return map_path + ".landmarks";
}

void SaveLandmarkFile(const LandmarkMap& map, const std::string& path) {
  try {
    io::WriteFileAtomically(path, map.ToText());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": could not write the landmarks: " + e.what());
  }
}

std::shared_ptr<const LandmarkMap> LoadLandmarkFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return nullptr;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": could not be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": could not be read");
  try {
    return std::make_shared<const LandmarkMap>(LandmarkMap::FromText(text.str()));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace classmate::localization
