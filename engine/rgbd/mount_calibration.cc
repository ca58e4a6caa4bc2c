// CalibrateMount(): association rounds, each a Ceres solve over the floor
// and surface residuals of every view; then the covariance.

#include "engine/rgbd/mount_calibration.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "engine/rgbd/prepared_frame.h"

namespace classmate::rgbd {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Parameters: x, y, z (m), roll, pitch, yaw (rad) of the camera body in the laser frame.
template <typename T>
void Transform(const T* p, Eigen::Matrix<T, 3, 3>* r, Eigen::Matrix<T, 3, 1>* t) {
  *r = LaserFromOpticalRotation(p[3], p[4], p[5]);
  *t << p[0], p[1], p[2];
}

// A floor point of the camera lies at z = -h in the laser frame.
struct FloorError {
  FloorError(const Eigen::Vector3d& v, double h, double scale) : v_(v), h_(h), scale_(scale) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    Eigen::Matrix<T, 3, 3> r;
    Eigen::Matrix<T, 3, 1> t;
    Transform(p, &r, &t);
    residual[0] = ((r * v_.cast<T>() + t).z() + T(h_)) * T(scale_);
    return true;
  }
  Eigen::Vector3d v_;
  double h_, scale_;
};

// A laser return lies on the camera's surface through v with normal n.
struct SurfaceError {
  SurfaceError(const Eigen::Vector3d& laser, const Eigen::Vector3d& v, const Eigen::Vector3d& n,
               double scale)
      : laser_(laser), v_(v), n_(n), scale_(scale) {}
  template <typename T>
  bool operator()(const T* p, T* residual) const {
    Eigen::Matrix<T, 3, 3> r;
    Eigen::Matrix<T, 3, 1> t;
    Transform(p, &r, &t);
    const Eigen::Matrix<T, 3, 1> in_camera = r.transpose() * (laser_.cast<T>() - t);
    residual[0] = n_.cast<T>().dot(in_camera - v_.cast<T>()) * T(scale_);
    return true;
  }
  Eigen::Vector3d laser_, v_, n_;
  double scale_;
};

struct Association {
  std::vector<Eigen::Vector3d> floor;                   // camera points
  std::vector<std::array<Eigen::Vector3d, 3>> surface;  // laser point, camera vertex, normal
  int views = 0;
};

Association Associate(const std::vector<std::shared_ptr<const PreparedFrame>>& prepared,
                      const std::vector<CalibrationView>& views, const double* p, double gate,
                      const CalibrationConfig& config) {
  Association a;
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  Transform(p, &r, &t);
  const double h = config.lidar_height;
  for (std::size_t k = 0; k < views.size(); ++k) {
    const PyramidLevel& level =
        prepared[k]->levels.size() > 1 ? prepared[k]->levels[1] : prepared[k]->levels[0];
    const Pinhole& c = level.camera;
    bool any = false;
    // Floor: camera points near z = -h whose normal is near vertical.
    const int stride = std::max(1, config.floor_stride);
    for (int v = 0; v < c.height; v += stride) {
      for (int u = 0; u < c.width; u += stride) {
        const int i = v * c.width + u;
        if (!level.Valid(i)) continue;
        const Eigen::Vector3d s = level.vertices[static_cast<std::size_t>(i)].cast<double>();
        if (s.z() > config.max_depth) continue;
        const Eigen::Vector3d n = r * level.normals[static_cast<std::size_t>(i)].cast<double>();
        if (std::abs(n.z()) < std::cos(20.0 * kDeg)) continue;
        if (std::abs((r * s + t).z() + h) > gate) continue;
        a.floor.push_back(s);
        any = true;
      }
    }
    // Surfaces: each laser return projected into the image.
    for (const Eigen::Vector3d& l : views[k].laser_points) {
      const Eigen::Vector3d s = r.transpose() * (l - t);
      if (s.z() < 0.3 || s.z() > config.max_depth) continue;
      const double fu = c.fx * s.x() / s.z() + c.cx + 0.5, fv = c.fy * s.y() / s.z() + c.cy + 0.5;
      if (!(fu >= 0.0 && fv >= 0.0)) continue;
      const int pu = static_cast<int>(fu), pv = static_cast<int>(fv);
      if (pu >= c.width || pv >= c.height) continue;
      const int i = pv * c.width + pu;
      if (!level.Valid(i)) continue;
      const Eigen::Vector3d vertex = level.vertices[static_cast<std::size_t>(i)].cast<double>();
      const Eigen::Vector3d normal = level.normals[static_cast<std::size_t>(i)].cast<double>();
      if (std::abs((r * normal).z()) > std::sin(30.0 * kDeg))
        continue;  // the floor or a table top: not the laser's
      if (std::abs(normal.dot(s - vertex)) > gate) continue;
      a.surface.push_back({l, vertex, normal});
      any = true;
    }
    a.views += any ? 1 : 0;
  }
  return a;
}

