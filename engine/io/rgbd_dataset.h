#pragma once
// RGB-D datasets on disk, in the three layouts the field uses:
//
// - "tum" (TUM RGB-D benchmark): rgb.txt and depth.txt ("stamp path" lines,
//   '#' comments), associated by nearest stamp within 20 ms;
//   groundtruth.txt ("stamp tx ty tz qx qy qz qw", camera to world),
//   interpolated at the depth stamp. Depth uint16, 5000 per metre.
//   Also the flat form "N.png" + "N_depth.png" (no poses).
// - "redwood" (Open3D's test data, Redwood/Choi et al.): color/ and depth/
//   with matching stems (or rgbd.match: "depth/x.png color/x.jpg" lines),
//   camera intrinsics in an Open3D camera JSON (intrinsic_matrix column
//   major), reference poses in trajectory.log (Open3D log: "i j n", then a
//   4x4 camera-to-world matrix). Depth uint16, 1000 per metre.
// - "icl-nuim" (Handa et al. 2014): color/N.png, depth/N.png, pose.txt
//   ("tx ty tz qx qy qz qw" per frame, camera to world). Depth uint16, 5000
//   per metre; intrinsics fx 481.2, fy -480.0 (its y axis is flipped),
//   cx 319.5, cy 239.5.
//
// Intrinsics the folder does not give come from the layout's defaults
// (documented in docs/evaluation.md) and can be overridden by the caller.

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/sensor_data.h"

namespace classmate::io {

class RgbdDatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RgbdDatasetFrame {
  double stamp = 0.0;  ///< s (the frame's index where the layout has no stamps)
  std::string color_path, depth_path;
  std::optional<Eigen::Isometry3d> world_from_camera;  ///< reference pose, if the dataset has one
};

struct RgbdDataset {
  std::string layout;  ///< "tum", "redwood" or "icl-nuim"
  std::string root;
  CameraIntrinsics intrinsics;
  double depth_scale = 1000.0;  ///< depth units per metre
  std::vector<RgbdDatasetFrame> frames;
  std::vector<std::string> warnings;  ///< what was skipped, and why
};

/// Reads the folder's index (not the images). Throws RgbdDatasetError naming
/// the file and line of what is wrong, or saying which layout was expected.
RgbdDataset OpenRgbdDataset(const std::string& dir);

/// Loads frame `index`: colour as RGB, depth as stored. Throws
/// RgbdDatasetError for an unreadable image or one whose size or type does
/// not match the dataset's.
RgbdFrame LoadRgbdFrame(const RgbdDataset& dataset, std::size_t index);

}  // namespace classmate::io
