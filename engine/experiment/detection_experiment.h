#pragma once
// Seed 001's Table 1 measured our way (docs/perception.md): the simulated
// robot drives random routes among moving children, and every
// `frame_every`-th camera frame (with the latest scan) goes through the
// perception pipeline at the TRUE pose (perception is scored, not
// localization). Scored against the simulator's ground truth:
//  - on-path obstacles: objects standing on the floor (tables, chairs,
//    shelves, cubbies, toys, other things, children; not walls, mats or
//    books) with some part in the corridor ahead of the robot
//    (corridor_near..corridor_far m ahead, +-corridor_half_width) and seen by
//    a sensor (>= min_pixels in the image or a laser return on it). One
//    obstacle is one object in one run; it counts once it was on the path in
//    >= 2 frames, and a modality detects it when it reported an obstacle
//    overlapping it in at least `detected_share` of those frames;
//  - precision: of a modality's obstacles overlapping the corridor, the
//    share that overlap a real object; those overlapping only walls are
//    structure and left out;
//  - recognition: the detector's boxes against the visible objects' boxes,
//    mAP@0.5 over the classes; child recall within 4 m at the detector's
//    operating threshold;
//  - tracking: each child in view within 4 m is matched to the nearest
//    confirmed track (<= 0.4 m); a change of track is an identity switch;
//    velocity error of walking children (>= 0.2 m/s).
// With `static_map` (the default), the room is first mapped empty by SLAM
// (MapWorld, as the navigation experiment does) and perception is given
// that map, as the console gives it SLAM's: what the map holds is left out
// of tracking. The map frame is taken for the world's (the map is anchored
// at the world's start pose); SLAM's residual error, `map_alignment_rms`,
// is left in between the map and the true poses.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/experiment/mapping_run.h"
#include "engine/perception/pipeline.h"
#include "engine/perception/yolo_detector.h"
#include "engine/sim/simulator.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct DetectionOptions {
  std::uint64_t seed = 1;
  int runs = 5;
  double duration = 60.0;  ///< s of driving per run
  double speed = 0.35;     ///< m/s of the route driver
  int frame_every = 3;     ///< camera frames between perception steps (15 Hz camera: 5 Hz)
  double corridor_near = 0.3, corridor_far = 3.0, corridor_half_width = 0.5;  ///< m
  int min_pixels = 40;
  double detected_share = 0.5;
  double match_margin = 0.1;  ///< m around a reported box
  double child_range = 4.0;   ///< m
  perception::PipelineConfig pipeline;
  perception::DetectorConfig detector;  ///< empty model_path: no recognition
  bool static_map = true;  ///< map the empty room with SLAM first and give perception the map
  MappingOptions mapping;  ///< camera off by default: the map is the laser's
  slam::SlamConfig slam;
  DetectionOptions() { mapping.camera = false; }
};

struct ModalityScore {
  double recall = 0.0, precision = 0.0;
  int detected = 0, true_reports = 0, false_reports = 0;
};

struct DetectionReport {
  int obstacles = 0;
  std::map<std::string, int> obstacles_by_class;    ///< world classes
  std::map<std::string, ModalityScore> modalities;  ///< lidar, rgbd, fused, fused_detector
  std::map<std::string, double> recall_by_class;    ///< fused_detector
  double map50 = 0.0;
  std::map<std::string, double> ap50;
  double child_recall_4m = 0.0;
  int child_boxes_4m = 0;
  double id_switches_per_100s = 0.0;
  int id_switches = 0;
  double track_seconds = 0.0;
  double velocity_error_median = 0.0, velocity_error_p95 = 0.0;
  double detector_ms_median = 0.0, detector_ms_p95 = 0.0;
  double step_ms_median = 0.0, step_ms_p95 = 0.0;
  int frames = 0, runs = 0;
  double wall_seconds = 0.0;
  bool static_map = false;
  double map_alignment_rms = 0.0;  ///< m: SLAM's map against the world (MappingResult)
  double mapping_seconds = 0.0;    ///< s of wall time the mapping drive took
  long mapped_dropped = 0;         ///< obstacles left out of tracking as mapped structure
};

/// @throws std::invalid_argument for bad options, perception::DetectorError for a bad model.
DetectionReport RunDetectionExperiment(const world::World& world, const sim::SimConfig& sim,
                                       const DetectionOptions& options);

}  // namespace classmate::experiment