double Rms(const Association& a, const double* p, bool floor, double h) {
  double sum = 0.0;
  std::size_t n = 0;
  if (floor) {
    for (const Eigen::Vector3d& v : a.floor) {
      double e = 0.0;
      FloorError(v, h, 1.0)(p, &e);
      sum += e * e;
      ++n;
    }
  } else {
    for (const auto& s : a.surface) {
      double e = 0.0;
      SurfaceError(s[0], s[1], s[2], 1.0)(p, &e);
      sum += e * e;
      ++n;
    }
  }
  return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

// One solve; with `loss` false and residuals whitened, the problem whose
// covariance is the estimate's.
void Build(const Association& a, double h, double floor_scale, double surface_scale, double huber,
           bool loss, double* p, ceres::Problem* problem) {
  for (const Eigen::Vector3d& v : a.floor) {
    problem->AddResidualBlock(
        new ceres::AutoDiffCostFunction<FloorError, 1, 6>(new FloorError(v, h, floor_scale)),
        loss ? new ceres::HuberLoss(huber * floor_scale) : nullptr, p);
  }
  for (const auto& s : a.surface) {
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<SurfaceError, 1, 6>(
                                  new SurfaceError(s[0], s[1], s[2], surface_scale)),
                              loss ? new ceres::HuberLoss(huber * surface_scale) : nullptr, p);
  }
}

