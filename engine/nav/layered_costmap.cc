#include "engine/nav/layered_costmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace classmate::nav {
namespace {

constexpr float kNoLimit = std::numeric_limits<float>::infinity();

}  // namespace

LayeredCostmap::LayeredCostmap(CostmapConfig config)
    : config_(std::move(config)),
      footprint_(config_.footprint.Padded(config_.footprint_padding)),
      inscribed_(footprint_.InscribedRadius()),
      circumscribed_(footprint_.CircumscribedRadius()),
      depth_(config_.depth),
      inflate_master_({inscribed_, config_.inflation_radius, config_.cost_scaling_factor}),
      inflate_escape_({inscribed_, config_.inflation_radius, config_.cost_scaling_factor}) {}

void LayeredCostmap::SetStaticMap(const OccupancyGrid& map) {
  const MapLimits old = static_map_.limits;
  std::vector<std::uint8_t> old_obstacles = std::move(obstacles_);
  std::vector<double> old_marked = std::move(marked_at_);
  static_map_ = map;
  const MapLimits& limits = static_map_.limits;
  obstacles_.assign(limits.num_cells(), kNoInformation);
  marked_at_.assign(limits.num_cells(), 0.0);
  if (!old_obstacles.empty() && old.resolution == limits.resolution) {
    for (int y = 0; y < old.height; ++y) {
      for (int x = 0; x < old.width; ++x) {
        const std::size_t i = old.Index({x, y});
        if (old_obstacles[i] == kNoInformation) continue;
        const Eigen::Array2i cell = limits.CellOf(old.CenterOf({x, y}));
        if (!limits.Contains(cell)) continue;
        obstacles_[limits.Index(cell)] = old_obstacles[i];
        marked_at_[limits.Index(cell)] = old_marked[i];
      }
    }
  }
  depth_.SetLimits(limits);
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
  keepout_grid_ = Costmap(limits, kFreeSpace);
  for (std::size_t i = 0; i < keepout_.size(); ++i) {
    if (keepout_[i] != 0) keepout_grid_.cost[i] = kLethalObstacle;
  }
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
  // return's cell must not erase it. A beam without a return makes nothing
  // free (Nav2's inf_is_valid: false): glass and dark surfaces return
  // nothing, so that would open the unknown strip SLAM leaves where a glass
  // wall stands, and the planner would drive through the glass; it only
  // unmarks what the obstacle layer held along it.
  std::vector<Eigen::Vector2d> points(scan.ranges.size());
  std::vector<bool> valid(scan.ranges.size(), false);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    if (std::isinf(r) && r > 0) {
      // No return: nothing is known free, but what was marked along the beam
      // is no longer seen there (a child who walked on in front of a glass
      // pane would otherwise leave a trail that no beam ever clears).
      const Eigen::Vector2d end = map_from_laser * Eigen::Vector2d(config_.raytrace_max_range * dir);
      TraverseRay(limits, origin, end, [&](const Eigen::Array2i& cell) {
        if (!limits.Contains(cell)) return;
        std::uint8_t& o = obstacles_[limits.Index(cell)];
        if (o == kLethalObstacle) o = kNoInformation;
      });
      continue;
    }
    if (!scan.IsValid(i)) continue;
    valid[i] = true;
    points[i] = map_from_laser * Eigen::Vector2d(r * dir);
  }
  const std::size_t n = scan.ranges.size();
  const auto near_neighbour = [&](std::size_t i) {
    const double gap = std::max(config_.neighbour_gap, 3.0 * std::abs(scan.angle_increment) * scan.ranges[i]);
    for (const std::size_t j : {(i + n - 1) % n, (i + 1) % n}) {
      if (j != i && valid[j] && (points[j] - points[i]).norm() <= gap) return true;
    }
    return false;
  };
  // A beam clears the cells it crossed only when a neighbouring beam's
  // return lies by its own (a surface two beams see): a lone return — seed
  // 000's random reading, anywhere up to the maximum range — cleared the
  // unknown line SLAM leaves where a glass pane stands, cell by cell, scan
  // after scan, until the planner drove through the glass.
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i] || !near_neighbour(i)) continue;
    const double r = scan.ranges[i];
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d end = map_from_laser * Eigen::Vector2d(std::min(r, config_.raytrace_max_range) * dir);
    TraverseRay(limits, origin, end, [&](const Eigen::Array2i& cell) {
      if (limits.Contains(cell)) obstacles_[limits.Index(cell)] = kFreeSpace;
    });
  }
  // Mark the returns an object of two beams or more explains, or that came
  // again where a lone one was in the scan before.
  const auto came_again = [&](const Eigen::Array2i& cell) {
    return std::any_of(lone_hits_.begin(), lone_hits_.end(),
                       [&](const Eigen::Array2i& c) { return (c - cell).abs().maxCoeff() <= 1; });
  };
  std::vector<Eigen::Array2i> lone;
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid[i] || scan.ranges[i] > config_.obstacle_max_range) continue;
    const Eigen::Array2i hit = limits.CellOf(points[i]);
    if (!limits.Contains(hit)) continue;
    if (near_neighbour(i) || came_again(hit)) {
      obstacles_[limits.Index(hit)] = kLethalObstacle;
      marked_at_[limits.Index(hit)] = scan.stamp;
    } else {
      lone.push_back(hit);
    }
  }
  lone_hits_ = std::move(lone);
  // Marks no scan has renewed for obstacle_persistence expire (once a
  // second): what a child left where no beam reaches again, behind a table
  // leg or another child, is not a wall for ever.
  if (config_.obstacle_persistence > 0.0 && scan.stamp - last_expiry_ >= 1.0) {
    last_expiry_ = scan.stamp;
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      if (obstacles_[i] == kLethalObstacle && scan.stamp - marked_at_[i] > config_.obstacle_persistence) {
        obstacles_[i] = kNoInformation;
      }
    }
  }
}

