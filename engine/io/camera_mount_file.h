#pragma once
// The camera mount file: where the RGB-D camera sits on the LiDAR
// (laser_from_camera, engine/common/camera_mount.h), as `classmate
// calibrate --write` writes it and `classmate sim` and `classmate-robot`
// read it (--camera-mount-file). YAML:
//
//   camera_mount: {x: 0.05, y: 0, z: 0.45, roll_deg: 0, pitch_deg: 5, yaw_deg: 0}
//   sigma: {x: 0.0002, ...}   # optional: one standard deviation of each
//   source: "s.cms"           # optional: what it was estimated from

#include <optional>
#include <stdexcept>
#include <string>

#include "engine/common/camera_mount.h"

namespace classmate::io {

class CameraMountFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraMountFile {
  MountPose mount;
  std::optional<MountPose> sigma;  ///< same units: m and degrees
  std::string source;
};

/// Writes atomically (a temporary file, then a rename). Throws std::runtime_error.
void WriteCameraMountFile(const std::string& path, const CameraMountFile& file);

/// Throws CameraMountFileError naming the file and the field: unreadable,
/// not YAML, a field missing or not a number, |x|, |y|, |z| > 2 m or an
/// angle beyond 180 degrees.
CameraMountFile ReadCameraMountFile(const std::string& path);

}  // namespace classmate::io
