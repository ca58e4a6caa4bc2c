#include "engine/slam/slam_snapshot.h"

namespace classmate::slam {

const char* ModeName(SlamMode mode) {
  switch (mode) {
    case SlamMode::kMapping:
      return "mapping";
    case SlamMode::kLocalization:
      return "localization";
    case SlamMode::kContinueMapping:
      return "continue mapping";
  }
  return "unknown";
}

const char* TrackingName(TrackingState state) {
  switch (state) {
    case TrackingState::kInitializing:
      return "initializing";
    case TrackingState::kTracking:
      return "tracking";
    case TrackingState::kLost:
      return "lost";
  }
  return "unknown";
}

}  // namespace classmate::slam
