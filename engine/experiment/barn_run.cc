#include "engine/experiment/barn_run.h"

#include <cmath>

#include "engine/slam/online_slam.h"

namespace classmate::experiment {

namespace {

// `base` with every cell `map` knows (nearest cell) copied in: the grid keeps
// its extent, so the goal never falls off the map while SLAM's grows.
OccupancyGrid Pasted(const OccupancyGrid& base, const OccupancyGrid& map) {
  OccupancyGrid out = base;
  if (map.empty()) return out;
  for (int y = 0; y < out.limits.height; ++y) {
    for (int x = 0; x < out.limits.width; ++x) {
      const std::int8_t v = map.at(map.limits.CellOf(out.limits.CenterOf({x, y})));
      if (v != OccupancyGrid::kUnknown) out.cells[out.limits.Index({x, y})] = v;
    }
  }
  return out;
}

}  // namespace

const char* ToString(BarnMap map) {
  return map == BarnMap::kUnknown ? "unknown grid (unknown is free) and the obstacle layer"
                                  : "live SLAM's map, every second, and the obstacle layer";
}

TrialContext BarnContext(const BarnCourse& course, std::uint64_t seed, const slam::SlamConfig& slam_config,
                         BarnMap map) {
  TrialContext c;
  c.world = BarnWorld(course);
  // A Clearpath Jackal (jackal_control's limits) with our LiDAR (sim::LidarProfile::RplidarA1).
  sim::DiffDriveParams& base = c.sim.base;
  base.wheel_radius = 0.098;
  base.wheelbase = 0.376;
  base.max_linear_speed = kJackalMaxSpeed;
  base.max_angular_speed = 4.0;
  base.max_linear_accel = base.max_linear_decel = 20.0;
  base.max_angular_accel = base.max_angular_decel = 25.0;
  base.footprint_radius = kJackalWidth / 2;  // the simulator's bumper disc; ground truth checks the rectangle
  c.sim.seed = seed;
  const nav::Footprint footprint = nav::Footprint::Rectangle(kJackalLength / 2, kJackalLength / 2, kJackalWidth / 2);
  c.footprint = footprint.polygon;
  c.navigator.costmap.footprint = footprint;
  // The classroom robot's padding is its safety layer's side margin; the
  // challenge's Jackal has no safety layer: Nav2's default padding.
  c.navigator.costmap.footprint_padding = kJackalFootprintPadding;
  c.navigator.costmap.unknown_is_free = true;
  c.navigator.controller.max_linear = kJackalMaxSpeed;
  c.navigator.controller.max_angular = base.max_angular_speed;

  // No prior map: an unknown grid over the floor; the obstacle layer does the rest.
  auto unknown = std::make_shared<OccupancyGrid>();
  const Eigen::AlignedBox2d floor = c.world.Bounds();
  const double resolution = 0.05;
  unknown->limits = MapLimits(resolution, floor.min(), static_cast<int>(std::ceil(floor.sizes().x() / resolution)),
                              static_cast<int>(std::ceil(floor.sizes().y() / resolution)));
  unknown->cells.assign(unknown->limits.num_cells(), OccupancyGrid::kUnknown);
  c.map = unknown;
  if (map == BarnMap::kLiveSlam) {
    c.live_map = [unknown](slam::SlamRuntime& poses) {
      const auto* slam = dynamic_cast<const slam::OnlineSlam*>(&poses);
      return slam ? Pasted(*unknown, slam->BuildMap()) : *unknown;
    };
    c.live_map_period = 1.0;
  }
  c.pose_source = [slam_config](const Rigid2& start) -> std::unique_ptr<slam::SlamRuntime> {
    slam::OnlineSlamOptions options;
    options.map_from_base_at_start = start;
    return std::make_unique<slam::OnlineSlam>(slam_config, nullptr, options);
  };
  c.options.end_on_collision = true;
  c.options.referee_goal_radius = kBarnGoalRadius;
  c.options.clock_from_first_motion = true;
  c.options.camera = false;  // the challenge's Jackal has a laser only
  c.options.settle_time = 0.0;  // the run ends at the goal
  return c;
}

TrialSpec BarnTrial(const BarnCourse& course, std::uint64_t seed) {
  TrialSpec spec;
  spec.seed = seed;
  spec.start = course.start;
  const Eigen::Vector2d d = course.goal - course.start.translation();
  spec.goal = Rigid2(course.goal.x(), course.goal.y(), std::atan2(d.y(), d.x()));
  spec.xy_tolerance = kBarnGoalRadius;
  spec.yaw_tolerance_deg = 180.0;  // any heading
  spec.optimal_length = course.reference_path_length;
  spec.time_limit = kBarnTimeLimit;
  return spec;
}

BarnResult RunBarn(const BarnCourse& course, const NavigatorFactory& navigators, const GuardFactory& guards,
                   std::uint64_t seed, const slam::SlamConfig& slam, BarnMap map) {
  const TrialRunner runner(BarnContext(course, seed, slam, map), navigators, guards);
  BarnResult r;
  r.map = map;
  r.source = course.source;
  r.trial = runner.Run(BarnTrial(course, seed));
  r.collision = r.trial.furniture_collisions + r.trial.child_collisions > 0;
  r.time_s = r.trial.time_s;
  r.success = r.trial.outcome == TrialOutcome::kReached && !r.collision && r.time_s < kBarnTimeLimit;
  r.reference_path_length = course.reference_path_length;
  r.optimal_time = BarnOptimalTime(course.reference_path_length);
  r.metric = BarnMetric(r.success, r.time_s, course.reference_path_length);
  return r;
}

}  // namespace classmate::experiment
