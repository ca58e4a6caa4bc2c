#include "engine/sim/session_recording.h"

#include <nlohmann/json.hpp>

#include "engine/io/session_format.h"

namespace classmate::sim {

std::string SessionMetaJson(const world::World& world, const SimConfig& c, const std::string& source) {
  using nlohmann::json;
  json j;
  j["format"] = io::kSessionFormatName;
  j["version"] = io::kSessionVersion;
  j["source"] = source;
  j["world"] = {{"name", world.name}, {"file", world.source_path}};
  j["seed"] = c.seed;
  j["robot"] = {{"wheel_radius", c.base.wheel_radius},
                {"wheelbase", c.base.wheelbase},
                {"left_wheel_radius_error", c.base.left_wheel_radius_error},
                {"right_wheel_radius_error", c.base.right_wheel_radius_error},
                {"wheelbase_error", c.base.wheelbase_error},
                {"max_linear_speed", c.base.max_linear_speed},
                {"max_angular_speed", c.base.max_angular_speed},
                {"max_linear_accel", c.base.max_linear_accel},
                {"max_angular_accel", c.base.max_angular_accel},
                {"max_linear_decel", c.base.max_linear_decel},
                {"max_angular_decel", c.base.max_angular_decel},
                {"command_latency", c.base.command_latency},
                {"footprint_radius", c.base.footprint_radius},
                {"start", {world.robot_start.x, world.robot_start.y, world.robot_start.theta}}};
  j["odometry"] = {{"rate_hz", c.odometry_rate_hz},
                   {"wheel_travel_noise", c.odometry.wheel_travel_noise},
                   {"ticks_per_revolution", c.odometry.ticks_per_revolution}};
  const LidarProfile& l = c.lidar;
  j["lidar"] = {{"enabled", c.lidar_enabled}, {"profile", l.name}, {"beams", l.beams},
                {"rate_hz", l.rate_hz}, {"range_min", l.range_min}, {"range_max", l.range_max},
                {"range_noise_stddev", l.range_noise_stddev},
                {"range_noise_proportional", l.range_noise_proportional},
                {"short_return_probability", l.short_return_probability},
                {"short_return_lambda", l.short_return_lambda},
                {"glass_failure_probability", l.glass_failure_probability},
                {"dark_failure_probability", l.dark_failure_probability},
                {"opaque_failure_probability", l.opaque_failure_probability},
                {"random_return_probability", l.random_return_probability},
                {"height", c.lidar_height},
                {"base_from_laser", {c.base_from_laser.x, c.base_from_laser.y, c.base_from_laser.theta}}};
  const CameraProfile& k = c.camera;
  const CameraIntrinsics in = k.Intrinsics();
  const Eigen::Isometry3d lc = c.camera_mount.LidarFromCamera();
  json delta = json::array();
  for (int r = 0; r < 3; ++r) delta.push_back({lc.linear()(r, 0), lc.linear()(r, 1), lc.linear()(r, 2)});
  j["camera"] = {{"enabled", c.camera_enabled}, {"profile", k.name}, {"width", k.width},
                 {"height", k.height}, {"rate_hz", k.rate_hz}, {"hfov_deg", k.hfov_deg},
                 {"vfov_deg", k.vfov_deg}, {"depth_min", k.depth_min}, {"depth_max", k.depth_max},
                 {"depth_noise_coefficient", k.depth_noise_coefficient},
                 {"fx", in.fx}, {"fy", in.fy}, {"cx", in.cx}, {"cy", in.cy},
                 {"lidar_from_camera", {{"delta", delta},
                                        {"epsilon", {lc.translation().x(), lc.translation().y(), lc.translation().z()}}}}};
  json objects = json::array();
  for (const world::Object& o : world.objects) {
    objects.push_back({{"id", o.id}, {"name", o.name}, {"class", world::ToString(o.cls)},
                       {"class_id", static_cast<int>(o.cls)}, {"dynamic", o.dynamic}});
  }
  j["objects"] = objects;
  return j.dump(1);
}

}  // namespace classmate::sim
