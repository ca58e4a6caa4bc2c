#include "engine/nav/map_sidecar.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "engine/io/trajectory_io.h"

namespace classmate::nav {
namespace {

constexpr double kDegree = M_PI / 180.0;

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

YAML::Node List(const YAML::Node& root, const char* key, const std::string& path) {
  const YAML::Node n = root[key];
  if (n && !n.IsSequence()) throw std::runtime_error(path + ": '" + key + "' must be a list");
  return n;
}

MapEdit::Paint ParsePaint(const std::string& s, const std::string& where) {
  if (s == "free") return MapEdit::Paint::kFree;
  if (s == "wall") return MapEdit::Paint::kWall;
  if (s == "unknown") return MapEdit::Paint::kUnknown;
  throw std::runtime_error(where + ": paint must be free, wall or unknown, not '" + s + "'");
}

const char* PaintName(MapEdit::Paint p) {
  switch (p) {
    case MapEdit::Paint::kFree: return "free";
    case MapEdit::Paint::kWall: return "wall";
    case MapEdit::Paint::kUnknown: return "unknown";
  }
  return "free";
}

void EmitPoints(YAML::Emitter& out, const std::vector<Eigen::Vector2d>& ps) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const Eigen::Vector2d& p : ps) out << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
  out << YAML::EndSeq;
}

// Cells within `radius` of the segment a-b.
template <typename Visit>
void ForEachCellNearSegment(const MapLimits& limits, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                            Visit&& visit) {
  const Eigen::Vector2d lo = a.cwiseMin(b) - Eigen::Vector2d::Constant(radius);
  const Eigen::Vector2d hi = a.cwiseMax(b) + Eigen::Vector2d::Constant(radius);
  const Eigen::Array2i c0 = limits.CellOf(lo).max(Eigen::Array2i(0, 0));
  const Eigen::Array2i c1 = limits.CellOf(hi).min(Eigen::Array2i(limits.width - 1, limits.height - 1));
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  for (int y = c0.y(); y <= c1.y(); ++y) {
    for (int x = c0.x(); x <= c1.x(); ++x) {
      const Eigen::Vector2d p = limits.CenterOf({x, y});
      const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((a + t * ab - p).norm() <= radius) visit(Eigen::Array2i(x, y));
    }
  }
}

}  // namespace

const Place* MapSidecar::FindPlace(const std::string& name) const {
  for (const Place& p : places) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void ApplyEdits(const std::vector<MapEdit>& edits, OccupancyGrid* map) {
  const MapLimits& limits = map->limits;
  for (const MapEdit& e : edits) {
    const std::int8_t value = e.paint == MapEdit::Paint::kWall ? 100 : (e.paint == MapEdit::Paint::kFree ? 0 : -1);
    const auto paint = [&](const Eigen::Array2i& cell) { map->cells[limits.Index(cell)] = value; };
    // A line is one segment; a stroke is its polyline (a single point a dot).
    const std::size_t n = e.line ? std::min<std::size_t>(2, e.points.size()) : e.points.size();
    // The cells the polyline crosses are always painted, so a wall thinner
    // than a cell still closes (no gap between cell centres).
    const auto paint_inside = [&](const Eigen::Array2i& cell) {
      if (limits.Contains(cell)) paint(cell);
    };
    if (n >= 1) paint_inside(limits.CellOf(e.points[0]));
    if (n == 1) ForEachCellNearSegment(limits, e.points[0], e.points[0], e.radius, paint);
    for (std::size_t i = 1; i < n; ++i) {
      ForEachCellNearSegment(limits, e.points[i - 1], e.points[i], e.radius, paint);
      TraverseRay(limits, e.points[i - 1], e.points[i], paint_inside);
      paint_inside(limits.CellOf(e.points[i]));
    }
  }
}

std::string ValidateSidecar(const MapSidecar& s) {
  std::set<std::string> names;
  for (const Place& p : s.places) {
    if (p.name.empty()) return "a place has no name";
    if (!names.insert(p.name).second) return "two places are called '" + p.name + "'";
    if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y) || !std::isfinite(p.pose.theta)) {
      return "place '" + p.name + "': the pose is not finite";
    }
  }
  if (std::string e = ValidateZones(s.zones); !e.empty()) return e;
  for (std::size_t i = 0; i < s.edits.size(); ++i) {
    const MapEdit& e = s.edits[i];
    const std::string what = "edit " + std::to_string(i + 1);
    if (e.points.empty() || (e.line && e.points.size() != 2)) return what + ": a stroke needs points, a line two";
    if (!(e.radius > 0.0 && e.radius <= 5.0)) return what + ": the radius must be in (0, 5] m";
    for (const Eigen::Vector2d& p : e.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return what + ": a point is not finite";
    }
  }
  return "";
}

