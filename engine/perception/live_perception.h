#pragma once
// Perception as the console runs it, on its own thread ("perception"),
// beside the SLAM runtime: it is fed the robot's odometry, scans and RGB-D
// frames (from the link's threads; every call returns at once) and the SLAM
// runtime's snapshots, places each scan and frame where SLAM has the robot
// at its stamp (the newest snapshot's map_from_odom times the odometry
// there), runs the PerceptionPipeline and publishes what it found.
//
// Frames come faster than they are perceived (15-30 Hz against a ~25 ms
// step on a core the console shares): at most one waits, the newest, and
// frames closer than `min_period` to the last one perceived are skipped, so
// the sensor path is never slowed and the step rate stays bounded.
//
// A model that cannot be loaded is not fatal: perception runs on the
// geometry alone and every snapshot says why (`detector_error`).

#include <Eigen/Geometry>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/perception/obstacle.h"
#include "engine/perception/pipeline.h"
#include "engine/perception/yolo_detector.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::perception {

struct PerceptionSnapshot {
  double stamp = 0.0;                      ///< the frame's
  std::shared_ptr<const RgbdFrame> frame;  ///< the frame perceived (the boxes are in its pixels)
  std::vector<ImageDetection> boxes;       ///< the detector's, in `frame`
  std::vector<Obstacle> obstacles;         ///< confirmed tracks, map frame
  std::shared_ptr<const std::vector<std::string>>
      class_names;        ///< the detector's; null without one
  int person_class = -1;  ///< the class index that is a person ("child" or "person"); -1: none
  double detector_ms = 0.0, step_ms = 0.0;
  std::uint64_t frames_perceived = 0;
  std::uint64_t frames_skipped = 0;   ///< dropped waiting, or within min_period of the last
  std::uint64_t frames_unplaced = 0;  ///< before SLAM's first snapshot, odometry or scan (the mount)
  std::uint64_t mapped_dropped = 0;   ///< obstacles left out of tracking as mapped structure, so far
  std::string detector_error;  ///< why there is no detector (empty: none asked for, or it runs)

  /// The obstacle's class name ("" when not recognised).
  std::string ClassName(const Obstacle& o) const;
  bool IsPerson(const Obstacle& o) const { return person_class >= 0 && o.cls == person_class; }
};
using PerceptionCallback = std::function<void(std::shared_ptr<const PerceptionSnapshot>)>;

struct LivePerceptionOptions {
  PipelineConfig pipeline;
  /// The detector; an empty model_path runs the geometry alone.
  DetectorConfig detector;
  double min_period = 0.2;  ///< s between frames perceived: 5 Hz, as the detection experiment scores it
  /// m: the LiDAR's height above the floor (the protocol's mounting is
  /// planar; kLaserHeight by default).
  double laser_height = kLaserHeight;
};

class LivePerception {
 public:
  /// Loads the detector (see `detector_error`). `on_result` is called on the
  /// perception thread after every frame perceived.
  explicit LivePerception(PerceptionCallback on_result, LivePerceptionOptions options = {});
  ~LivePerception();  ///< stops the thread; what is queued is dropped
  LivePerception(const LivePerception&) = delete;
  LivePerception& operator=(const LivePerception&) = delete;

  // Thread-safe; return at once.
  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  /// `laser_from_camera`: the camera's mount, as the robot sent it.
  void AddFrame(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& laser_from_camera);
  void OnSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot);
  /// A new map frame: the tracks are forgotten.
  void Reset();
  /// Blocks until what was added before is processed.
  void Flush();

  std::shared_ptr<const PerceptionSnapshot> Latest() const;
  bool has_detector() const;
  const std::string& detector_error() const { return detector_error_; }

 private:
  struct Item {
    enum Kind { kScan, kFrame, kReset, kFlush } kind = kScan;
    LaserScan scan;
    Rigid2 base_from_laser;
    std::shared_ptr<const RgbdFrame> frame;
    Eigen::Isometry3d laser_from_camera = Eigen::Isometry3d::Identity();
    std::uint64_t flush_id = 0;
  };
  void Push(Item item);
  void Run();
  void Process(const Item& item);

  const PerceptionCallback on_result_;
  const LivePerceptionOptions options_;
  std::string detector_error_;
  std::shared_ptr<const std::vector<std::string>> class_names_;
  int person_class_ = -1;

  mutable std::mutex mutex_;  // guards what follows up to the thread's own state
  std::condition_variable wake_, flushed_;
  std::deque<Item> queue_;
  bool frame_waiting_ = false;
  bool stop_ = false;
  std::uint64_t flush_requested_ = 0, flush_done_ = 0;
  std::uint64_t frames_skipped_ = 0;
  std::shared_ptr<const slam::SlamSnapshot> snapshot_;
  std::shared_ptr<const OccupancyGrid> map_;  // the newest snapshot's that had one
  std::shared_ptr<const PerceptionSnapshot> latest_;

  // The thread's own (no lock), but the odometry buffer, guarded by mutex_.
  struct State;
  std::unique_ptr<State> state_;
  std::thread thread_;
};

/// The index in `names` of the class that is a person: "child", "person",
/// "kid" or "pedestrian" (case-insensitive); -1 when none is.
int PersonClassIndex(const std::vector<std::string>& names);

}  // namespace classmate::perception
