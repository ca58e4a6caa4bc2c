#pragma once
// Ground truth as plain values: what the simulator knows about every reading
// and what session files store beside the readings (docs/sessions.md). Kept
// apart from the simulator so that file formats (engine/io) and evaluation
// can use it without depending on engine/sim.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate {

/// A moving agent (a child) at one stamp.
struct AgentTruth {
  int object_id = 0;
  Rigid2 map_from_agent;  ///< position and heading
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double radius = 0.2, height = 1.0;
};

/// Ground truth of the whole scene at one stamp: the robot and the agents.
struct WorldState {
  double stamp = 0.0;
  Rigid2 map_from_base;
  double linear_velocity = 0.0, angular_velocity = 0.0;
  bool bumped = false;
  std::vector<AgentTruth> agents;
};

/// Ground truth for one laser scan, one entry per beam.
struct ScanTruth {
  Rigid2 map_from_base;  ///< true robot pose at the scan stamp
  Rigid2 map_from_laser;
  std::vector<std::uint16_t> object_ids;  ///< kNoObject where nothing was hit
  std::vector<std::uint8_t> classes;      ///< world::ObjectClass
  std::vector<float> true_ranges;         ///< noise-free range to the surface, +inf if none
  std::vector<std::uint8_t> outcomes;     ///< sim::BeamOutcome
  static constexpr std::uint16_t kNoObject = 0xFFFF;
};

/// Ground truth of one RGB-D frame, one entry per pixel (row-major).
struct FrameTruth {
  Rigid2 map_from_base;  ///< true robot pose at the frame stamp
  Eigen::Isometry3d map_from_camera = Eigen::Isometry3d::Identity();
  std::vector<std::uint16_t> object_ids;  ///< kNoObject: nothing (beyond the walls' tops)
  std::vector<std::uint8_t> classes;      ///< world::ObjectClass
  static constexpr std::uint16_t kNoObject = 0xFFFF;
};

/// A velocity command as issued to the base (base_link, m/s and rad/s); it
/// reaches the wheels after the base's latency.
struct VelocityCommand {
  double stamp = 0.0, linear = 0.0, angular = 0.0;
};

}  // namespace classmate