MapSidecar ReadSidecar(const std::string& path) {
  MapSidecar s;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    CheckKeys(root, {"version", "frame", "places", "no_go", "virtual_walls", "speed_limits", "edits"}, path);
    if (!root["version"] || root["version"].as<int>() != 1) {
      throw std::runtime_error(path + ": 'version: 1' expected (a sidecar of another version or not one at all)");
    }
    if (root["frame"] && root["frame"].as<std::string>() != "map") {
      throw std::runtime_error(path + ": places and zones must be in the 'map' frame");
    }
    std::size_t i = 0;
    for (const YAML::Node& p : List(root, "places", path)) {
      const std::string where = path + ": places[" + std::to_string(i++) + "]";
      CheckKeys(p, {"name", "pose"}, where);
      const YAML::Node pose = p["pose"];
      if (!pose || !pose.IsSequence() || pose.size() != 3) throw std::runtime_error(where + ": pose must be [x, y, yaw_deg]");
      s.places.push_back({p["name"] ? p["name"].as<std::string>() : "",
                          Rigid2(pose[0].as<double>(), pose[1].as<double>(), pose[2].as<double>() * kDegree)});
    }
    i = 0;
    for (const YAML::Node& z : List(root, "no_go", path)) {
      const std::string where = path + ": no_go[" + std::to_string(i) + "]";
      CheckKeys(z, {"name", "polygon"}, where);
      s.zones.no_go.push_back({NameOf(z, "no-go zone", i++), Points(z["polygon"], where + ".polygon")});
    }
    i = 0;
    for (const YAML::Node& w : List(root, "virtual_walls", path)) {
      const std::string where = path + ": virtual_walls[" + std::to_string(i) + "]";
      CheckKeys(w, {"name", "points"}, where);
      s.zones.walls.push_back({NameOf(w, "virtual wall", i++), Points(w["points"], where + ".points")});
    }
    i = 0;
    for (const YAML::Node& z : List(root, "speed_limits", path)) {
      const std::string where = path + ": speed_limits[" + std::to_string(i) + "]";
      CheckKeys(z, {"name", "polygon", "max_speed"}, where);
      if (!z["max_speed"]) throw std::runtime_error(where + ": 'max_speed' (m/s) missing");
      s.zones.speed.push_back({NameOf(z, "speed zone", i++), Points(z["polygon"], where + ".polygon"),
                               z["max_speed"].as<double>()});
    }
    i = 0;
    for (const YAML::Node& e : List(root, "edits", path)) {
      const std::string where = path + ": edits[" + std::to_string(i++) + "]";
      CheckKeys(e, {"paint", "radius", "points", "line", "width"}, where);
      MapEdit edit;
      edit.paint = ParsePaint(e["paint"] ? e["paint"].as<std::string>() : "", where);
      if (e["line"]) {
        edit.line = true;
        edit.points = Points(e["line"], where + ".line");
        edit.radius = 0.5 * (e["width"] ? e["width"].as<double>() : 0.05);
      } else {
        edit.points = Points(e["points"], where + ".points");
        edit.radius = e["radius"] ? e["radius"].as<double>() : 0.1;
      }
      s.edits.push_back(std::move(edit));
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (const std::string error = ValidateSidecar(s); !error.empty()) throw std::runtime_error(path + ": " + error);
  return s;
}

void WriteSidecar(const std::string& path, const MapSidecar& s) {
  if (const std::string error = ValidateSidecar(s); !error.empty()) throw std::runtime_error(path + ": " + error);
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "version" << YAML::Value << 1 << YAML::Key << "frame" << YAML::Value << "map";
  out << YAML::Key << "places" << YAML::Value << YAML::BeginSeq;
  for (const Place& p : s.places) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << p.name << YAML::Key << "pose" << YAML::Value
        << YAML::Flow << YAML::BeginSeq << p.pose.x << p.pose.y << p.pose.theta / kDegree << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "no_go" << YAML::Value << YAML::BeginSeq;
  for (const NoGoZone& z : s.zones.no_go) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << z.name << YAML::Key << "polygon" << YAML::Value;
    EmitPoints(out, z.polygon);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "virtual_walls" << YAML::Value << YAML::BeginSeq;
  for (const VirtualWall& w : s.zones.walls) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << w.name << YAML::Key << "points" << YAML::Value;
    EmitPoints(out, w.points);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "speed_limits" << YAML::Value << YAML::BeginSeq;
  for (const SpeedZone& z : s.zones.speed) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << z.name << YAML::Key << "polygon" << YAML::Value;
    EmitPoints(out, z.polygon);
    out << YAML::Key << "max_speed" << YAML::Value << z.max_speed << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "edits" << YAML::Value << YAML::BeginSeq;
  for (const MapEdit& e : s.edits) {
    out << YAML::BeginMap << YAML::Key << "paint" << YAML::Value << PaintName(e.paint);
    if (e.line) {
      out << YAML::Key << "line" << YAML::Value;
      EmitPoints(out, e.points);
      out << YAML::Key << "width" << YAML::Value << 2.0 * e.radius;
    } else {
      out << YAML::Key << "radius" << YAML::Value << e.radius << YAML::Key << "points" << YAML::Value;
      EmitPoints(out, e.points);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  io::WriteFileAtomically(path, std::string(out.c_str()) + "\n");
}

std::string SidecarPathFor(const std::string& map_path) {
  std::string stem = map_path;
  const std::size_t dot = stem.rfind('.');
  const std::size_t slash = stem.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem.resize(dot);
  return stem + ".site.yaml";
}

}  // namespace classmate::nav
