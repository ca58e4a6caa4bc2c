#pragma once
// One perception step per camera frame: the latest scan's laser clusters,
// the frame's depth clusters, both fused, the detector's boxes joined with
// them, and the tracker over the result, less what the static map already
// holds (mapped_structure.h) when there is a map. Every stage's output is
// kept in the step's result, so the experiment scores each modality and the
// views draw what they like. Plain data in and out; not thread-safe (the console
// runs it on its perception worker, the experiment inline).

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/perception/geometric_detector.h"
#include "engine/perception/mapped_structure.h"
#include "engine/perception/obstacle.h"
#include "engine/perception/recognition_fusion.h"
#include "engine/perception/tracker.h"
#include "engine/perception/yolo_detector.h"

namespace classmate::perception {

struct PipelineConfig {
  GeometryConfig geometry;
  FusionConfig fusion;
  TrackerConfig tracker;
  MappedStructureConfig mapped;
  double max_scan_age = 0.25;  ///< s: an older scan is not joined with a frame
};

struct PerceptionStep {
  double stamp = 0.0;
  std::vector<Obstacle> lidar;        ///< the latest scan's clusters
  std::vector<Obstacle> depth;        ///< the frame's depth clusters
  std::vector<Obstacle> fused;        ///< both
  std::vector<ImageDetection> boxes;  ///< the detector's, in the frame
  std::vector<Obstacle> recognised;   ///< fused, labelled, plus what only the detector saw
  std::vector<Obstacle> tracks;       ///< confirmed tracks of `recognised`
  int mapped_dropped = 0;             ///< of `recognised`, left out of tracking as mapped structure
  double detector_ms = 0.0, total_ms = 0.0;
};

class PerceptionPipeline {
 public:
  /// Without a detector the recognised stage is the fused one, unlabelled.
  explicit PerceptionPipeline(PipelineConfig config = {},
                              std::unique_ptr<YoloDetector> detector = nullptr);
  ~PerceptionPipeline();

  /// The static map (SLAM's) in the frame the poses are given in; null: none.
  void SetMap(std::shared_ptr<const OccupancyGrid> map) { map_ = std::move(map); }
  void AddScan(const Rigid2& map_from_laser, const LaserScan& scan);
  PerceptionStep AddFrame(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame);
  void Reset();

  bool has_detector() const { return detector_ != nullptr; }
  const YoloDetector* detector() const { return detector_.get(); }

 private:
  PipelineConfig config_;
  std::unique_ptr<YoloDetector> detector_;
  GeometricDetector geometry_;
  Tracker tracker_;
  std::shared_ptr<const OccupancyGrid> map_;
  std::vector<Obstacle> laser_;
  double laser_stamp_ = -1e9;
};

}  // namespace classmate::perception
