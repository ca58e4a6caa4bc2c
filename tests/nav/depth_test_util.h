#pragma once
// A tiny depth camera for the navigation tests: boxes on a floor, ray cast
// into an RgbdFrame (z-depth in millimetres, as the RealSense and the
// simulator give it), from a camera on the robot.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::nav::testing {

struct Box3 {
  Eigen::Vector3d lo, hi;
};

/// The optical frame (z forward, x right, y down) of a camera `height` m
/// above the floor on a robot at `base`, looking ahead, pitched down by `pitch` rad.
inline Eigen::Isometry3d CameraOnRobot(const Rigid2& base, double height = 0.65, double pitch = 5.0 * M_PI / 180.0) {
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(base.x, base.y, height);
  t.linear() = (Eigen::AngleAxisd(base.theta, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix() *
               body_from_optical;
  return t;
}

/// What a 87 x 58 degree camera of `width` x `height` pixels sees of the floor and `boxes`.
inline RgbdFrame RenderDepth(const Eigen::Isometry3d& map_from_camera, const std::vector<Box3>& boxes, int width = 320,
                             int height = 240) {
  RgbdFrame f;
  f.intrinsics.width = width;
  f.intrinsics.height = height;
  f.intrinsics.fx = 0.5 * width / std::tan(0.5 * 87.0 * M_PI / 180.0);
  f.intrinsics.fy = 0.5 * height / std::tan(0.5 * 58.0 * M_PI / 180.0);
  f.intrinsics.cx = 0.5 * (width - 1);
  f.intrinsics.cy = 0.5 * (height - 1);
  f.depth.assign(static_cast<std::size_t>(width) * height, 0);
  const Eigen::Vector3d o = map_from_camera.translation();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // z-depth = ray parameter, with the optical ray's z set to 1.
      const Eigen::Vector3d d = map_from_camera.linear() *
                                Eigen::Vector3d((u - f.intrinsics.cx) / f.intrinsics.fx, (v - f.intrinsics.cy) / f.intrinsics.fy, 1.0);
      double best = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();
      for (const Box3& b : boxes) {
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            if (o[a] < b.lo[a] || o[a] > b.hi[a]) t0 = t1 + 1;
            continue;
          }
          double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 <= t1 && t0 > 0) best = std::min(best, t0);
      }
      if (best >= 0.4 && best <= 6.0) f.depth[static_cast<std::size_t>(v) * width + u] = static_cast<std::uint16_t>(std::lround(best * 1000));
    }
  }
  return f;
}

}  // namespace classmate::nav::testing
