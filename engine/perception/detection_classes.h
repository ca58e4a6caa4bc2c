#pragma once
// The classes the detector recognises, and how the simulator's ground-truth
// classes map onto them. Index order is the model's output order and the
// order of resources/models/classmate_detector.names.

#include <array>
#include <optional>
#include <string>

#include "engine/world/world.h"

namespace classmate::perception {

inline constexpr int kNumClasses = 5;
enum class DetectedClass : int { kChild = 0, kChair = 1, kTable = 2, kToy = 3, kShelf = 4 };

/// "child", "chair", "table", "toy", "shelf".
const std::array<std::string, kNumClasses>& ClassNames();

/// The detector's class of a world object; none for walls, floor, mats,
/// books, posters and other things (they are background to the detector).
/// Shelves and cubbies are one class: both are boxes against a wall.
std::optional<DetectedClass> DetectedClassOf(world::ObjectClass cls);

}  // namespace classmate::perception
