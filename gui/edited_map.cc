#include "gui/edited_map.h"

namespace classmate::gui {

void EditedMap::SetEdits(std::vector<nav::MapEdit> edits) {
  edits_ = std::move(edits);
  ++revision_;
}

std::shared_ptr<const OccupancyGrid> EditedMap::Apply(const std::shared_ptr<const OccupancyGrid>& map) {
  if (!map || edits_.empty()) return map;
  if (map != source_ || edited_revision_ != revision_ || !edited_) {
    auto copy = std::make_shared<OccupancyGrid>(*map);
    nav::ApplyEdits(edits_, copy.get());
    source_ = map;
    edited_ = std::move(copy);
    edited_revision_ = revision_;
  }
  return edited_;
}

}  // namespace classmate::gui
