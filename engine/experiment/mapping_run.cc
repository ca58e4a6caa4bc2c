#include "engine/experiment/mapping_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/eval/trajectory_error.h"
#include "engine/experiment/free_space.h"
#include "engine/sim/route_driver.h"
#include "engine/slam/map_compositor.h"
#include "engine/slam/online_slam.h"

namespace classmate::experiment {
namespace {

class SlamFeed : public sim::SensorSink {
 public:
  SlamFeed(slam::OnlineSlam* slam, const Rigid2& base_from_laser, nav::DepthObstacleLayer* depth,
           const Eigen::Isometry3d& base_from_camera)
      : slam_(slam), base_from_laser_(base_from_laser), depth_(depth), base_from_camera_(base_from_camera) {}
  void OnOdometry(const OdometryReading& odom) override {
    slam_->AddOdometry(odom);
    odom_from_base_ = odom.odom_from_base;
  }
  // A frame's points in the height band, in the base frame (z up from the
  // floor: the base is planar, so the pose in the map moves them only in
  // x, y), with the odometry then; they are placed on the optimised
  // trajectory when the map is done (PlaceFrames), so the result does not
  // depend on when global SLAM's optimisations land.
  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override {
    (void)truth;
    if (on_frame) on_frame(frame, odom_from_base_);
    if (depth_ == nullptr) return;
    frames.push_back({frame.stamp, odom_from_base_, depth_->Points(base_from_camera_, frame)});
  }
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override {
    truths[scan.stamp] = truth.map_from_base;
    odometry_at_scan[scan.stamp] = odom_from_base_;
    slam_->AddScan(scan, base_from_laser_);
    if (++scans % 50 == 0) slam_->Flush();  // bounded queues, whatever the speed of this machine
  }
  struct Frame {
    double stamp;
    Rigid2 odom_from_base;
    std::vector<Eigen::Vector3d> points;  ///< base frame
  };
  std::vector<Frame> frames;
  std::function<void(const RgbdFrame&, const Rigid2&)> on_frame;
  std::map<double, Rigid2> odometry_at_scan;  ///< the newest odometry when each scan came
  int scans = 0;
  std::map<double, Rigid2> truths;  // the true pose at every scan stamp

 private:
  slam::OnlineSlam* slam_;
  Rigid2 base_from_laser_;
  nav::DepthObstacleLayer* depth_;
  Eigen::Isometry3d base_from_camera_;
  Rigid2 odom_from_base_;
};

// Every frame's points at the optimised pose of the node before it, moved on
// by the odometry since that node. A cell is marked only when points of at
// least kMinFrames frames fall in it: a table top or a toy is seen in many
// frames of the drive, while a wall's point placed a cell or two off (a
// frame taken while the robot turned) is seen once, and the live layer
// would clear it with the next frame that sees through it — here no frame
// clears, and 800 such one-off marks narrowed the maze's corridors until
// trials were refused.
constexpr int kMinFrames = 3;

void PlaceFrames(const SlamFeed& feed, const std::vector<PlacedNode>& nodes, nav::DepthObstacleLayer* depth) {
  std::vector<std::vector<Eigen::Vector3d>> placed(feed.frames.size());
  for (std::size_t f = 0; f < feed.frames.size(); ++f) {
    const SlamFeed::Frame& frame = feed.frames[f];
    const std::optional<Rigid2> map_from_base = PlaceOnMap(nodes, frame.stamp, frame.odom_from_base);
    if (!map_from_base) continue;  // before the first node: no pose yet
    placed[f] = frame.points;
    for (Eigen::Vector3d& p : placed[f]) {
      const Eigen::Vector2d xy = *map_from_base * Eigen::Vector2d(p.head<2>());
      p.head<2>() = xy;
    }
  }
  // Frames that put a point in each cell (each frame counted once).
  const MapLimits& limits = depth->limits();
  std::vector<int> frames_in(limits.num_cells(), 0), last_frame(limits.num_cells(), -1);
  for (std::size_t f = 0; f < placed.size(); ++f) {
    for (const Eigen::Vector3d& p : placed[f]) {
      const Eigen::Array2i cell = limits.CellOf(p.head<2>());
      if (!limits.Contains(cell)) continue;
      const std::size_t i = limits.Index(cell);
      if (last_frame[i] == static_cast<int>(f)) continue;
      last_frame[i] = static_cast<int>(f);
      ++frames_in[i];
    }
  }
  for (std::vector<Eigen::Vector3d>& points : placed) {
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](const Eigen::Vector3d& p) {
                                  const Eigen::Array2i cell = limits.CellOf(p.head<2>());
                                  return !limits.Contains(cell) || frames_in[limits.Index(cell)] < kMinFrames;
                                }),
                 points.end());
    depth->MarkPoints(points);
  }
}


