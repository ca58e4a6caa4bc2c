#pragma once
// What RGB-D odometry computes once per frame: a depth pyramid with vertex
// and normal maps for the dense stage, ORB features lifted to 3D for the
// sparse one. Internal to engine/rgbd (OpenCV types).

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/rgbd/rgbd_odometry.h"

namespace classmate::rgbd {

/// A pinhole camera at one pyramid level (fy may be negative).
struct Pinhole {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  Pinhole HalfSize() const;
  Eigen::Vector3f BackProject(double u, double v, float z) const {
    return {static_cast<float>((u - cx) * z / fx), static_cast<float>((v - cy) * z / fy), z};
  }
};

/// One pyramid level. Invalid pixels hold NaN in every coordinate.
struct PyramidLevel {
  Pinhole camera;
  std::vector<Eigen::Vector3f> vertices;  ///< optical frame, m
  std::vector<Eigen::Vector3f> normals;   ///< unit, facing the camera
  int valid = 0;                          ///< pixels with a vertex and a normal
  /// Grey level in [0, 1] and its central-difference gradient per pixel
  /// (empty for a frame without colour): ICP's photometric term.
  std::vector<float> intensity, grad_u, grad_v;
  bool Valid(int index) const { return !std::isnan(normals[static_cast<std::size_t>(index)].x()); }
};

class PreparedFrame {
 public:
  std::vector<PyramidLevel> levels;  ///< [0] full resolution
  /// ORB features with depth, strongest first, in the optical frame; two
  /// sets: the strongest few away from depth edges for the quick match of
  /// near frames, and all of them for a wide baseline.
  struct Features {
    std::vector<Eigen::Vector3f> points;
    cv::Mat descriptors;  ///< one row per point (CV_8U, 32 bytes)
  };
  Features quick, all;
};

}  // namespace classmate::rgbd
