#pragma once
// The detector's boxes joined with geometry (seed 001's fused + SSOD): each
// box is lifted into the map with the frame's depth (a low percentile of the
// depths inside its central part: the object, not the wall behind it; with
// no depth there, where its bottom edge meets the floor) and labels the
// geometric obstacles it matches: those whose projected box overlaps it, or
// whose footprint holds its lifted centre. A box that matches nothing
// becomes an obstacle of its own (the detector saw what geometry missed).

#include <Eigen/Geometry>
#include <vector>

#include "engine/common/sensor_data.h"
#include "engine/perception/obstacle.h"
#include "engine/perception/yolo_detector.h"

namespace classmate::perception {

struct FusionConfig {
  float min_iou = 0.3f;           ///< projected geometric box against the detector's
  double match_distance = 0.3;    ///< m, lifted centre to a geometric footprint
  double depth_percentile = 0.3;  ///< of the depths in the box's centre
  int min_depth_pixels = 6;
  double max_range = 6.0;           ///< m: farther lifts are dropped
  float new_obstacle_score = 0.5f;  ///< a box that matches no geometry must score this much
};

/// A detection's box in the map, or false when it cannot be placed.
bool LiftDetection(const ImageDetection& detection, const Eigen::Isometry3d& map_from_camera,
                   const RgbdFrame& frame, const FusionConfig& config, Obstacle* out);

/// Geometric obstacles labelled by the detections, plus the detections that
/// matched none (score >= new_obstacle_score).
std::vector<Obstacle> FuseDetections(const std::vector<Obstacle>& geometric,
                                     const std::vector<ImageDetection>& detections,
                                     const Eigen::Isometry3d& map_from_camera,
                                     const RgbdFrame& frame, const FusionConfig& config = {});

/// A map box projected into the image (the rectangle around its corners in
/// front of the camera), or false when none is in front.
bool ProjectBox(const Obstacle& o, const Eigen::Isometry3d& map_from_camera,
                const CameraIntrinsics& k, ImageBox* out);

}  // namespace classmate::perception
