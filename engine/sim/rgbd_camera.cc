#include "engine/sim/rgbd_camera.h"

#include <algorithm>
#include <cmath>

#include "engine/common/camera_mount.h"
#include "engine/sim/texture.h"

namespace classmate::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr float kNear = 0.02f;

world::Rgb Scale(world::Rgb c, float k) {
  auto ch = [k](std::uint8_t v) {
    const float x = static_cast<float>(v) * k;
    return static_cast<std::uint8_t>(x > 255.0f ? 255.0f : x);
  };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

}  // namespace

CameraProfile CameraProfile::RealsenseD455(int width, int height, double rate_hz) {
  CameraProfile p;
  p.width = width;
  p.height = height;
  p.rate_hz = rate_hz;
  return p;
}

CameraIntrinsics CameraProfile::Intrinsics() const {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = 0.5 * width / std::tan(0.5 * hfov_deg * kDeg);
  k.fy = 0.5 * height / std::tan(0.5 * vfov_deg * kDeg);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Matrix3d CameraMount::Delta() const {
  return LaserFromOpticalRotation(roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg);
}

Eigen::Isometry3d CameraMount::LidarFromCamera() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Delta();
  t.translation() = epsilon;
  return t;
}

RgbdCamera::RgbdCamera(const world::World& world, const CameraProfile& profile, const Random& rng)
    : world_(world), profile_(profile), k_(profile.Intrinsics()), rng_(rng),
      static_mesh_(BuildStaticMesh(world)) {
  // Side planes x <= a z etc., through the outermost pixel edges.
  const double right = (k_.width - 0.5 - k_.cx) / k_.fx, left = (-0.5 - k_.cx) / k_.fx;
  const double bottom = (k_.height - 0.5 - k_.cy) / k_.fy, top = (-0.5 - k_.cy) / k_.fy;
  auto plane = [](double nx, double ny, double nz) {
    const Eigen::Vector3d n = Eigen::Vector3d(nx, ny, nz).normalized();
    return Eigen::Vector4f(static_cast<float>(n.x()), static_cast<float>(n.y()),
                           static_cast<float>(n.z()), 0.0f);
  };
  side_planes_[0] = plane(1, 0, -right);   // outside when > 0
  side_planes_[1] = plane(-1, 0, left);
  side_planes_[2] = plane(0, 1, -bottom);
  side_planes_[3] = plane(0, -1, top);
  BuildShading(static_mesh_, &shading_);
  n_static_shading_ = shading_.size();
}

void RgbdCamera::DrawMesh(const Mesh& mesh, std::int32_t surface_offset, const Eigen::Matrix3f& R,
                          const Eigen::Vector3f& t) {
  cam_vertices_.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) cam_vertices_[i] = R * mesh.vertices[i] + t;
  for (const MeshPart& part : mesh.parts) {
    // Frustum culling of the part's bounding sphere.
    const Eigen::Vector3f c = R * part.center + t;
    if (c.z() < kNear - part.radius) continue;
    bool outside = false;
    for (const auto& pl : side_planes_) {
      if (pl.head<3>().dot(c) > part.radius) {
        outside = true;
        break;
      }
    }
    if (outside) continue;
    for (std::uint32_t k = part.first_triangle; k < part.first_triangle + part.triangle_count; ++k) {
      const Triangle& tri = mesh.triangles[k];
      const Eigen::Vector3f& a = cam_vertices_[tri.a];
      const Surface& f = mesh.surfaces[tri.surface];
      // Back faces look away from the camera.
      if ((R * f.normal).dot(a) >= 0.0f) continue;
      const auto id = surface_offset + static_cast<std::int32_t>(tri.surface);
      if (f.kind == Surface::Kind::kPoster) {
        // Posters hang flush on walls: pull them 2 mm towards the camera so
        // that they win the depth test against the coplanar wall face.
        auto pull = [](const Eigen::Vector3f& p) { return p * (1.0f - 0.002f / p.norm()); };
        raster_.Draw(pull(a), pull(cam_vertices_[tri.b]), pull(cam_vertices_[tri.c]), id);
      } else {
        raster_.Draw(a, cam_vertices_[tri.b], cam_vertices_[tri.c], id);
      }
    }
  }
}

void RgbdCamera::Render(double stamp, const Eigen::Isometry3d& map_from_camera,
                        const std::vector<ChildBody>& children, RgbdFrame* frame,
                        FrameTruth* truth) {
  // Rasterize the static world, then the children, into one z-buffer.
  const Eigen::Isometry3d camera_from_map = map_from_camera.inverse();
  const Eigen::Matrix3f R = camera_from_map.linear().cast<float>();
  const Eigen::Vector3f t = camera_from_map.translation().cast<float>();
  raster_.Reset(k_, kNear);
  DrawMesh(static_mesh_, 0, R, t);
  dynamic_mesh_.Clear();
  for (const ChildBody& c : children) {
    dynamic_mesh_.AddChild(c.center, c.radius, c.height, c.color, c.object_id, 16);
  }
  DrawMesh(dynamic_mesh_, static_cast<std::int32_t>(static_mesh_.surfaces.size()), R, t);

  frame->stamp = stamp;
  frame->intrinsics = k_;
  frame->depth_scale = 1000.0;
  truth->map_from_camera = map_from_camera;
  Shade(map_from_camera, frame, truth);
}

