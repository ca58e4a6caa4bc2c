#include "engine/experiment/barn_course.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace classmate::experiment {
namespace {

using Json = nlohmann::json;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

// A number within [lo, hi].
double Number(const std::string& path, const Json& j, const std::string& field, double lo, double hi) {
  if (!j.is_number()) Fail(path, field + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << field << ": " << v << " is outside [" << lo << ", " << hi << "]";
    Fail(path, s.str());
  }
  return v;
}

const Json& Array(const std::string& path, const Json& doc, const std::string& field, std::size_t min_size,
                  std::size_t max_size) {
  if (!doc.contains(field)) Fail(path, field + ": missing");
  const Json& j = doc.at(field);
  if (!j.is_array() || j.size() < min_size || j.size() > max_size) {
    Fail(path, field + ": expected a list of " + std::to_string(min_size) +
                   (min_size == max_size ? "" : " to " + std::to_string(max_size)) + " entries");
  }
  return j;
}

}  // namespace

BarnCourse ReadBarnCourse(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(path, "cannot be read");
  Json doc;
  try {
    doc = Json::parse(in);
  } catch (const Json::exception& e) {
    Fail(path, std::string("not a BARN course (JSON): ") + e.what());
  }
  if (!doc.is_object()) Fail(path, "not a BARN course: expected a JSON object");
  constexpr double kCoord = 1000.0;  // m: any coordinate
  BarnCourse course;
  course.source = doc.contains("source") && doc["source"].is_string() ? doc["source"].get<std::string>() : path;
  const Json& cylinders = Array(path, doc, "cylinders", 1, 2000);
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const std::string field = "cylinders[" + std::to_string(i) + "]";
    const Json& c = cylinders[i];
    if (!c.is_array() || c.size() != 3) Fail(path, field + ": expected [x, y, radius]");
    course.cylinders.emplace_back(Number(path, c[0], field + ".x", -kCoord, kCoord),
                                  Number(path, c[1], field + ".y", -kCoord, kCoord),
                                  Number(path, c[2], field + ".radius", 0.001, 5.0));
  }
  const Json& start = Array(path, doc, "start", 3, 3);
  course.start = Rigid2(Number(path, start[0], "start.x", -kCoord, kCoord), Number(path, start[1], "start.y", -kCoord, kCoord),
                        Number(path, start[2], "start.yaw", -10.0, 10.0));
  const Json& goal = Array(path, doc, "goal", 2, 2);
  course.goal = Eigen::Vector2d(Number(path, goal[0], "goal.x", -kCoord, kCoord), Number(path, goal[1], "goal.y", -kCoord, kCoord));
  if (!doc.contains("reference_path_length_m")) Fail(path, "reference_path_length_m: missing");
  course.reference_path_length = Number(path, doc["reference_path_length_m"], "reference_path_length_m", 0.01, 1000.0);
  // The simulator rasterises the floor around everything: keep it within the world bounds (docs/worlds.md).
  Eigen::AlignedBox2d box(course.start.translation());
  box.extend(course.goal);
  for (const Eigen::Vector3d& c : course.cylinders) box.extend(c.head<2>());
  if ((box.sizes().array() > 45.0).any()) Fail(path, "the course spans more than 45 m");
  return course;
}

world::World BarnWorld(const BarnCourse& course) {
  world::World w;
  w.name = course.source;
  Eigen::AlignedBox2d box(course.start.translation());
  box.extend(course.goal);
  for (const Eigen::Vector3d& c : course.cylinders) box.extend(c.head<2>());
  const Eigen::Vector2d lo = box.min() - Eigen::Vector2d(2.0, 2.0), hi = box.max() + Eigen::Vector2d(2.0, 2.0);
  w.floor = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  for (const Eigen::Vector3d& c : course.cylinders) {
    world::Object object;
    object.id = static_cast<int>(w.objects.size());
    object.name = "cylinder " + std::to_string(object.id);
    object.cls = world::ObjectClass::kOther;
    world::Solid solid;
    solid.shape = world::Solid::Shape::kCylinder;
    solid.cylinder.center = c.head<2>();
    solid.cylinder.radius = c.z();
    solid.cylinder.z_min = 0.0;
    solid.cylinder.z_max = 1.0;
    solid.object_id = object.id;
    w.objects.push_back(object);
    w.solids.push_back(solid);
  }
  w.robot_start = course.start;
  return w;
}

double BarnMetric(bool success, double time_s, double reference_path_length) {
  if (!success) return 0.0;
  const double optimal = BarnOptimalTime(reference_path_length);
  return optimal / std::clamp(time_s, 2.0 * optimal, 8.0 * optimal);
}

}  // namespace classmate::experiment
