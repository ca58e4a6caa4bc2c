#pragma once
// The teacher's zones, vector data in the map frame stored with the map:
// no-go polygons and virtual walls (lethal in the keepout layer) and
// speed-limit polygons (the speed layer). They are stored in the map's
// sidecar file with the places and edits (map_sidecar.h).

#include <string>
#include <vector>

#include "engine/nav/polygon.h"

namespace classmate::nav {

struct NoGoZone {
  std::string name;
  Polygon2 polygon;
};

struct VirtualWall {
  std::string name;
  std::vector<Eigen::Vector2d> points;  ///< a polyline, at least two points
};

struct SpeedZone {
  std::string name;
  Polygon2 polygon;
  double max_speed = 0.2;  ///< m/s
};

struct ZoneSet {
  std::vector<NoGoZone> no_go;
  std::vector<VirtualWall> walls;
  std::vector<SpeedZone> speed;
  bool empty() const { return no_go.empty() && walls.empty() && speed.empty(); }
};

/// Empty when the zones are usable, else what is wrong, naming the zone
/// (fewer than 3 vertices, zero area, self-crossing edges, a coordinate that
/// is not finite, a speed that is not positive).
std::string ValidateZones(const ZoneSet& zones);

/// A sidecar file's zones (map_sidecar.h). @throws std::runtime_error.
ZoneSet ReadZones(const std::string& path);
/// A sidecar holding only `zones`, written atomically. @throws std::runtime_error.
void WriteZones(const std::string& path, const ZoneSet& zones);

}  // namespace classmate::nav
