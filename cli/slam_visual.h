#pragma once
// `classmate slam` on a session with the camera: the RGB-D links of
// engine/rgbd/visual_links.h between its keyframes.

#include <string>
#include <vector>

#include "engine/io/log_data.h"
#include "engine/rgbd/visual_links.h"
#include "engine/slam/scan_trajectory.h"

namespace classmate::cli {

struct VisualLinkRun {
  std::vector<rgbd::VisualLink> links;  ///< between frame stamps, in order of stamp_to
  rgbd::VisualLinkStats stats;
  double seconds = 0.0;  ///< wall time spent registering
  int in_graph = 0;      ///< links the caller added to the graph (set by the caller)
};

/// Whether `path` is a session recorded with the camera on and its mount
/// known (what LinkSessionFrames needs). @throws io::SessionError
bool SessionHasCamera(const std::string& path);

/// Reads the session's RGB-D frames and links its keyframes, with the
/// laser-only trajectory `laser` (slam::Slam2D's, same log) as the motion
/// estimate; frames it does not cover are skipped. A file that is not a
/// session, or a session without frames or without the camera's mount,
/// gives no links.
/// @throws io::SessionError for a corrupt session.
VisualLinkRun LinkSessionFrames(const std::string& path, const io::LogData& log,
                                const std::vector<slam::TrajectoryPose>& laser);

}  // namespace classmate::cli
