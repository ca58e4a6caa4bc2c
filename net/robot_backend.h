#pragma once
// What the robot daemon drives: a simulator, a recording, or a real base.
// The daemon calls Advance() from its control loop, every 10 ms of real time,
// with the twist its safety layer let through. A backend speaks engine types
// (engine/common/sensor_data.h) and plain structs: a base driver needs no
// protobuf, no sockets and no image codec. The daemon serialises on its io
// thread and compresses camera frames on a thread of its own.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "net/safety.h"
#include "net/safety_config.h"

namespace classmate::net {

struct BackendState {
  double linear_velocity = 0.0;   ///< m/s, measured
  double angular_velocity = 0.0;  ///< rad/s, measured
  float battery_fraction = 1.0f;  ///< 0..1
};

/// One LiDAR scan and the LiDAR's mounting on the base (the protective stop uses both).
struct ScanReading {
  LaserScan scan;
  Rigid2 base_from_laser;
};

/// One colour + depth frame and the camera's pose relative to the LiDAR.
struct CameraReading {
  RgbdFrame frame;
  Eigen::Isometry3d laser_from_camera = Eigen::Isometry3d::Identity();
};

/// A frame already compressed as the link carries it (docs/protocol.md §8):
/// from a camera that codes in hardware, or from a recording.
struct EncodedCameraReading {
  double stamp = 0.0;
  CameraIntrinsics intrinsics;
  std::string color_jpeg;  ///< JPEG, 8-bit RGB
  std::string depth_png;   ///< 16-bit greyscale PNG
  double depth_scale = 1000.0;
  Eigen::Isometry3d laser_from_camera = Eigen::Isometry3d::Identity();
};

enum class EventSeverity { kInfo, kWarning, kCritical };

/// Something that happened on the robot (Event, docs/protocol.md §8).
struct RobotEvent {
  double stamp = 0.0;
  EventSeverity severity = EventSeverity::kInfo;
  std::string code;  ///< e.g. "collision"
  std::string text;
};

/// What one Advance() produced; within each list in the order it happened.
struct BackendOutput {
  std::vector<OdometryReading> odometry;
  std::vector<ScanReading> scans;
  std::vector<RobotEvent> events;
  std::vector<EncodedCameraReading> encoded_frames;
};

/// Where a backend's camera hands its frames: the daemon's image coder.
/// Thread-safe, and cheap: it only queues (a frame still waiting is replaced).
class CameraSink {
 public:
  virtual ~CameraSink() = default;
  /// False while no console wants images: the backend may skip rendering.
  virtual bool Wanted() const = 0;
  virtual void OnFrame(CameraReading frame) = 0;
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  /// @brief One line for logs ("simulator, world classroom.yaml, seed 3").
  virtual std::string Describe() const = 0;

  /// @brief False when the backend cannot move (a replay): motion is refused.
  virtual bool CanMove() const = 0;

  /// @brief Advances by `dt` seconds of real time, driving with `wheels`.
  /// Runs on the control thread: it must not render, compress or block.
  /// @param out receives the readings that became available.
  virtual void Advance(double dt, const Twist& wheels, BackendOutput* out) = 0;

  /// @brief Where camera frames go, from any thread (null: nowhere). When it
  /// returns, the previous sink is no longer called. Default: no camera.
  virtual void SetCameraSink(CameraSink* sink) { (void)sink; }

  /// @brief The base the safety layer protects; the daemon builds its safety
  /// configuration from it (SafetyConfigFor). nullopt: SafetyConfig's defaults.
  virtual std::optional<BaseDescription> Base() const { return std::nullopt; }

  /// @brief The measured state, for RobotStatus.
  virtual BackendState State() const = 0;

  /// @brief True once there is nothing more to serve (end of a replay).
  virtual bool Finished() const { return false; }
};

}  // namespace classmate::net
