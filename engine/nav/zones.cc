#include "engine/nav/zones.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::nav {
namespace {

bool Finite(const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return false;
  }
  return true;
}

std::string CheckPolygon(const std::string& what, const Polygon2& polygon) {
  if (polygon.size() < 3) return what + ": a polygon needs at least 3 vertices, it has " + std::to_string(polygon.size());
  if (!Finite(polygon)) return what + ": a vertex is not a finite number";
  if (SelfIntersects(polygon)) return what + ": the polygon's edges cross";
  if (Area(polygon) < 1e-4) return what + ": the polygon has no area";
  return "";
}

void CheckKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& where) {
  if (!node.IsMap()) throw std::runtime_error(where + ": expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (allowed.count(key) == 0) throw std::runtime_error(where + ": unknown key '" + key + "'");
  }
}

std::vector<Eigen::Vector2d> Points(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence()) throw std::runtime_error(where + ": expected a list of [x, y]");
  std::vector<Eigen::Vector2d> points;
  for (const YAML::Node& p : node) {
    if (!p.IsSequence() || p.size() != 2) throw std::runtime_error(where + ": a point is not [x, y]");
    points.emplace_back(p[0].as<double>(), p[1].as<double>());
  }
  return points;
}

std::string NameOf(const YAML::Node& node, const std::string& kind, std::size_t index) {
  return node["name"] ? node["name"].as<std::string>() : kind + " " + std::to_string(index + 1);
}

}  // namespace

std::string ValidateZones(const ZoneSet& zones) {
  for (const NoGoZone& z : zones.no_go) {
    if (std::string e = CheckPolygon("no-go zone '" + z.name + "'", z.polygon); !e.empty()) return e;
  }
  for (const VirtualWall& w : zones.walls) {
    if (w.points.size() < 2) return "virtual wall '" + w.name + "': needs at least 2 points";
    if (!Finite(w.points)) return "virtual wall '" + w.name + "': a point is not a finite number";
  }
  for (const SpeedZone& z : zones.speed) {
    if (std::string e = CheckPolygon("speed zone '" + z.name + "'", z.polygon); !e.empty()) return e;
    if (!(z.max_speed > 0.0) || !std::isfinite(z.max_speed)) {
      return "speed zone '" + z.name + "': max_speed must be a positive number of m/s";
    }
  }
  return "";
}

ZoneSet ReadZones(const std::string& path) {
  ZoneSet zones;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    CheckKeys(root, {"version", "frame", "no_go", "virtual_walls", "speed_limits"}, path);
    if (!root["version"] || root["version"].as<int>() != 1) {
      throw std::runtime_error(path + ": 'version: 1' expected (a zones file of another version or not one at all)");
    }
    if (root["frame"] && root["frame"].as<std::string>() != "map") {
      throw std::runtime_error(path + ": zones must be in the 'map' frame");
    }
    const auto list = [&](const char* key) {
      const YAML::Node n = root[key];
      if (n && !n.IsSequence()) throw std::runtime_error(path + ": '" + key + "' must be a list");
      return n;
    };
    std::size_t i = 0;
    for (const YAML::Node& z : list("no_go")) {
      const std::string where = path + ": no_go[" + std::to_string(i) + "]";
      CheckKeys(z, {"name", "polygon"}, where);
      zones.no_go.push_back({NameOf(z, "no-go zone", i++), Points(z["polygon"], where + ".polygon")});
    }
    i = 0;
    for (const YAML::Node& w : list("virtual_walls")) {
      const std::string where = path + ": virtual_walls[" + std::to_string(i) + "]";
      CheckKeys(w, {"name", "points"}, where);
      zones.walls.push_back({NameOf(w, "virtual wall", i++), Points(w["points"], where + ".points")});
    }
    i = 0;
    for (const YAML::Node& z : list("speed_limits")) {
      const std::string where = path + ": speed_limits[" + std::to_string(i) + "]";
      CheckKeys(z, {"name", "polygon", "max_speed"}, where);
      if (!z["max_speed"]) throw std::runtime_error(where + ": 'max_speed' (m/s) missing");
      zones.speed.push_back({NameOf(z, "speed zone", i++), Points(z["polygon"], where + ".polygon"),
                             z["max_speed"].as<double>()});
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (const std::string error = ValidateZones(zones); !error.empty()) throw std::runtime_error(path + ": " + error);
  return zones;
}

void WriteZones(const std::string& path, const ZoneSet& zones) {
  if (const std::string error = ValidateZones(zones); !error.empty()) throw std::runtime_error(path + ": " + error);
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  const auto points = [&out](const std::vector<Eigen::Vector2d>& ps) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const Eigen::Vector2d& p : ps) out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
    out << YAML::EndSeq;
  };
  out << YAML::BeginMap << YAML::Key << "version" << YAML::Value << 1 << YAML::Key << "frame" << YAML::Value << "map";
  out << YAML::Key << "no_go" << YAML::Value << YAML::BeginSeq;
  for (const NoGoZone& z : zones.no_go) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << z.name << YAML::Key << "polygon" << YAML::Value;
    points(z.polygon);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "virtual_walls" << YAML::Value << YAML::BeginSeq;
  for (const VirtualWall& w : zones.walls) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << w.name << YAML::Key << "points" << YAML::Value;
    points(w.points);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "speed_limits" << YAML::Value << YAML::BeginSeq;
  for (const SpeedZone& z : zones.speed) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << z.name << YAML::Key << "polygon" << YAML::Value;
    points(z.polygon);
    out << YAML::Key << "max_speed" << YAML::Value << z.max_speed << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  io::WriteFileAtomically(path, std::string(out.c_str()) + "\n");
}

std::string ZonesPathFor(const std::string& map_path) {
  std::string stem = map_path;
  const std::size_t dot = stem.rfind('.');
  const std::size_t slash = stem.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  return stem + ".zones.yaml";
}

}  // namespace classmate::nav
