#pragma once
// Camera-LiDAR calibration (seed 001, eq. 2: S_g = delta * S + epsilon):
// laser_from_camera estimated from what both sensors see in an ordinary
// drive, with no target. Two kinds of evidence, each fixing what the other
// cannot:
//
// - the floor, seen by the camera: with the laser level at a known height
//   h above a flat floor, every floor point S satisfies (delta S + epsilon).z
//   = -h. This fixes the camera's height, roll and pitch.
// - the walls and furniture, seen by both: a laser return p lies on the
//   surface the camera sees where p projects into its image:
//   n . (delta^T (p - epsilon) - v) = 0 for the vertex v and normal n there.
//   Surfaces of several directions (the robot turns) fix x, y and yaw.
//
// Associations depend on the estimate, so they are redone over a few rounds
// with a shrinking gate (ICP's scheme); each round solves all views at once
// with Ceres (Huber loss). The uncertainty is the Ceres covariance of the six
// parameters, each kind of residual whitened by its own RMS: what the data
// determine, not the systematic error of the assumptions (a floor that is
// not flat, a laser that is not level). Plain data in, plain data out.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/common/camera_mount.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::rgbd {

/// One camera frame with the laser returns of the scan nearest in time,
/// moved to the frame's stamp (LaserPointsAt).
struct CalibrationView {
  RgbdFrame frame;
  std::vector<Eigen::Vector3d> laser_points;  ///< laser frame, z = 0
};

/// A scan's returns in the laser frame as the laser was at `stamp`: each beam
/// (at scan.stamp + i * time_increment) moved by the base's motion at
/// constant velocities (v m/s, w rad/s) between its time and `stamp`.
std::vector<Eigen::Vector3d> LaserPointsAt(const LaserScan& scan, const Rigid2& base_from_laser,
                                           double v, double w, double stamp);

struct CalibrationConfig {
  double lidar_height = 0.2;  ///< m: the laser plane above the floor
  double max_depth = 3.5;     ///< m: camera points further away are too noisy to use
  int floor_stride = 4;       ///< every n-th pixel of the half-resolution image
  int rounds = 8;             ///< association rounds
  double gate_start = 0.15;   ///< m: residuals larger than this are not associated, first round ...
  double gate_end = 0.03;     ///< ... and last round
  double huber = 0.01;        ///< m
  int min_floor_points = 500;
  int min_surface_points = 300;

  std::string Validate() const;
};

struct MountCalibration {
  bool ok = false;
  std::string failure;  ///< why not, when !ok
  MountPose mount;
  /// One standard deviation of x, y, z (m) and roll, pitch, yaw (deg).
  double sigma[6] = {0, 0, 0, 0, 0, 0};
  int views = 0;           ///< views that gave any association
  int floor_points = 0;    ///< in the last round
  int surface_points = 0;  ///< laser returns on camera surfaces, last round
  double floor_rms_m = 0.0, surface_rms_m = 0.0;
};

/// Estimates the mount from `views`, starting at `initial` (the robot
/// description's nominal mount). Throws std::invalid_argument for a
/// configuration Validate() refuses.
MountCalibration CalibrateMount(const std::vector<CalibrationView>& views, const MountPose& initial,
                                const CalibrationConfig& config);

}  // namespace classmate::rgbd