// One free place per square of the lattice (the one nearest its centre), in
// the robot's reachable region, visited nearest first from the start.
std::vector<Eigen::Vector2d> CoverageTour(const FreeSpace& space, const Eigen::Vector2d& start,
                                          const MappingOptions& options) {
  const double s = options.waypoint_spacing;
  std::map<std::pair<int, int>, Eigen::Vector2d> best;
  for (const Eigen::Vector2d& p : space.FreeCells(space.radius() + options.waypoint_clearance)) {
    if (!space.Connected(p, start)) continue;
    const std::pair<int, int> key(static_cast<int>(std::floor(p.x() / s)), static_cast<int>(std::floor(p.y() / s)));
    const Eigen::Vector2d centre((key.first + 0.5) * s, (key.second + 0.5) * s);
    const auto it = best.find(key);
    if (it == best.end() || (p - centre).norm() < (it->second - centre).norm()) best[key] = p;
  }
  std::vector<Eigen::Vector2d> left;
  for (const auto& entry : best) left.push_back(entry.second);
  std::vector<Eigen::Vector2d> tour;
  Eigen::Vector2d here = start;
  while (!left.empty()) {
    const auto next = std::min_element(left.begin(), left.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - here).norm() < (b - here).norm();
    });
    here = *next;
    tour.push_back(here);
    left.erase(next);
  }
  tour.push_back(start);  // back home: the loop closes
  return tour;
}

}  // namespace

MappingResult MapWorld(const world::World& room, const sim::SimConfig& config, const slam::SlamConfig& slam_config,
                       const MappingOptions& options) {
  world::World world = room;
  world.children.clear();  // mapped empty, before class
  sim::SimConfig sim_config = config;
  sim_config.seed = options.seed;
  sim_config.camera_enabled = options.camera;
  sim::Simulator simulator(world, sim_config);
  const double radius = sim_config.base.footprint_radius;
  // The route driver plans 8 cm wider than the robot (route_driver.cc): so does the tour.
  const FreeSpace space(simulator.clearance(), radius + 0.08);
  const std::vector<Eigen::Vector2d> tour = CoverageTour(space, world.robot_start.translation(), options);

  slam::OnlineSlamOptions slam_options;
  slam_options.map_from_base_at_start = world.robot_start;
  slam::OnlineSlam slam(slam_config, nullptr, slam_options);
  // The depth layer: its points are taken frame by frame, its grid is the
  // map's, known at the end.
  nav::DepthObstacleLayer depth(options.depth);
  SlamFeed feed(&slam, sim_config.base_from_laser, options.camera ? &depth : nullptr, sim::BaseFromCamera(sim_config));
  feed.on_frame = options.on_frame;
  sim::RouteDriver driver(simulator.clearance(), radius, options.speed, sim::Random(options.seed).Fork(99));
  driver.SetRoute(tour);
  const double control_period = 0.1;
  simulator.AdvanceTo(0.0, &feed);
  while (driver.goals_reached() < static_cast<int>(tour.size()) && simulator.now() < options.max_duration) {
    sim::Steer(&driver, &simulator);
    simulator.AdvanceTo(simulator.now() + control_period, &feed);
  }
  simulator.SetVelocityCommand(0.0, 0.0);
  simulator.AdvanceTo(simulator.now() + 1.0, &feed);  // come to rest; the last scans see the start again

  MappingResult result;
  auto archive = std::make_shared<MapArchive>(slam.ExportMap());
  result.grid = std::make_shared<const OccupancyGrid>(slam::ComposeArchive(*archive, archive->resolution));
  if (result.grid->empty()) throw std::runtime_error("the mapping drive left an empty map");
  std::vector<Rigid2> in_map, in_world;
  for (const ArchivedNode& node : archive->nodes) {
    const auto truth = feed.truths.find(node.stamp);
    if (truth == feed.truths.end()) continue;
    in_map.push_back(node.map_from_base);
    in_world.push_back(truth->second);
  }
  result.world_from_map = eval::AlignRigid(in_map, in_world);
  double squares = 0.0;
  for (std::size_t i = 0; i < in_map.size(); ++i) {
    squares += ((result.world_from_map * in_map[i]).translation() - in_world[i].translation()).squaredNorm();
  }
  result.alignment_rms = in_map.empty() ? 0.0 : std::sqrt(squares / static_cast<double>(in_map.size()));
  for (const ArchivedNode& node : archive->nodes) {
    const auto odom = feed.odometry_at_scan.find(node.stamp);
    if (odom != feed.odometry_at_scan.end()) result.nodes.push_back({node.stamp, node.map_from_base, odom->second});
  }
  std::sort(result.nodes.begin(), result.nodes.end(),
            [](const PlacedNode& a, const PlacedNode& b) { return a.stamp < b.stamp; });
  result.archive = std::move(archive);
  if (options.camera) {
    depth.SetLimits(result.grid->limits);
    PlaceFrames(feed, result.nodes, &depth);
    result.depth_marks = std::make_shared<const std::vector<nav::DepthMark>>(depth.Marks());
  }
  result.sim_seconds = simulator.now();
  result.scans = feed.scans;
  result.waypoints = static_cast<int>(tour.size());
  result.waypoints_reached = std::min(driver.goals_reached(), result.waypoints);
  return result;
}

