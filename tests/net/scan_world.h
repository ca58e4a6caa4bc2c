#pragma once
// A tiny world of discs for the protective-stop tests: ray-cast LiDAR scans
// of chair legs, arms, pots and isolated false returns, and a robot that
// drives straight along x with what the safety layer lets through.

#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "net/safety.h"

namespace classmate::net::testing {

struct Disc {
  Eigen::Vector2d center;  ///< world frame, m
  double radius = 0.0;     ///< m
  /// Per beam hitting it: the chance of a return (a dark surface: 0.1).
  double return_probability = 1.0;
};

/// An isolated false return: beam `beam` reads `range` in this scan only.
struct FalseReturn {
  int beam = 0;
  float range = 0.0f;
};

/// A 360-degree scan of `beams` beams (0.15..12 m) from `world_from_laser`.
LaserScan CastScan(const Rigid2& world_from_laser, const std::vector<Disc>& discs, int beams,
                   std::mt19937* rng, const std::vector<FalseReturn>& false_returns = {});

/// The simulated base of engine/sim as a driver would describe it: a disc of
/// 0.2 m, 0.6 m/s, 2 rad/s, braking at 5 m/s^2, 50 ms command latency.
BaseDescription SimulatedBase();
/// Its safety configuration (SafetyConfigFor(SimulatedBase(), policy)).
SafetyConfig SimulatedBaseSafety(SafetyConfig policy = {});

struct DriveResult {
  bool protective = false;     ///< a protective stop happened
  double min_clearance = 1e9;  ///< m, closest the footprint (a disc) came to a disc's surface
  double final_speed = 0.0;    ///< m/s commanded at the end
  double distance = 0.0;       ///< m driven
};

/// Drives along +x from x = 0 for `seconds`, commanding `speed` at 20 Hz, a
/// scan at 10 Hz of `world(t)` (the laser at base_link), the base following
/// the safety layer's output exactly. Stops early once the robot stood still
/// for a second after a protective stop.
DriveResult DriveStraight(SafetyLayer* safety, double speed, double seconds, int beams,
                          const std::function<std::vector<Disc>(double t)>& world,
                          const std::function<std::vector<FalseReturn>(int scan)>& false_returns = nullptr,
                          unsigned seed = 1);

}  // namespace classmate::net::testing
