#pragma once
// The costmap's depth layer: what the RGB-D camera sees between the floor
// and the robot's body height and the LiDAR's plane does not hold — a table
// top above the laser, a chair seat, toys below it (docs/worlds.md: the
// laser passes under the one and over the other; the body does not).
//
// Marking: every `stride`-th pixel with a depth within `max_range` becomes a
// map point; one between `min_height` and `max_height` above the floor marks
// its cell (remembering the heights it held), unless it lies by a person the
// tracker follows. A cell whose points reach across the laser's plane is
// not the depth layer's: walls, legs and children are what the laser sees,
// and the obstacle layer clears them when they go (a child's depth marks,
// left behind out of view, once walled the robot in). Marks are kept when
// they leave the camera's view: a low toy disappears below the image as the
// robot comes close to it.
//
// Clearing: a marked cell in view whose point the camera now sees past, by
// `see_through_margin`, or along whose ray it sees the floor, in
// `clear_after` frames (a frame that sees the obstacle again restores it).
// One 2D ray cannot tell a table top from the floor under it (Nav2's voxel
// layer needs 3D for the same reason), so the laser never clears this layer.
// Plain data on the costmap's limits; not thread-safe.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::nav {

struct DepthConfig {
  double min_height = 0.04;  ///< m above the floor; lower is driven over (mats, books)
  double max_height = 0.7;   ///< m: the robot's body height; higher passes over it
  double max_range = 3.0;    ///< m along the optical axis (the D455's noise, 0.005 z^2, is 4.5 cm at 3 m)
  int stride = 4;            ///< every stride-th pixel in each direction
  double see_through_margin = 0.15;  ///< m beyond a marked point that the camera must see
  int clear_after = 2;       ///< frames running that see through a mark before it goes
  double laser_height = kLaserHeight;  ///< m: the LiDAR's plane (engine/common/rigid2.h)
  double laser_band = 0.05;  ///< m either side of it: a cell whose points span the band is the laser's
  /// The camera's depth noise, sigma = coefficient x z^2 (the D455's 2 % at
  /// 4 m); a point marks only if its height is beyond min_height (or below
  /// max_height) by `noise_sigmas` of what that noise moves it up or down:
  /// a 2 cm mat seen 3 m away otherwise marked its cells by noise alone.
  double depth_noise_coefficient = 0.005;  ///< 1/m
  double noise_sigmas = 3.0;
};

/// One marked cell, in the map: what the layer remembers of it.
struct DepthMark {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  ///< the cell's centre
  float z_lo = 0.0f, z_hi = 0.0f;                ///< heights its points held, m
};

/// How far beyond a tracked person's radius the depth layer leaves alone
/// (arms, a coat, the track's lag), as the navigator and `classmate eval
/// camera` apply it.
inline constexpr double kPersonDepthMargin = 0.2;  ///< m

/// A disc the depth layer leaves alone (a person the tracker follows).
struct DepthExclusion {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

class DepthObstacleLayer {
 public:
  explicit DepthObstacleLayer(DepthConfig config = {}) : config_(config) {}

  /// New limits (the static map's); marks are kept where the new grid covers them.
  void SetLimits(const MapLimits& limits);
  /// Clears what the frame sees through, then marks what it sees.
  /// `map_from_camera`: the optical frame (z forward, x right, y down) in the
  /// map, z up from the floor.
  void AddFrame(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame,
                const std::vector<DepthExclusion>& exclude = {});
  void Clear();
  /// The two halves of AddFrame's marking: the frame's points (every
  /// stride-th pixel) in the height band, in the frame `map_from_camera`
  /// maps to (z up from the floor) ...
  std::vector<Eigen::Vector3d> Points(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) const;
  /// ... and marking them, in the map (what spans the laser's plane left to the laser).
  void MarkPoints(const std::vector<Eigen::Vector3d>& points, const std::vector<DepthExclusion>& exclude = {});
  /// What the layer holds, to hand to another (a navigator that starts in a
  /// room the camera saw while it was mapped) ...
  std::vector<DepthMark> Marks() const;
  /// ... which takes it as if it had seen it: a mark in every cell holding
  /// one (heights merged with what is there), cleared as any other.
  void AddMarks(const std::vector<DepthMark>& marks);

  bool Marked(std::size_t index) const { return evidence_[index] > 0; }
  std::size_t CountMarked() const;
  const MapLimits& limits() const { return limits_; }
  const DepthConfig& config() const { return config_; }

 private:
  void ClearSeenThrough(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame);
  void Reset(std::size_t i);

  DepthConfig config_;
  MapLimits limits_;
  std::vector<std::uint8_t> evidence_;  // 0: no mark; clear_after + 1 when seen, minus one per see-through
  std::vector<float> z_lo_, z_hi_;      // heights the mark's points held, m
};

}  // namespace classmate::nav
