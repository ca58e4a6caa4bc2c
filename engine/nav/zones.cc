#include "engine/nav/zones.h"

#include <cmath>

#include "engine/nav/map_sidecar.h"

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

ZoneSet ReadZones(const std::string& path) { return ReadSidecar(path).zones; }

void WriteZones(const std::string& path, const ZoneSet& zones) {
  MapSidecar sidecar;
  sidecar.zones = zones;
  WriteSidecar(path, sidecar);
}

}  // namespace classmate::nav
