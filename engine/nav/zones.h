#pragma once
// The teacher's zones, vector data in the map frame stored with the map:
// no-go polygons and virtual walls (lethal in the keepout layer) and
// speed-limit polygons (the speed layer). File: `STEM.zones.yaml` beside the
// map (docs/navigation.md):
//
//   version: 1
//   frame: map
//   no_go:          [{name: kitchen, polygon: [[x, y], [x, y], [x, y], ...]}]
//   virtual_walls:  [{name: door, points: [[x, y], [x, y], ...]}]
//   speed_limits:   [{name: reading corner, polygon: [...], max_speed: 0.2}]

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

/// @throws std::runtime_error naming the file, the zone and the field; a
/// missing file is an error too (callers decide whether that means "none").
ZoneSet ReadZones(const std::string& path);
/// Validates, then writes atomically. @throws std::runtime_error.
void WriteZones(const std::string& path, const ZoneSet& zones);

/// `STEM.zones.yaml` for a map `STEM.yaml`, `STEM.cmap` or `STEM`.
std::string ZonesPathFor(const std::string& map_path);

}  // namespace classmate::nav
