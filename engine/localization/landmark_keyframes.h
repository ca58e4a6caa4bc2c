#pragma once
// The visual landmarks of a map being built live (the console's mapping
// modes), for seed 000's fused localizer to match against later. While the
// robot maps, camera keyframes are kept as ORB features with depth, each
// hung on the SLAM graph node nearest it in time (as the live 3D map hangs
// its clouds, engine/cloud/live_cloud.h). The landmark map is built only
// when the map is exported or saved, from the nodes' optimised poses then,
// so a loop closure that moves the graph moves the landmarks with it.
//
// Memory is bounded: a frame becomes a keyframe only once the robot has
// moved `keyframe_distance` or turned `keyframe_angle_deg` since the last
// one (a landmark is then seen from a few places, not a hundred times from
// one), a keyframe keeps its features with depth only, and at most
// `max_keyframes` are kept (about 20 kB each); what does not fit is counted.
// People in view (the laser tracker's person-like tracks) are left out: a
// child standing still for a while must not become a landmark.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/localization/visual_landmarks.h"

namespace classmate::localization {

struct LandmarkKeyframesOptions {
  double keyframe_distance = 0.15;   ///< m the robot moves between keyframes ...
  double keyframe_angle_deg = 10.0;  ///< ... or turns
  std::size_t max_keyframes = 3000;
  FeatureOptions features;
  LandmarkMapOptions map;
};

/// One keyframe's features (with depth), where its camera was.
struct FeatureKeyframe {
  int anchor = -1;          ///< graph node it hangs on; -1: `placed` is final
  Rigid2 anchor_from_base;  ///< with anchor >= 0
  Rigid2 placed;            ///< map_from_base when it was kept (or fixed, anchor -1)
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> points;  ///< camera (optical) frame
  std::vector<Descriptor> descriptors;
};
using FeatureKeyframes = std::vector<std::shared_ptr<const FeatureKeyframe>>;

/// Where graph node `id` is now (map_from_base), if it still is.
using NodePoseLookup = std::function<std::optional<Rigid2>(int id)>;

struct LandmarkKeyframesStats {
  std::uint64_t frames_offered = 0;
  std::uint64_t frames_too_close = 0;  ///< the robot had not moved enough
  std::uint64_t frames_no_room = 0;    ///< max_keyframes reached
  std::uint64_t features_on_people = 0;
  int keyframes = 0;
};

/// A disc (map frame, m) whose features are left out: a person.
struct ExcludedArea {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

class LandmarkKeyframes {
 public:
  explicit LandmarkKeyframes(LandmarkKeyframesOptions options = {});

  /// Whether a frame seen from `map_from_base` would be kept (the robot has
  /// moved enough and there is room): extract its features only then.
  bool Wants(const Rigid2& map_from_base) const;
  /// Offers a frame: its features are extracted and kept if Wants(). The
  /// frame is hung on `anchor` (-1: none, `map_from_base` is final) whose
  /// pose is `map_from_anchor` now. True when it became a keyframe.
  bool Offer(const RgbdFrame& frame, const Eigen::Isometry3d& base_from_camera,
             const Rigid2& map_from_base, int anchor, const Rigid2& map_from_anchor,
             const std::vector<ExcludedArea>& exclude = {});
  /// The keyframes keep where `lookup` has their nodes now, hung on nothing
  /// (the graph is gone, its map frame stays).
  void Detach(const NodePoseLookup& lookup);
  void Clear();

  /// The keyframes so far (shared, immutable: cheap to hand to another thread).
  const FeatureKeyframes& keyframes() const { return keyframes_; }
  LandmarkKeyframesStats stats() const;
  const LandmarkKeyframesOptions& options() const { return options_; }

 private:
  LandmarkKeyframesOptions options_;
  FeatureKeyframes keyframes_;
  std::optional<Rigid2> last_;
  LandmarkKeyframesStats stats_;
};

/// The landmark map of `keyframes`, each placed where `lookup` has its node
/// now (a keyframe whose node is gone stays where it was kept), added to the
/// landmarks of `base` (a saved map being continued; may be null), finished.
LandmarkMap BuildLandmarkMap(const FeatureKeyframes& keyframes, const NodePoseLookup& lookup,
                             const LandmarkMap* base, const LandmarkMapOptions& options = {});

/// The landmark file that goes with a map file: STEM.landmarks beside
/// STEM.cmap / STEM.yaml.
std::string LandmarkFileFor(const std::string& map_path);
/// Writes `map` to `path` atomically. @throws std::runtime_error naming the file.
void SaveLandmarkFile(const LandmarkMap& map, const std::string& path);
/// nullptr when there is no such file. @throws std::runtime_error naming the
/// file when it is unreadable, foreign or cut short.
std::shared_ptr<const LandmarkMap> LoadLandmarkFile(const std::string& path);

}  // namespace classmate::localization