std::optional<Rigid2> PlaceOnMap(const std::vector<PlacedNode>& nodes, double stamp, const Rigid2& odom_from_base) {
  const auto after = std::upper_bound(nodes.begin(), nodes.end(), stamp,
                                      [](double t, const PlacedNode& node) { return t < node.stamp; });
  if (after == nodes.begin()) return std::nullopt;
  const PlacedNode& node = *(after - 1);
  return node.map_from_base * node.odom_from_base.inverse() * odom_from_base;
}

std::string DepthMarksText(const std::vector<nav::DepthMark>& marks) {
  std::string text = "classmate depth marks v1 " + std::to_string(marks.size()) + "\n";
  char line[96];
  for (const nav::DepthMark& m : marks) {
    std::snprintf(line, sizeof line, "%.4f %.4f %.4f %.4f\n", m.at.x(), m.at.y(), static_cast<double>(m.z_lo),
                  static_cast<double>(m.z_hi));
    text += line;
  }
  return text;
}

std::vector<nav::DepthMark> ParseDepthMarks(const std::string& text) {
  std::istringstream in(text);
  std::string a, b, c, d;
  long long n = -1;
  if (!(in >> a >> b >> c >> d >> n) || a != "classmate" || b != "depth" || c != "marks" || d != "v1" || n < 0 ||
      n > 100000000) {
    throw std::runtime_error("not a depth marks file (no \"classmate depth marks v1 N\" header)");
  }
  std::vector<nav::DepthMark> marks(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) {
    double x, y, lo, hi;
    if (!(in >> x >> y >> lo >> hi) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(lo) || !std::isfinite(hi)) {
      throw std::runtime_error("depth marks file cut short or damaged at mark " + std::to_string(i + 1));
    }
    marks[static_cast<std::size_t>(i)] = {Eigen::Vector2d(x, y), static_cast<float>(lo), static_cast<float>(hi)};
  }
  return marks;
}

double MapCoverage(const OccupancyGrid& map, const world::World& world, double radius, double body_height) {
  const sim::ClearanceMap clearance(world, 0.05, 0.04, body_height);
  const FreeSpace space(clearance, radius);
  std::size_t free = 0, known = 0;
  for (const Eigen::Vector2d& p : space.FreeCells(radius)) {
    ++free;
    const std::int8_t v = map.at(map.limits.CellOf(p));
    known += v >= 0 && v <= 25;
  }
  return free == 0 ? 0.0 : static_cast<double>(known) / static_cast<double>(free);
}

}  // namespace classmate::experiment
