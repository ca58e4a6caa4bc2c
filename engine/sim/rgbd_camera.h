#pragma once
// A simulated RGB-D camera (Intel RealSense D455 profile): a colour image with
// shaded materials and textured posters, and a registered depth image with
// noise growing with z^2 and no depth on glass, dark or too-near surfaces.
// Frames are in the optical convention (z forward, x right, y down).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/sim/mesh.h"
#include "engine/sim/random.h"
#include "engine/sim/rasterizer.h"

namespace classmate::sim {

struct CameraProfile {
  std::string name = "realsense_d455";
  int width = 320;
  int height = 240;
  double rate_hz = 15.0;     ///< 15..30 Hz
  double hfov_deg = 87.0;
  double vfov_deg = 58.0;
  double depth_min = 0.4;    ///< m; nearer: no depth
  double depth_max = 6.0;    ///< m; further: no depth
  /// Depth noise sigma = coefficient * z^2 (D455: <= 2 % at 4 m -> 0.005 / m).
  double depth_noise_coefficient = 0.005;

  static CameraProfile RealsenseD455(int width = 320, int height = 240, double rate_hz = 15.0);
  CameraIntrinsics Intrinsics() const;
};

/// Where the camera sits relative to the LiDAR (seed 001, eq. 2): a point S
/// in the camera's optical frame is S_g = delta * S + epsilon in the LiDAR
/// frame. Configured as the camera body's position and roll/pitch/yaw (ROS
/// convention, x forward, y left, z up; positive pitch looks down).
struct CameraMount {
  Eigen::Vector3d epsilon = Eigen::Vector3d(0.05, 0.0, 0.45);  ///< m
  double roll_deg = 0.0, pitch_deg = 5.0, yaw_deg = 0.0;

  Eigen::Matrix3d Delta() const;              ///< rotation optical -> LiDAR
  Eigen::Isometry3d LidarFromCamera() const;  ///< [delta | epsilon]
};

/// A child as the camera sees it.
struct ChildBody {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.2, height = 1.0;
  world::Rgb color;
  int object_id = 0;
};

class RgbdCamera {
 public:
  RgbdCamera(const world::World& world, const CameraProfile& profile, const Random& rng);

  /// Renders the world and the children seen from `map_from_camera`.
  void Render(double stamp, const Eigen::Isometry3d& map_from_camera,
              const std::vector<ChildBody>& children, RgbdFrame* frame, FrameTruth* truth);

  const CameraProfile& profile() const { return profile_; }
  const CameraIntrinsics& intrinsics() const { return k_; }

 private:
  void DrawMesh(const Mesh& mesh, std::int32_t surface_offset, const Eigen::Matrix3f& R,
                const Eigen::Vector3f& t);
  void Shade(const Eigen::Isometry3d& map_from_camera, RgbdFrame* frame, FrameTruth* truth);
  // What the shading pass needs of a surface, precomputed once per surface.
  struct ShadeInfo {
    Surface::Kind kind = Surface::Kind::kPlain;
    std::uint8_t cls = 0;
    std::uint16_t object_id = 0;
    bool has_depth = true;
    float brightness = 1.0f;
    world::Rgb shaded;  // colour with lighting (and glass tint) applied
    const Surface* surface = nullptr;
  };
  void BuildShading(const Mesh& mesh, std::vector<ShadeInfo>* out) const;

  const world::World& world_;
  CameraProfile profile_;
  CameraIntrinsics k_;
  Random rng_;
  Mesh static_mesh_;
  Mesh dynamic_mesh_;
  Rasterizer raster_;
  std::vector<Eigen::Vector3f> cam_vertices_;
  std::vector<ShadeInfo> shading_;  // static surfaces, then this frame's children
  std::size_t n_static_shading_ = 0;
  Eigen::Vector4f side_planes_[4];  // frustum sides in the camera frame (n, 0)
};

}  // namespace classmate::sim