// Roll, pitch and height straight from the floor, whatever the start: the
// floor is the same plane in every view (the camera rides the base over a
// flat floor), so the views' points are pooled and the plane most of the
// near-horizontal ones lie on (RANSAC) gives the camera's tilt and height;
// yaw, x and y are kept. A start tilted a few degrees otherwise puts the
// floor beyond the first round's gate.
bool InitialiseFromFloor(const std::vector<std::shared_ptr<const PreparedFrame>>& prepared,
                         double* p, const CalibrationConfig& config) {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  Transform(p, &r, &t);
  std::vector<Eigen::Vector3d> points;
  for (const auto& frame : prepared) {
    const PyramidLevel& level = frame->levels.back();
    for (std::size_t i = 0; i < level.vertices.size(); i += 3) {
      if (!level.Valid(static_cast<int>(i))) continue;
      const Eigen::Vector3d s = level.vertices[i].cast<double>();
      if (s.z() > config.max_depth) continue;
      // near-horizontal (within 30 degrees of the start's up) and below the camera
      if (std::abs((r * level.normals[i].cast<double>()).z()) < std::cos(30.0 * kDeg)) continue;
      if ((r * s).z() > -0.1) continue;
      points.push_back(s);
    }
  }
  if (points.size() < 100) return false;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  const std::size_t step = std::max<std::size_t>(1, points.size() / 4000);
  Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
  double best_d = 0.0;
  std::size_t best = 0;
  for (int it = 0; it < 300; ++it) {
    const Eigen::Vector3d& a = points[pick(rng)];
    const Eigen::Vector3d& b = points[pick(rng)];
    const Eigen::Vector3d& c = points[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-6) continue;
    n.normalize();
    if (std::abs((r * n).z()) < std::cos(30.0 * kDeg)) continue;
    const double d = -n.dot(a);
    std::size_t in = 0;
    for (std::size_t k = 0; k < points.size(); k += step)
      in += std::abs(n.dot(points[k]) + d) < 0.02 ? 1 : 0;
    if (in > best) best = in, best_n = n, best_d = d;
  }
  if (best == 0) return false;
  if ((r * best_n).z() < 0.0) best_n = -best_n, best_d = -best_d;  // up, in the laser frame
  // The smallest rotation taking the floor's normal to the laser's z.
  const Eigen::Matrix3d align =
      Eigen::Quaterniond::FromTwoVectors(r * best_n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix3d body_from_optical;
  body_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d body = align * r * body_from_optical.transpose();
  p[3] = std::atan2(body(2, 1), body(2, 2));
  p[4] = std::asin(std::clamp(-body(2, 0), -1.0, 1.0));
  p[5] = std::atan2(body(1, 0), body(0, 0));
  p[2] = std::abs(best_d) -
         config.lidar_height;  // the camera's height above the floor, minus the laser's
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> LaserPointsAt(const LaserScan& scan, const Rigid2& base_from_laser,
                                           double v, double w, double stamp) {
  std::vector<Eigen::Vector3d> out;
  const Rigid2 laser_from_base = base_from_laser.inverse();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double a = scan.AngleOf(i), range = scan.ranges[i];
    const double dt = scan.stamp + static_cast<double>(i) * scan.time_increment - stamp;
    // The base at the beam's time, seen from the base at `stamp`.
    const Rigid2 then_in_now = ArcMotion(v, w, dt);
    const Eigen::Vector2d p =
        laser_from_base * (then_in_now * (base_from_laser * Eigen::Vector2d(range * std::cos(a),
                                                                            range * std::sin(a))));
    out.emplace_back(p.x(), p.y(), 0.0);
  }
  return out;
}

std::string CalibrationConfig::Validate() const {
  std::ostringstream why;
  if (!(lidar_height > 0.0 && lidar_height < 3.0)) why << "lidar_height must be in (0, 3) m; ";
  if (!(max_depth > 0.3)) why << "max_depth must be > 0.3 m; ";
  if (floor_stride < 1 || rounds < 1) why << "floor_stride and rounds must be >= 1; ";
  if (!(gate_start >= gate_end && gate_end > 0.0)) why << "need gate_start >= gate_end > 0; ";
  if (!(huber > 0.0)) why << "huber must be > 0; ";
  if (min_floor_points < 10 || min_surface_points < 10)
    why << "min_floor_points and min_surface_points must be >= 10; ";
  std::string s = why.str();
  if (!s.empty()) s.resize(s.size() - 2);
  return s;
}

MountCalibration CalibrateMount(const std::vector<CalibrationView>& views, const MountPose& initial,
                                const CalibrationConfig& config) {
  if (const std::string bad = config.Validate(); !bad.empty())
    throw std::invalid_argument("calibration: " + bad);
  MountCalibration result;
  OdometryConfig prepare;
  prepare.max_features = 0;  // geometry only
  prepare.max_depth = config.max_depth;
  prepare.pyramid_levels = 2;
  std::vector<std::shared_ptr<const PreparedFrame>> prepared;
  prepared.reserve(views.size());
  for (const CalibrationView& v : views) prepared.push_back(Prepare(v.frame, prepare));

  double p[6] = {initial.x,
                 initial.y,
                 initial.z,
                 initial.roll_deg * kDeg,
                 initial.pitch_deg * kDeg,
                 initial.yaw_deg * kDeg};
  InitialiseFromFloor(prepared, p, config);
  Association a;
  double floor_sigma = 0.01, surface_sigma = 0.01;
  for (int round = 0; round < config.rounds; ++round) {
    const double f = config.rounds > 1 ? static_cast<double>(round) / (config.rounds - 1) : 1.0;
    const double gate = config.gate_start * std::pow(config.gate_end / config.gate_start, f);
    a = Associate(prepared, views, p, gate, config);
    if (static_cast<int>(a.floor.size()) < config.min_floor_points ||
        static_cast<int>(a.surface.size()) < config.min_surface_points)
      break;
    ceres::Problem problem;
    // Each kind weighed by its own spread, so neither outvotes the other by count of noise.
    Build(a, config.lidar_height, 1.0 / floor_sigma, 1.0 / surface_sigma, config.huber, true, p,
          &problem);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 25;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    floor_sigma = std::max(1e-3, Rms(a, p, true, config.lidar_height));
    surface_sigma = std::max(1e-3, Rms(a, p, false, config.lidar_height));
  }
  result.views = a.views;
  result.floor_points = static_cast<int>(a.floor.size());
  result.surface_points = static_cast<int>(a.surface.size());
  result.floor_rms_m = Rms(a, p, true, config.lidar_height);
  result.surface_rms_m = Rms(a, p, false, config.lidar_height);
  result.mount = {p[0], p[1], p[2], p[3] / kDeg, p[4] / kDeg, p[5] / kDeg};
  std::ostringstream why;
  if (result.floor_points < config.min_floor_points) {
    why << "the camera saw too little floor: " << result.floor_points << " points ("
        << config.min_floor_points << " needed)";
  } else if (result.surface_points < config.min_surface_points) {
    why << "too few laser returns on surfaces the camera sees: " << result.surface_points << " ("
        << config.min_surface_points << " needed)";
  } else {
    ceres::Problem problem;
    Build(a, config.lidar_height, 1.0 / std::max(1e-4, result.floor_rms_m),
          1.0 / std::max(1e-4, result.surface_rms_m), config.huber, false, p, &problem);
    ceres::Covariance::Options options;
    ceres::Covariance covariance(options);
    std::vector<std::pair<const double*, const double*>> blocks = {{p, p}};
    double c[36];
    if (!covariance.Compute(blocks, &problem) || !covariance.GetCovarianceBlock(p, p, c)) {
      why << "the data do not determine every component of the mount (walls of one direction "
             "only?)";
    } else {
      for (int k = 0; k < 6; ++k)
        result.sigma[k] = std::sqrt(std::max(0.0, c[k * 7])) / (k < 3 ? 1.0 : kDeg);
    }
  }
  result.failure = why.str();
  result.ok = result.failure.empty();
  return result;
}

}  // namespace classmate::rgbd
