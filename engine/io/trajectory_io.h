#pragma once
// Trajectory files: one line per pose, `timestamp x y theta` (seconds with
// microsecond precision, metres, radians).

#include <string>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::io {

struct StampedPose {
  double stamp = 0.0;
  Rigid2 pose;
};

/// Writes atomically (temporary file, then rename). Throws std::runtime_error.
void WriteTrajectory(const std::string& path, const std::vector<StampedPose>& poses);

/// Throws std::runtime_error naming the line of a malformed entry.
std::vector<StampedPose> ReadTrajectory(const std::string& path);

/// Writes `contents` to `path` through a temporary file in the same folder and
/// a rename, so that readers never see a half-written file; on failure the
/// temporary file is removed and `path` is as it was. Throws std::runtime_error.
void WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace classmate::io
