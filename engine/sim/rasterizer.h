#pragma once
// A z-buffer triangle rasterizer for the depth camera: it keeps, per pixel,
// the inverse depth (1/z, exact for planar faces) and the nearest surface.
// Pixel centres are at integer coordinates (OpenCV convention):
//   u = fx * x / z + cx,  v = fy * y / z + cy.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "engine/common/sensor_data.h"

namespace classmate::sim {

class Rasterizer {
 public:
  static constexpr std::int32_t kEmpty = -1;

  /// Sizes the buffers for `k` and clears them.
  void Reset(const CameraIntrinsics& k, float near_z);
  /// Draws one triangle given in the camera's optical frame (z forward).
  void Draw(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
            std::int32_t surface);

  const std::vector<float>& inverse_depth() const { return inv_z_; }
  const std::vector<std::int32_t>& surfaces() const { return surface_; }

 private:
  struct Plane {
    float dwdx, dwdy, wc;  // 1/z = dwdx * u + dwdy * v + wc
  };
  void DrawProjected(const Eigen::Vector3f* v, const Plane& plane, std::int32_t surface);
  CameraIntrinsics k_;
  float near_ = 0.05f;
  std::vector<float> inv_z_;
  std::vector<std::int32_t> surface_;
};

}  // namespace classmate::sim
