#pragma once
// What a teacher adds to a map, stored beside it (`STEM.site.yaml` for a
// map `STEM.yaml` / `STEM.cmap`): named places, the zones (zones.h) and the
// map edits — brush strokes and straight walls that erase specks and ghosts
// or paint walls and free floor. Edits are kept as strokes, not pixels, so
// that they apply again to every new map SLAM publishes and undo is exact.
//
//   version: 1
//   frame: map
//   places:        [{name: craft table, pose: [x, y, yaw_deg]}]
//   no_go / virtual_walls / speed_limits: as zones.h
//   edits:         [{paint: free|wall|unknown, radius: 0.1, points: [[x, y], ...]},
//                   {paint: wall, line: [[x, y], [x, y]], width: 0.05}]

#include <string>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/nav/zones.h"

namespace classmate::nav {

struct Place {
  std::string name;
  Rigid2 pose;  ///< map
};

struct MapEdit {
  enum class Paint { kFree, kWall, kUnknown };
  Paint paint = Paint::kFree;
  /// A brush stroke: discs of `radius` along the polyline `points`; or, when
  /// `line` is set, a straight wall of `width` between points[0] and points[1].
  std::vector<Eigen::Vector2d> points;
  double radius = 0.1;  ///< m (brush) or half the width (line)
  bool line = false;
};
inline bool operator==(const MapEdit& a, const MapEdit& b) {
  return a.paint == b.paint && a.points == b.points && a.radius == b.radius && a.line == b.line;
}
inline bool operator!=(const MapEdit& a, const MapEdit& b) { return !(a == b); }

struct MapSidecar {
  std::vector<Place> places;
  ZoneSet zones;
  std::vector<MapEdit> edits;
  const Place* FindPlace(const std::string& name) const;
};

/// Paints the edits, in order, into `map` (cells outside it are ignored).
void ApplyEdits(const std::vector<MapEdit>& edits, OccupancyGrid* map);

/// Empty when usable, else what is wrong (names unique and non-empty, finite
/// poses, the zones valid, edits with points and a radius in (0, 5] m).
std::string ValidateSidecar(const MapSidecar& sidecar);
/// @throws std::runtime_error naming the file and the entry.
MapSidecar ReadSidecar(const std::string& path);
/// Validates, then writes atomically (a bad sidecar leaves the old file).
void WriteSidecar(const std::string& path, const MapSidecar& sidecar);
/// `STEM.site.yaml` for a map `STEM.yaml`, `STEM.cmap` or `STEM`.
std::string SidecarPathFor(const std::string& map_path);

}  // namespace classmate::nav
