#pragma once
// The camera's constraints in the console's pose graph (issue 13): thread
// "slam-visual" of OnlineSlam registers RGB-D keyframes (rgbd::VisualLinker:
// every 0.3 m or 15 deg, ORB + RANSAC, then point-to-plane ICP) on the motion
// local SLAM estimated between them, as the batch engine registers them on
// the laser-only trajectory (cli/slam_visual.h), and hands each link on.
//
// A frame waits until local SLAM has processed a scan at or after its stamp:
// its prior is interpolated between scans, never extrapolated. The worker
// keeps at most `max_pending` frames; when the camera comes faster than it
// registers, the oldest waiting frame is dropped (counted), so the sensor
// path never waits. Links join the graph when their registration finishes,
// so with the camera a replay as fast as it can may end slightly elsewhere
// than one streamed live. Internal to engine/slam.

#include <Eigen/Geometry>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/rgbd/visual_links.h"

namespace classmate::slam {

struct VisualWorkerStats {
  std::uint64_t frames = 0;   ///< offered
  std::uint64_t dropped = 0;  ///< waited while the worker was behind
  std::uint64_t malformed = 0;  ///< buffers that do not match the intrinsics
  rgbd::VisualLinkStats linker;
};

class VisualWorker {
 public:
  /// Local SLAM's pose at a stamp (interpolated; none outside its scans).
  using PoseAt = std::function<std::optional<Rigid2>(double stamp)>;
  /// Called on the worker's thread with each link (between frame stamps).
  using LinkSink = std::function<void(const rgbd::VisualLink& link)>;

  VisualWorker(const rgbd::VisualLinkConfig& config, PoseAt local_pose_at, LinkSink on_link,
               bool lower_priority, int max_pending = 30);
  ~VisualWorker();  ///< stops and joins; waiting frames are dropped
  VisualWorker(const VisualWorker&) = delete;
  VisualWorker& operator=(const VisualWorker&) = delete;

  /// Any thread; returns at once.
  void AddFrame(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& base_from_camera);
  /// Local SLAM processed a scan with this stamp (wakes frames waiting for it).
  void ScanProcessed(double stamp);
  /// Blocks until every frame stamped at or before the newest processed scan
  /// is registered (its link handed on) or dropped.
  void Drain();
  /// Drain(), then blocks until a frame can be added without dropping one:
  /// frames waiting for local SLAM fill the queue when it falls behind a
  /// replay. Gives up after `limit` (frames that no scan will ever place: the
  /// laser fell silent) and returns false.
  bool WaitForRoom(std::chrono::milliseconds limit);
  VisualWorkerStats stats() const;

 private:
  struct Waiting {
    std::shared_ptr<const RgbdFrame> frame;
    Eigen::Isometry3d base_from_camera;
  };
  bool Ready() const;  // with mutex_ held
  void Run(bool lower_priority);

  const PoseAt local_pose_at_;
  const LinkSink on_link_;
  const int max_pending_;
  rgbd::VisualLinker linker_;  // the worker's thread only

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<Waiting> queue_;
  double processed_until_ = -1e300;
  bool busy_ = false, stop_ = false;
  VisualWorkerStats stats_;
  std::thread thread_;
};

}  // namespace classmate::slam
