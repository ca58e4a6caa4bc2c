#include "engine/perception/geometric_detector.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::perception {
namespace {

Obstacle BoxOf(const std::vector<Eigen::Vector3d>& points, std::uint8_t source) {
  Obstacle o;
  o.min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  o.max = -o.min;
  for (const Eigen::Vector3d& p : points) {
    o.min = o.min.cwiseMin(p);
    o.max = o.max.cwiseMax(p);
  }
  o.sources = source;
  o.points = static_cast<int>(points.size());
  return o;
}

double HorizontalExtent(const Obstacle& o) { return (o.max - o.min).head<2>().maxCoeff(); }

}  // namespace

std::vector<Obstacle> GeometricDetector::FromScan(const Rigid2& map_from_laser,
                                                  const LaserScan& scan) const {
  std::vector<Obstacle> out;
  std::vector<Eigen::Vector3d> cluster;
  Eigen::Vector2d last(0, 0);
  auto flush = [&] {
    if (static_cast<int>(cluster.size()) >= config_.min_laser_points) {
      Obstacle o = BoxOf(cluster, kSourceLidar);
      o.min.z() = 0.0;
      o.max.z() = config_.laser_height;
      if (HorizontalExtent(o) <= config_.max_extent) out.push_back(o);
    }
    cluster.clear();
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i) || scan.ranges[i] > config_.laser_max_range) {
      flush();
      continue;
    }
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d p = map_from_laser * (static_cast<double>(scan.ranges[i]) *
                                                Eigen::Vector2d(std::cos(a), std::sin(a)));
    if (!cluster.empty() && (p - last).norm() > config_.cluster_gap) flush();
    cluster.emplace_back(p.x(), p.y(), config_.laser_height);
    last = p;
  }
  flush();
  // A full circle: the first and the last cluster may be one.
  if (out.size() >= 2 && scan.angle_max - scan.angle_min > 6.2) {
    Obstacle& a = out.front();
    const Obstacle& b = out.back();
    if ((a.centre2d() - b.centre2d()).norm() <
        0.5 * (HorizontalExtent(a) + HorizontalExtent(b)) + config_.cluster_gap) {
      Obstacle merged = a;
      merged.min = a.min.cwiseMin(b.min);
      merged.max = a.max.cwiseMax(b.max);
      merged.points = a.points + b.points;
      out.pop_back();
      if (HorizontalExtent(merged) <= config_.max_extent) {
        out.front() = merged;
      } else {
        out.erase(out.begin());
      }
    }
  }
  return out;
}

