#include "engine/experiment/detection_dataset.h"

#include <cmath>

#include "engine/sim/clearance_map.h"
#include "engine/sim/random.h"
#include "engine/sim/rgbd_camera.h"
#include "engine/sim/simulator.h"

namespace classmate::experiment {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool FreeSpot(const sim::ClearanceMap& clearance, const Eigen::AlignedBox2d& bounds, double radius,
              sim::Random& rng, Eigen::Vector2d* out) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    const Eigen::Vector2d p(rng.Uniform(bounds.min().x(), bounds.max().x()),
                            rng.Uniform(bounds.min().y(), bounds.max().y()));
    if (clearance.Clearance(p) > radius) {
      *out = p;
      return true;
    }
  }
  return false;
}

}  // namespace

void RenderDatasetFrames(const world::World& world, std::uint64_t seed, int frames,
                         const DatasetFrameOptions& options, const DatasetFrameSink& sink) {
  sim::Random rng(seed);
  const sim::ClearanceMap clearance(world, 0.05, 0.04, 1.5);
  const Eigen::AlignedBox2d bounds = world.Bounds();
  const sim::CameraProfile profile =
      sim::CameraProfile::RealsenseD455(options.width, options.height);
  sim::RgbdCamera camera(world, profile, sim::Random(seed ^ 0x5bd1e995ull));
  for (int f = 0; f < frames; ++f) {
    Eigen::Vector2d robot;
    if (!FreeSpot(clearance, bounds, options.min_clearance, rng, &robot)) return;
    const double heading = rng.Uniform(-kPi, kPi);
    sim::SimConfig config;
    config.camera_mount.pitch_deg +=
        rng.Uniform(-options.pitch_jitter_deg, options.pitch_jitter_deg);
    config.camera_mount.epsilon.z() += rng.Uniform(-options.height_jitter, options.height_jitter);
    Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
    map_from_base.translation() << robot.x(), robot.y(), 0.0;
    map_from_base.linear() =
        Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Isometry3d map_from_camera = map_from_base * sim::BaseFromCamera(config);

    std::vector<sim::ChildBody> children;
    std::vector<Eigen::Vector2d> placed = {robot};
    for (const world::ChildSpec& spec : world.children) {
      sim::ChildBody c;
      c.radius = spec.radius;
      c.height = spec.height;
      c.color = spec.color;
      c.object_id = spec.object_id;
      bool ok = false;
      for (int attempt = 0; attempt < 50 && !ok; ++attempt) {
        Eigen::Vector2d p;
        if (rng.Bernoulli(options.child_in_view)) {  // in front of the camera, 0.6..5 m
          const double r = rng.Uniform(0.6, 5.0), a = heading + rng.Uniform(-0.7, 0.7);
          p = robot + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        } else if (!FreeSpot(clearance, bounds, c.radius, rng, &p)) {
          break;
        }
        if (clearance.Clearance(p) <= c.radius + 0.02) continue;
        ok = true;
        for (const Eigen::Vector2d& q : placed) ok = ok && (q - p).norm() > c.radius + 0.45;
        if (ok) {
          c.center = p;
          placed.push_back(p);
        }
      }
      if (ok) children.push_back(c);
    }

    RgbdFrame frame;
    FrameTruth truth;
    camera.Render(static_cast<double>(f) / profile.rate_hz, map_from_camera, children, &frame,
                  &truth);
    truth.map_from_base = Rigid2(robot.x(), robot.y(), heading);
    sink(frame, truth,
         perception::VisibleBoxes(truth, frame.intrinsics.width, frame.intrinsics.height));
  }
}

}  // namespace classmate::experiment
