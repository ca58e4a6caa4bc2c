#pragma once
// A robot daemon inside a process: a RobotServer for one backend, on an io
// thread of its own. classmate-robot's main and the console's built-in robot
// (net/builtin_robot.h) both run one, so the robot a console talks to is
// built the same way either way. No Boost.Asio in this header.

#include <cstdint>
#include <memory>
#include <string>

#include "net/robot_backend.h"
#include "net/server_config.h"

namespace classmate::net {

class RobotHost {
 public:
  /// Starts serving at once; an empty config.pairing_key gets a fresh random
  /// one (pairing_key()). @throws std::invalid_argument for a safety
  /// configuration out of range, std::runtime_error when it cannot listen.
  RobotHost(std::unique_ptr<RobotBackend> backend, ServerConfig config);
  ~RobotHost();  ///< stops the server and joins its thread
  RobotHost(const RobotHost&) = delete;
  RobotHost& operator=(const RobotHost&) = delete;

  std::uint16_t port() const;
  const std::string& pairing_key() const;
  ServerSnapshot Snapshot() const;
  /// The safety layer's configuration: the policy adapted to the backend's base.
  const SafetyConfig& safety_config() const;
  RobotBackend& backend();
  const RobotBackend& backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::net
