#pragma once
// The maps the camera makes, on their own thread ("cloud-map") beside the
// SLAM runtime: it is fed the robot's odometry, scans and RGB-D frames (from
// the link's threads: every call returns at once) and the SLAM runtime's
// snapshots, and publishes the room's cloud (LiveCloud) at a bounded rate.
// While mapping it also keeps the keyframes of the visual landmarks
// (localization::LandmarkKeyframes) that a saved map carries for seed 000's
// fused localizer.
//
// A frame is placed where SLAM has the robot at the frame's stamp (the
// newest snapshot's map_from_odom times the odometry interpolated there)
// and hung on the graph node nearest in time, so a loop closure moves it.
// People — the laser tracker's person-like tracks — are left out of the
// cloud: a child walking through the room must not stay in it as a ghost.
// When frames come faster than they are placed, the newest wait and the
// older are dropped (counted), never the sensor path slowed.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/cloud/live_cloud.h"
#include "engine/common/sensor_data.h"
#include "engine/localization/landmark_keyframes.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::cloud {

struct CloudSnapshot {
  std::shared_ptr<const std::vector<ColouredPoint>> points;  ///< map frame
  std::uint64_t version = 0;                                 ///< of the LiveCloud it was taken from
  LiveCloudStats stats;
  std::uint64_t frames_dropped = 0;   ///< came while others waited
  std::uint64_t frames_unplaced = 0;  ///< before SLAM's first snapshot or odometry
  localization::LandmarkKeyframesStats landmarks;
};
using CloudCallback = std::function<void(std::shared_ptr<const CloudSnapshot>)>;

struct CloudMapperOptions {
  LiveCloudConfig cloud;
  double publish_period = 1.0;  ///< s between published clouds (a cloud of 10^6 points is 16 MB)
  int max_pending_frames = 2;
  bool exclude_people = true;
  /// m: the LiDAR's height above the floor. The protocol's mounting is
  /// planar, so the height comes from here (kLaserHeight by default).
  double laser_height = kLaserHeight;
  /// Keep the visual landmarks' keyframes while mapping (not while localizing:
  /// that map is frozen).
  bool landmarks = true;
  localization::LandmarkKeyframesOptions landmark_keyframes;
};

class CloudMapper {
 public:
  /// `on_cloud` is called on the mapper's thread.
  explicit CloudMapper(CloudCallback on_cloud, CloudMapperOptions options = {});
  ~CloudMapper();  ///< stops the thread; what is queued is dropped

  // Thread-safe; return at once.
  void AddOdometry(const OdometryReading& reading);
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  /// `laser_from_camera`: the camera's mount, as the robot sent it.
  void AddFrame(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& laser_from_camera);
  /// The SLAM runtime's newest snapshot (its map frame, graph and nodes).
  void OnSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot);
  /// A new map frame (mapping afresh, another map): the cloud starts empty.
  void Reset();
  /// The same map frame, a new graph (localizing on the map just built):
  /// the cloud stays where it is and no longer follows node ids.
  void Detach();
  /// Blocks until what was added before is placed, and publishes the cloud.
  void Flush();
  /// Blocks while a frame waits to be placed: a replay that may not lose a
  /// frame calls it before AddFrame (live, the newest wait and the older are
  /// dropped instead).
  void WaitForRoom();
  /// Blocks until a snapshot has come (at most `limit`; false if none did):
  /// a replay that has handed the engine a scan waits for it before the
  /// frames after, which would otherwise find nothing to be placed by.
  bool WaitForSnapshot(std::chrono::milliseconds limit);

  std::shared_ptr<const CloudSnapshot> Latest() const;
  /// The landmarks' keyframes kept in this map frame so far (thread-safe;
  /// the keyframes are shared, so this is cheap).
  localization::FeatureKeyframes LandmarkKeyframes() const;
  /// Forgets the landmarks' keyframes (the map's own come from its file).
  void ClearLandmarkKeyframes();

 private:
  struct Item {
    enum Kind { kIdle, kScan, kFrame, kReset, kDetach, kFlush, kClearLandmarks } kind = kIdle;
    LaserScan scan;
    Rigid2 base_from_laser;
    std::shared_ptr<const RgbdFrame> frame;
    Eigen::Isometry3d laser_from_camera = Eigen::Isometry3d::Identity();
    std::uint64_t flush_id = 0;
  };
  void Push(Item item);
  void Run();
  void Process(const Item& item);
  void Publish();

  const CloudCallback on_cloud_;
  const CloudMapperOptions options_;

  mutable std::mutex mutex_;  // guards what follows up to the thread's own state
  std::condition_variable wake_, flushed_;
  std::deque<Item> queue_;
  int pending_frames_ = 0;
  bool stop_ = false;
  std::uint64_t flush_requested_ = 0, flush_done_ = 0;
  std::uint64_t frames_dropped_ = 0;
  std::shared_ptr<const slam::SlamSnapshot> snapshot_;
  std::shared_ptr<const CloudSnapshot> latest_;
  localization::FeatureKeyframes landmark_keyframes_;

  // The thread's own (no lock).
  struct State;
  std::unique_ptr<State> state_;
  std::thread thread_;
};

}  // namespace classmate::cloud
