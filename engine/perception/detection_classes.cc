#include "engine/perception/detection_classes.h"

namespace classmate::perception {

const std::array<std::string, kNumClasses>& ClassNames() {
  static const std::array<std::string, kNumClasses> names = {"child", "chair", "table", "toy",
                                                             "shelf"};
  return names;
}

std::optional<DetectedClass> DetectedClassOf(world::ObjectClass cls) {
  switch (cls) {
    case world::ObjectClass::kChild:
      return DetectedClass::kChild;
    case world::ObjectClass::kChair:
      return DetectedClass::kChair;
    case world::ObjectClass::kTable:
      return DetectedClass::kTable;
    case world::ObjectClass::kToy:
      return DetectedClass::kToy;
    case world::ObjectClass::kShelf:
    case world::ObjectClass::kCubby:
      return DetectedClass::kShelf;
    default:
      return std::nullopt;
  }
}

}  // namespace classmate::perception
