#pragma once
// The built-in simulated classroom robot: the robot daemon's server and the
// simulator backend on a thread of their own, listening on loopback with a
// fresh pairing key. The console talks to it over the same protocol as to a
// real robot.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/common/rigid2.h"

namespace classmate::world {
struct World;
}

namespace classmate::gui {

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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
