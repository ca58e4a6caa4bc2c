#pragma once
// The SLAM map with the teacher's edits painted in (engine/nav ApplyEdits:
// specks and ghosts erased, walls and free floor painted), as the map view
// draws it and the navigator plans on it. Edits are strokes, so they apply
// again to every map SLAM publishes. A copy is made only when the map or the
// edits change; otherwise the last one is returned. Not thread-safe: one per
// user (the map view on the GUI thread, the navigation session under its lock).

#include <cstdint>
#include <memory>
#include <vector>

#include "engine/common/grid.h"
#include "engine/nav/map_sidecar.h"

namespace classmate::gui {

class EditedMap {
 public:
  /// The edits from now on.
  void SetEdits(std::vector<nav::MapEdit> edits);
  /// `map` with the edits (itself when there are none; null stays null).
  std::shared_ptr<const OccupancyGrid> Apply(const std::shared_ptr<const OccupancyGrid>& map);
  const std::vector<nav::MapEdit>& edits() const { return edits_; }

 private:
  std::vector<nav::MapEdit> edits_;
  std::uint64_t revision_ = 0;
  std::shared_ptr<const OccupancyGrid> source_, edited_;
  std::uint64_t edited_revision_ = 0;
};

}  // namespace classmate::gui
