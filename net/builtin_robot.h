#pragma once
// The console's built-in simulated robot: the simulated robot exactly as
// `classmate-robot --world` builds it (MakeSimulatedRobot), served by a
// RobotHost on loopback with a fresh pairing key. The console talks to it
// over the same protocol as to a real robot. No Boost.Asio in this header.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/common/rigid2.h"
#include "net/server_config.h"

namespace classmate::world {
struct World;
}

namespace classmate::sim {
struct SimConfig;
}

namespace classmate::net {

class RobotHost;
class SimBackend;

/// The simulated robot of `classmate-robot --world` and of the console: the
/// simulator's defaults with `seed`. @throws std::invalid_argument.
std::unique_ptr<SimBackend> MakeSimulatedRobot(const world::World& world, std::uint64_t seed);
/// As above with a simulator configuration of one's own (benchmarks).
std::unique_ptr<SimBackend> MakeSimulatedRobot(const world::World& world, const sim::SimConfig& config);

class BuiltinRobot {
 public:
  /// Starts serving at once. @throws std::exception when it cannot.
  BuiltinRobot(const world::World& world, std::uint64_t seed);
  ~BuiltinRobot();  ///< stops the server and joins its thread
  BuiltinRobot(const BuiltinRobot&) = delete;
  BuiltinRobot& operator=(const BuiltinRobot&) = delete;

  std::uint16_t port() const;
  const std::string& pairing_key() const;
  /// The simulator's true pose at the scan stamped `stamp` (one of the last
  /// minute's), in the world frame: ground truth for tests. Thread-safe.
  std::optional<Rigid2> TrueMapFromBaseAt(double stamp) const;
  const SafetyConfig& safety_config() const;
  ServerSnapshot Snapshot() const;

 private:
  SimBackend* backend_ = nullptr;  // owned by host_
  std::unique_ptr<RobotHost> host_;
};

}  // namespace classmate::net