void RgbdCamera::BuildShading(const Mesh& mesh, std::vector<ShadeInfo>* out) const {
  const Eigen::Vector3f light = world_.lighting.direction.normalized().cast<float>();
  const auto ambient = static_cast<float>(world_.lighting.ambient);
  const auto diffuse = static_cast<float>(world_.lighting.diffuse);
  for (const Surface& f : mesh.surfaces) {
    ShadeInfo si;
    si.kind = f.kind;
    si.object_id = static_cast<std::uint16_t>(f.object_id);
    si.cls = static_cast<std::uint8_t>(world_.objects[static_cast<std::size_t>(f.object_id)].cls);
    si.brightness = ambient + diffuse * std::max(0.0f, f.normal.dot(light));
    si.has_depth = f.material == world::Material::kOpaque;
    world::Rgb c = Scale(f.color, si.brightness);
    if (f.material == world::Material::kGlass) {  // a pale blue sheen, no see-through
      c = {static_cast<std::uint8_t>((c.r + 2 * 190) / 3), static_cast<std::uint8_t>((c.g + 2 * 220) / 3),
           static_cast<std::uint8_t>((c.b + 2 * 235) / 3)};
    }
    si.shaded = c;
    si.surface = &f;
    out->push_back(si);
  }
}

void RgbdCamera::Shade(const Eigen::Isometry3d& map_from_camera, RgbdFrame* frame,
                       FrameTruth* truth) {
  const int W = k_.width, H = k_.height;
  const auto n = static_cast<std::size_t>(W) * static_cast<std::size_t>(H);
  frame->rgb.resize(3 * n);
  frame->depth.resize(n);
  truth->object_ids.resize(n);
  truth->classes.resize(n);
  shading_.resize(n_static_shading_);
  BuildShading(dynamic_mesh_, &shading_);

  const Eigen::Matrix3f Rmc = map_from_camera.linear().cast<float>();
  const Eigen::Vector3f cam = map_from_camera.translation().cast<float>();
  // Map-frame ray (z_cam = 1) of pixel (u, v) is r00 + u * du + v * dv.
  const Eigen::Vector3f du = Rmc.col(0) / static_cast<float>(k_.fx);
  const Eigen::Vector3f dv = Rmc.col(1) / static_cast<float>(k_.fy);
  const Eigen::Vector3f r00 = Rmc.col(2) - static_cast<float>(k_.cx) * du - static_cast<float>(k_.cy) * dv;
  const auto zmin = static_cast<float>(profile_.depth_min), zmax = static_cast<float>(profile_.depth_max);
  const auto noise_k = static_cast<float>(profile_.depth_noise_coefficient);
  const float* inv_z = raster_.inverse_depth().data();
  const std::int32_t* surf = raster_.surfaces().data();
  std::uint8_t* rgb = frame->rgb.data();
  std::uint16_t* depth = frame->depth.data();
  std::uint16_t* ids = truth->object_ids.data();
  std::uint8_t* classes = truth->classes.data();

  for (int v = 0; v < H; ++v) {
    const Eigen::Vector3f row = r00 + static_cast<float>(v) * dv;
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(W) + static_cast<std::size_t>(u);
      std::uint8_t* px = rgb + 3 * i;
      const std::int32_t s = surf[i];
      if (s < 0) {  // above the walls: a pale ceiling
        px[0] = 236; px[1] = 238; px[2] = 242;
        depth[i] = 0;
        ids[i] = FrameTruth::kNoObject;
        classes[i] = static_cast<std::uint8_t>(world::ObjectClass::kNone);
        continue;
      }
      const ShadeInfo& si = shading_[static_cast<std::size_t>(s)];
      const float z = 1.0f / inv_z[i];
      world::Rgb c = si.shaded;
      if (si.kind != Surface::Kind::kPlain) {
        const Surface& f = *si.surface;
        const Eigen::Vector3f p = cam + z * (row + static_cast<float>(u) * du);
        switch (f.kind) {
          case Surface::Kind::kFloor: c = FloorColor(si.shaded, p.x(), p.y()); break;
          case Surface::Kind::kPoster:
            c = Scale(PosterColor(f.texture_seed, (p - f.origin).dot(f.u_axis), (p - f.origin).dot(f.v_axis)),
                      si.brightness);
            break;
          case Surface::Kind::kChild:
            if (f.z_split < -1e8f) {
              c = Scale({70, 50, 35}, si.brightness);  // hair
            } else if (p.z() > f.z_split) {
              c = Scale({235, 196, 160}, si.brightness);  // face
            } else if (static_cast<int>(p.z() * (1.0f / 0.12f) + 0.5f) % 3 == 0) {
              c = Scale(si.shaded, 0.6f);  // stripes on the shirt
            }
            break;
          case Surface::Kind::kPlain: break;
        }
      }
      std::uint16_t d = 0;
      if (si.has_depth && z >= zmin && z <= zmax) {
        const float noisy = noise_k > 0.0f ? z + noise_k * z * z * rng_.FastGaussian() : z;
        const float mm = noisy * 1000.0f + 0.5f;
        d = mm <= 0.0f ? 0 : mm >= 65535.0f ? 65535 : static_cast<std::uint16_t>(mm);
      }
      px[0] = c.r; px[1] = c.g; px[2] = c.b;
      depth[i] = d;
      ids[i] = si.object_id;
      classes[i] = si.cls;
    }
  }
}

}  // namespace classmate::sim
