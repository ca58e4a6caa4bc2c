#include "engine/nav/layered_costmap.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::nav {
namespace {

constexpr float kNoLimit = std::numeric_limits<float>::infinity();

}  // namespace

LayeredCostmap::LayeredCostmap(CostmapConfig config) : config_(std::move(config)) {}

void LayeredCostmap::SetStaticMap(const OccupancyGrid& map) {
  const MapLimits old = static_map_.limits;
  std::vector<std::uint8_t> old_obstacles = std::move(obstacles_);
  static_map_ = map;
  const MapLimits& limits = static_map_.limits;
  obstacles_.assign(limits.num_cells(), kNoInformation);
  if (!old_obstacles.empty() && old.resolution == limits.resolution) {
    for (int y = 0; y < old.height; ++y) {
      for (int x = 0; x < old.width; ++x) {
        const std::uint8_t v = old_obstacles[old.Index({x, y})];
        if (v == kNoInformation) continue;
        const Eigen::Array2i cell = limits.CellOf(old.CenterOf({x, y}));
        if (limits.Contains(cell)) obstacles_[limits.Index(cell)] = v;
      }
    }
  }
  master_ = Costmap(limits, kNoInformation);
  RasterizeZones();
}

void LayeredCostmap::SetZones(const ZoneSet& zones) {
  zones_ = zones;
  RasterizeZones();
}

void LayeredCostmap::RasterizeZones() {
  const MapLimits& limits = static_map_.limits;
  keepout_.assign(limits.num_cells(), 0);
  speed_.assign(limits.num_cells(), kNoLimit);
  const auto mark = [&](const Eigen::Array2i& cell) {
    if (limits.Contains(cell)) keepout_[limits.Index(cell)] = 1;
  };
  const auto outline = [&](const std::vector<Eigen::Vector2d>& points, bool closed) {
    for (std::size_t i = 0; i + 1 < points.size() + (closed ? 1 : 0); ++i) {
      const Eigen::Vector2d& a = points[i];
      const Eigen::Vector2d& b = points[(i + 1) % points.size()];
      TraverseRay(limits, a, b, mark);
      mark(limits.CellOf(b));
    }
    if (!points.empty()) mark(limits.CellOf(points.front()));
  };
  for (const NoGoZone& z : zones_.no_go) {
    ForEachCellInside(limits, z.polygon, mark);
    outline(z.polygon, true);  // cells the edge passes through, whatever their centres
  }
  for (const VirtualWall& w : zones_.walls) outline(w.points, false);
  for (const SpeedZone& z : zones_.speed) {
    ForEachCellInside(limits, z.polygon, [&](const Eigen::Array2i& cell) {
      float& v = speed_[limits.Index(cell)];
      v = std::min(v, static_cast<float>(z.max_speed));
    });
  }
}

void LayeredCostmap::AddScan(const Rigid2& map_from_laser, const LaserScan& scan) {
  const MapLimits& limits = static_map_.limits;
  if (limits.num_cells() == 0) return;
  const Eigen::Vector2d origin = map_from_laser.translation();
  // Clear along every beam first, then mark every return (as Nav2's
  // obstacle layer does): a neighbouring beam that passes the corner of a
  // return's cell must not erase it.
  std::vector<Eigen::Array2i> hits;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    const bool no_return = std::isinf(r) && r > 0;
    if (!no_return && !scan.IsValid(i)) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const double clear_to = std::min(no_return ? config_.raytrace_max_range : r, config_.raytrace_max_range);
    const Eigen::Vector2d end = map_from_laser * Eigen::Vector2d(clear_to * dir);
    TraverseRay(limits, origin, end, [&](const Eigen::Array2i& cell) {
      if (limits.Contains(cell)) obstacles_[limits.Index(cell)] = kFreeSpace;
    });
    if (!no_return && r <= config_.obstacle_max_range) hits.push_back(limits.CellOf(map_from_laser * Eigen::Vector2d(r * dir)));
  }
  for (const Eigen::Array2i& hit : hits) {
    if (limits.Contains(hit)) obstacles_[limits.Index(hit)] = kLethalObstacle;
  }
}

void LayeredCostmap::ClearObstacles() { std::fill(obstacles_.begin(), obstacles_.end(), kNoInformation); }

const Costmap& LayeredCostmap::Update() {
  Compose(true, &master_);
  return master_;
}

const Costmap& LayeredCostmap::UpdateWithoutKeepout() {
  Compose(false, &escape_);
  return escape_;
}

void LayeredCostmap::Compose(bool with_keepout, Costmap* out) const {
  const MapLimits& limits = static_map_.limits;
  const std::size_t n = limits.num_cells();
  if (n == 0) return;
  // Lethal cells of all layers; unknown where neither the map nor a beam knows.
  std::vector<std::uint8_t> base(n, kNoInformation);
  for (std::size_t i = 0; i < n; ++i) {
    const int occ = static_map_.cells[i];
    std::uint8_t c = kNoInformation;
    if (occ >= config_.occupied_threshold) c = kLethalObstacle;
    else if (occ >= 0 && occ <= config_.free_threshold) c = kFreeSpace;
    else if (occ < 0 && config_.unknown_is_free) c = kFreeSpace;
    if (obstacles_[i] == kLethalObstacle) c = kLethalObstacle;
    else if (obstacles_[i] == kFreeSpace && c == kNoInformation) c = kFreeSpace;  // seen free, unknown in the map
    if (with_keepout && keepout_[i] != 0) c = kLethalObstacle;
    base[i] = c;
  }
  // Distance (cells) of every cell to the nearest lethal one (OpenCV's exact
  // Euclidean transform; zero pixels are the sources).
  cv::Mat sources(limits.height, limits.width, CV_8UC1);
  for (std::size_t i = 0; i < n; ++i) sources.data[i] = base[i] == kLethalObstacle ? 0 : 255;
  cv::Mat distance;
  cv::distanceTransform(sources, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const double inscribed = config_.footprint.InscribedRadius();
  *out = Costmap(limits, kNoInformation);
  const auto* d = reinterpret_cast<const float*>(distance.data);
  for (std::size_t i = 0; i < n; ++i) {
    if (base[i] == kLethalObstacle) {
      out->cost[i] = kLethalObstacle;
      continue;
    }
    const double metres = static_cast<double>(d[i]) * limits.resolution;
    std::uint8_t c = kFreeSpace;
    if (metres <= inscribed) {
      c = kInscribedObstacle;
    } else if (metres <= config_.inflation_radius) {
      c = static_cast<std::uint8_t>(std::lround(
          (kInscribedObstacle - 1) * std::exp(-config_.cost_scaling_factor * (metres - inscribed))));
    }
    // Unknown stays unknown unless the robot would touch an obstacle there.
    out->cost[i] = base[i] == kNoInformation && c != kInscribedObstacle ? kNoInformation : c;
  }
}

double LayeredCostmap::SpeedLimitAt(const Eigen::Vector2d& p) const {
  const MapLimits& limits = static_map_.limits;
  const Eigen::Array2i cell = limits.CellOf(p);
  if (!limits.Contains(cell)) return std::numeric_limits<double>::infinity();
  return speed_[limits.Index(cell)];
}

const NoGoZone* LayeredCostmap::NoGoZoneAt(const Eigen::Vector2d& p) const {
  for (const NoGoZone& z : zones_.no_go) {
    if (Contains(z.polygon, p)) return &z;
  }
  return nullptr;
}

}  // namespace classmate::nav