void LayeredCostmap::AddDepth(const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame,
                              const std::vector<DepthExclusion>& exclude) {
  depth_.AddFrame(map_from_camera, frame, exclude);
}

void LayeredCostmap::ClearObstacles() {
  std::fill(obstacles_.begin(), obstacles_.end(), kNoInformation);
  depth_.Clear();
}

std::string LayeredCostmap::WhatBlocks(const Eigen::Vector2d& p) const {
  const MapLimits& limits = static_map_.limits;
  if (limits.num_cells() == 0) return {};
  const int reach = static_cast<int>(std::ceil(inscribed_ / limits.resolution));
  const Eigen::Array2i centre = limits.CellOf(p);
  double best = std::numeric_limits<double>::infinity();
  std::string what;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Eigen::Array2i cell(centre.x() + dx, centre.y() + dy);
      if (!limits.Contains(cell)) continue;
      const Eigen::Vector2d at = limits.CenterOf(cell);
      const double d = (at - p).norm();
      if (d > inscribed_ || d >= best) continue;
      const std::size_t i = limits.Index(cell);
      const int occ = static_map_.cells[i];
      const char* layer = nullptr;
      if (keepout_[i] != 0) layer = "a no-go zone";
      else if (obstacles_[i] == kLethalObstacle) layer = "a laser mark";
      else if (depth_.Marked(i)) layer = "a depth mark";
      else if (occ >= config_.occupied_threshold) layer = "the map's wall";
      else if (!config_.unknown_is_free && (occ < 0 || occ > config_.free_threshold) && obstacles_[i] != kFreeSpace) {
        layer = occ < 0 ? "unknown space" : "a cell the map is unsure of";
      }
      if (layer == nullptr) continue;
      best = d;
      char text[160];
      std::snprintf(text, sizeof text, "%s at (%.2f, %.2f)", layer, at.x(), at.y());
      what = text;
    }
  }
  return what;
}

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
  // Inflated again only around what changed since the last update
  // (inflation.h); the layers are composed cell by cell as it compares.
  Inflation& inflation = with_keepout ? inflate_master_ : inflate_escape_;
  if (!config_.incremental_inflation) inflation.Invalidate();
  const std::vector<std::int8_t>& map = static_map_.cells;
  *out = inflation.InflateCells(limits, [&](std::size_t i, std::uint8_t* base, std::uint8_t* source) {
    // Lethal cells of all layers; unknown where neither the map nor a beam knows.
    const int occ = map[i];
    std::uint8_t c = kNoInformation;
    if (occ >= config_.occupied_threshold) c = kLethalObstacle;
    else if (occ >= 0 && occ <= config_.free_threshold) c = kFreeSpace;
    else if (config_.unknown_is_free) c = kFreeSpace;  // unknown, or seen but unsure: not known occupied
    if (obstacles_[i] == kLethalObstacle || depth_.Marked(i)) c = kLethalObstacle;
    else if (obstacles_[i] == kFreeSpace && c == kNoInformation) c = kFreeSpace;  // seen free, unknown in the map
    if (with_keepout && keepout_[i] != 0) c = kLethalObstacle;
    *base = c;
    // The sources the distances are measured to: lethal cells, and unknown
    // space (Nav2's inflate_unknown): what SLAM never saw — a glass pane,
    // which returns nothing — is kept off like a wall. A cell SLAM saw but
    // is unsure of (between the free and the occupied threshold) is not
    // passable, and not inflated either: live SLAM's young map holds such
    // cells in the open.
    const bool never_seen = c == kNoInformation && occ < 0;
    *source = c == kLethalObstacle || (never_seen && config_.inflate_unknown) ? 1 : 0;
  });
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
