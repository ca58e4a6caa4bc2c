#pragma once
// What the robot daemon drives: a simulator, a recording, or (one day) a real
// base. The daemon calls Advance() from its control loop, every 10 ms of real
// time, with the twist its safety layer let through.

#include <string>
#include <vector>

#include "net/proto/classmate.pb.h"
#include "net/safety.h"

namespace classmate::net {

struct BackendState {
  double linear_velocity = 0.0;   ///< m/s, measured
  double angular_velocity = 0.0;  ///< rad/s, measured
  float battery_fraction = 1.0f;  ///< 0..1
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  /// @brief One line for logs ("simulator, world classroom.yaml, seed 3").
  virtual std::string Describe() const = 0;

  /// @brief False when the backend cannot move (a replay): motion is refused.
  virtual bool CanMove() const = 0;

  /// @brief Advances by `dt` seconds of real time, driving with `wheels`.
  /// @param out receives the sensor messages that became available, with only
  ///        the payload set (odometry, scan, rgbd or event); the daemon fills
  ///        in seq and sent time. A scan's base_from_laser must be set: the
  ///        daemon's protective stop uses it.
  virtual void Advance(double dt, const Twist& wheels, std::vector<v1::RobotMessage>* out) = 0;

  /// @brief The measured state, for RobotStatus.
  virtual BackendState State() const = 0;

  /// @brief True once there is nothing more to serve (end of a replay).
  virtual bool Finished() const { return false; }
};

}  // namespace classmate::net
