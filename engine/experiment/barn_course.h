#pragma once
// The BARN obstacle courses (Perille et al. 2020; ../shared/data/barn,
// its README): cylinders that form the walls and the obstacle field, the
// start pose and the goal the robot must reach, and the length of the
// challenge's reference path, used by its metric.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/common/rigid2.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct BarnCourse {
  std::string source;                       ///< e.g. "BARN world_0"
  std::vector<Eigen::Vector3d> cylinders;   ///< x, y, radius (m)
  Rigid2 start;                             ///< [-2, 3, 1.57] in the shipped files
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  ///< [-2, 13]
  double reference_path_length = 0.0;       ///< m
};

/// @throws std::runtime_error naming the file and the field (not JSON, a
/// field missing or of the wrong type, a value not finite or out of bounds).
BarnCourse ReadBarnCourse(const std::string& path);

/// The course as a simulator world: a floor around the field and the exit,
/// one cylinder object (1 m tall) per BARN cylinder.
world::World BarnWorld(const BarnCourse& course);

/// The challenge's metric of one run: success x optimal_time /
/// clip(time, 2 optimal_time, 8 optimal_time), optimal_time = reference_path_length / 2 m/s.
double BarnMetric(bool success, double time_s, double reference_path_length);
inline double BarnOptimalTime(double reference_path_length) { return reference_path_length / 2.0; }

/// The challenge's robot, a Clearpath Jackal: 0.508 m x 0.430 m, at most 2 m/s.
inline constexpr double kJackalLength = 0.508;
inline constexpr double kJackalWidth = 0.430;
inline constexpr double kJackalMaxSpeed = 2.0;
/// m: Nav2's footprint_padding default (the Jackal has no safety layer to keep a margin for).
inline constexpr double kJackalFootprintPadding = 0.01;
/// BARN's rules: success within this distance of the goal, failure after this time.
inline constexpr double kBarnGoalRadius = 0.3;
inline constexpr double kBarnTimeLimit = 100.0;

}  // namespace classmate::experiment