std::vector<Obstacle> GeometricDetector::FromDepth(const Eigen::Isometry3d& map_from_camera,
                                                   const RgbdFrame& frame) const {
  const CameraIntrinsics& k = frame.intrinsics;
  const auto n = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  floor_ = Eigen::Vector4d(0, 0, 1, 0);
  if (frame.depth.size() < n || k.fx == 0.0 || k.fy == 0.0 || frame.depth_scale <= 0.0) return {};
  pcl::PointCloud<pcl::PointXYZ>::Ptr raw(new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Matrix3d R = map_from_camera.linear();
  const Eigen::Vector3d t = map_from_camera.translation();
  const int stride = std::max(1, config_.stride);
  for (int v = 0; v < k.height; v += stride) {
    for (int u = 0; u < k.width; u += stride) {
      const std::uint16_t d =
          frame.depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                      static_cast<std::size_t>(u)];
      if (d == 0) continue;
      const double z = d / frame.depth_scale;
      if (z > config_.depth_max_range) continue;
      const Eigen::Vector3d p =
          R * Eigen::Vector3d((u - k.cx) * z / k.fx, (v - k.cy) * z / k.fy, z) + t;
      if (p.z() > config_.max_height + 0.1) continue;
      raw->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
    }
  }
  if (raw->size() < static_cast<std::size_t>(config_.min_cluster_voxels)) return {};
  // A view without enough floor is no error: PCL would say so on stderr every frame.
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw);
  const auto leaf = static_cast<float>(config_.voxel);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*cloud);

  // The floor: a plane within 10 degrees of level, near z = 0, by RANSAC
  // on the low points.
  if (config_.fit_floor_plane) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr low(new pcl::PointCloud<pcl::PointXYZ>);
    for (const auto& p : cloud->points) {
      if (std::abs(p.z) < 0.15f) low->push_back(p);
    }
    if (low->size() >= 30) {
      pcl::SACSegmentation<pcl::PointXYZ> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setAxis(Eigen::Vector3f::UnitZ());
      seg.setEpsAngle(10.0 * M_PI / 180.0);
      seg.setDistanceThreshold(0.02 + config_.voxel * 0.5);
      seg.setMaxIterations(80);
      seg.setInputCloud(low);
      pcl::PointIndices inliers;
      pcl::ModelCoefficients coefficients;
      seg.segment(inliers, coefficients);
      if (inliers.indices.size() >= 30 && coefficients.values.size() == 4) {
        Eigen::Vector4d plane(coefficients.values[0], coefficients.values[1],
                              coefficients.values[2], coefficients.values[3]);
        plane /= plane.head<3>().norm();
        if (plane.z() < 0) plane = -plane;
        if (std::abs(plane.w()) < 0.1) floor_ = plane;
      }
    }
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr above(new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Vector3d camera = t;
  for (const auto& p : cloud->points) {
    const Eigen::Vector3d q(p.x, p.y, p.z);
    const double range = (q - camera).norm();
    const double sigma = config_.depth_noise_coefficient * range * range;
    const double height = floor_.head<3>().dot(q) + floor_.w();
    if (height > config_.floor_margin + config_.noise_sigmas * sigma) above->push_back(p);
  }
  if (above->size() < static_cast<std::size_t>(config_.min_cluster_voxels)) return {};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(above);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(config_.cluster_tolerance);
  ec.setMinClusterSize(config_.min_cluster_voxels);
  ec.setMaxClusterSize(static_cast<int>(above->size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(above);
  ec.extract(clusters);

  std::vector<Obstacle> out;
  std::vector<Eigen::Vector3d> points;
  for (const pcl::PointIndices& c : clusters) {
    points.clear();
    for (const int i : c.indices) {
      const auto& p = above->points[static_cast<std::size_t>(i)];
      points.emplace_back(p.x, p.y, p.z);
    }
    Obstacle o = BoxOf(points, kSourceDepth);
    const bool tall = o.max.z() > config_.max_height;
    if (HorizontalExtent(o) > config_.max_extent) continue;
    if (tall && HorizontalExtent(o) > config_.structure_width) continue;
    o.max.z() = std::min(o.max.z(), config_.max_height);
    o.min.z() = std::max(0.0, std::min(o.min.z(), -floor_.w()));  // to the floor it stands on
    out.push_back(o);
  }
  return out;
}

std::vector<Obstacle> GeometricDetector::Fuse(const std::vector<Obstacle>& laser,
                                              const std::vector<Obstacle>& depth) const {
  std::vector<Obstacle> out = depth;
  std::vector<bool> taken(laser.size(), false);
  const Eigen::Vector2d m = Eigen::Vector2d::Constant(config_.join_margin);
  for (Obstacle& d : out) {
    for (std::size_t i = 0; i < laser.size(); ++i) {
      const Eigen::Vector2d c = laser[i].centre2d();
      if ((c.array() >= (d.min.head<2>() - m).array()).all() &&
          (c.array() <= (d.max.head<2>() + m).array()).all()) {
        d.sources |= kSourceLidar;
        d.min.head<2>() = d.min.head<2>().cwiseMin(laser[i].min.head<2>());
        d.max.head<2>() = d.max.head<2>().cwiseMax(laser[i].max.head<2>());
        d.points += laser[i].points;
        taken[i] = true;
      }
    }
  }
  for (std::size_t i = 0; i < laser.size(); ++i) {
    if (!taken[i]) out.push_back(laser[i]);
  }
  return out;
}

}  // namespace classmate::perception
