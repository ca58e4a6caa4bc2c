#pragma once
// Recognition joined with the laser's tracks: the navigator's obstacle list.
// A laser track near an obstacle perception recognised takes its verdict
// (person, or furniture/toy: not a person unless it moves); a recognised
// person the laser does not track (hidden behind furniture, or between
// scans' clusters) joins the list on its own, carried to `now` at its
// velocity. Recognised furniture the laser does not track is the costmap's
// business (its static and depth layers), not the controller's.

#include <vector>

#include "engine/nav/tracked_obstacle.h"

namespace classmate::nav {

struct RecognitionMergeConfig {
  double max_age = 0.5;  ///< s: older recognitions are not used
  double gap = 0.3;      ///< m between the two discs' edges that still makes them one obstacle
};

/// Ids of recognised-only persons (below every laser track's id).
inline constexpr int kRecognisedIdBase = -1000;

std::vector<TrackedObstacle> MergeRecognition(const std::vector<TrackedObstacle>& laser_tracks,
                                              const std::vector<RecognisedObstacle>& recognised,
                                              double now,
                                              const RecognitionMergeConfig& config = {});

}  // namespace classmate::nav
