#include "engine/nav/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

#include "engine/nav/dwa_controller.h"
#include "engine/nav/obstacle_tracker.h"
#include "engine/nav/path_smoother.h"
#include "engine/nav/recognised_obstacles.h"

namespace classmate::nav {
namespace {

constexpr double kDegree = M_PI / 180.0;
// m an exit from a no-go zone keeps beyond the footprint's reach of the zone
// and of obstacles (PlanEscape).
constexpr double kEscapeRoom = 0.15;
// m round an impassable start cell where the planner may start instead.
constexpr double kStartSearch = 0.3;
// m: a person this near (to the surface) may be what leaves no path.
constexpr double kPeopleNear = 2.0;

double NormalizeAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

std::string Where(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

const char* ToString(Mission::Kind kind) {
  switch (kind) {
    case Mission::Kind::kPose: return "pose";
    case Mission::Kind::kPlace: return "place";
    case Mission::Kind::kRoute: return "route";
    case Mission::Kind::kPatrol: return "patrol";
    case Mission::Kind::kDock: return "dock";
  }
  return "unknown";
}

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kActive: return "active";
    case Outcome::kIdle: return "idle";
    case Outcome::kReached: return "reached";
    case Outcome::kCancelled: return "cancelled";
    case Outcome::kBlocked: return "blocked";
    case Outcome::kUnreachable: return "unreachable";
    case Outcome::kStopped: return "stopped";
  }
  return "unknown";
}

struct Navigator::Impl {
  explicit Impl(NavigatorConfig c)
      : config(std::move(c)),
        costmap(config.costmap),
        planner(MakePlanner(config.planner_name, config.planner)),
        controller(config.controller, 0.05) {
    if (!planner) planner = MakePlanner("astar", config.planner);
  }

  enum class Phase { kDrive, kRotateToGoal, kEscape };
  enum class Recovery { kNone, kWait, kRotate, kBackUp };

  // Why the goal cannot be driven to, or empty.
  std::string GoalProblem(const Goal& goal) const;
  // Plans from `pose` to the current goal; false (and `why`) without a path.
  bool Replan(double stamp, const Rigid2& pose, std::string* why);
  // `cell` if the planner may start there (or it is lethal: no way out),
  // else the nearest cell within kStartSearch that it may.
  Eigen::Array2i NearestPassable(const Eigen::Array2i& cell) const;
  // The shortest way out of the keepout layer from `pose` (grid metric).
  bool PlanEscape(const Rigid2& pose);
  bool InsideKeepout(const Rigid2& pose) const;
  Velocity2 OnBlocked(double stamp, const Rigid2& pose, const std::string& reason);
  Velocity2 Finish(Outcome outcome, const std::string& reason, const Rigid2& pose);
  void ResetRecovery() {
    recovery = Recovery::kNone;
    recoveries = 0;
    blocked_since = -1.0;
    person_wait_since = -1.0;
    status.recovery.clear();
  }
  double RemainingLength(const Eigen::Vector2d& from) const;
  // People held the robot up: stand and let them pass, up to person_patience
  // (true), before any recovery (false). Waiting for a child is not a lack of progress.
  bool WaitForPeople(double stamp) {
    if (person_wait_since < 0.0) person_wait_since = stamp;
    if (stamp - person_wait_since >= config.person_patience) return false;
    status.recovery = "wait for people to pass";
    progress_stamp = stamp;
    return true;
  }
  // Whether a person the tracker follows is within kPeopleNear of the robot.
  bool PeopleNear(const Rigid2& pose) const {
    return std::any_of(obstacles.begin(), obstacles.end(), [&](const TrackedObstacle& o) {
      return PersonLike(o) && (o.position - pose.translation()).norm() - o.radius <= kPeopleNear;
    });
  }

  NavigatorConfig config;
  LayeredCostmap costmap;
  ObstacleTracker tracker;
  std::vector<RecognisedObstacle> recognised;  // perception's newest (SetRecognised)
  std::vector<TrackedObstacle> obstacles;      // the tracker's, labelled by recognition
  double scan_stamp = 0.0;                     // the newest scan's
  std::unique_ptr<GlobalPlanner> planner;
  DwaController controller;
  bool have_map = false;
  bool costmap_dirty = true;
  double last_costmap_update = -1e9;

  Mission mission;
  MissionStatus status;
  Phase phase = Phase::kDrive;
  std::vector<Eigen::Vector2d> path;
  double last_plan = -1e9;

  Recovery recovery = Recovery::kNone;
  int recoveries = 0;
  double blocked_since = -1.0;
  double person_wait_since = -1.0;  // s: since when people have held the robot up
  double recovery_started = 0.0;
  Rigid2 recovery_pose;
  double rotate_direction = 1.0;

  Eigen::Vector2d progress_point = Eigen::Vector2d::Zero();
  double progress_theta = 0.0;
  double progress_stamp = 0.0;
};

std::string Navigator::Impl::GoalProblem(const Goal& goal) const {
  const Eigen::Vector2d p = goal.pose.translation();
  const MapLimits& limits = costmap.limits();
  if (!have_map) return "no map yet";
  const Eigen::Array2i cell = limits.CellOf(p);
  if (!limits.Contains(cell)) return "the goal " + Where(p) + " is outside the map";
  if (const NoGoZone* zone = costmap.NoGoZoneAt(p)) return "the goal " + Where(p) + " is in the no-go zone '" + zone->name + "'";
  if (costmap.keepout()[limits.Index(cell)] != 0) return "the goal " + Where(p) + " is on a virtual wall";
  const int c = costmap.costmap().at(cell);
  if (c == kLethalObstacle) return "the goal " + Where(p) + " is in a wall or an obstacle";
  if (c == kInscribedObstacle) return "the goal " + Where(p) + " is too close to a wall or a no-go zone for the robot";
  if (c == kNoInformation && !config.planner.allow_unknown) return "the goal " + Where(p) + " is in unmapped space";
  return "";
}

bool Navigator::Impl::InsideKeepout(const Rigid2& pose) const {
  // The body itself (not the padding) over a no-go zone or a virtual wall:
  // placed there, or a zone drawn round it. Only that sends the robot out by
  // the escape, which drives without the keepout layer; a robot merely
  // close to a zone (its centre within the inflated keepout) is the
  // controller's to keep off it.
  const Polygon2 body = Transformed(pose, config.costmap.footprint.polygon);
  const ZoneSet& zones = costmap.zones();
  return std::any_of(zones.no_go.begin(), zones.no_go.end(),
                     [&](const NoGoZone& z) { return Overlaps(body, z.polygon, true); }) ||
         std::any_of(zones.walls.begin(), zones.walls.end(),
                     [&](const VirtualWall& w) { return Overlaps(body, w.points, false); });
}

bool Navigator::Impl::Replan(double stamp, const Rigid2& pose, std::string* why) {
  last_plan = stamp;
  ++status.replans;
  const Goal& goal = mission.goals[static_cast<std::size_t>(status.goal_index)];
  const MapLimits& limits = costmap.limits();
  // A robot whose centre is within its padded reach of something (a child
  // stepped close, the controller passed a corner closely) plans from the
  // nearest passable cell next to it: the controller drives it out.
  const Eigen::Array2i here = limits.CellOf(pose.translation());
  const Eigen::Array2i from = NearestPassable(here);
  const GridPath grid = planner->Plan(costmap.costmap(), from, limits.CellOf(goal.pose.translation()));
  if (!grid.found()) {
    status.plan_problem = std::string("no path to the goal: ") + ToString(grid.status);
    if (grid.status == PlanStatus::kStartBlocked || grid.status == PlanStatus::kGoalBlocked) {
      const Eigen::Array2i at = grid.status == PlanStatus::kStartBlocked ? from : limits.CellOf(goal.pose.translation());
      if (const std::string what = costmap.WhatBlocks(limits.CenterOf(at)); !what.empty()) {
        status.plan_problem += " (" + what + ")";
      }
    }
    if (why != nullptr) *why = status.plan_problem;
    return false;
  }
  status.plan_problem.clear();
  path = SmoothPath(costmap.costmap(), grid.cells);
  if ((from != here).any()) path.insert(path.begin(), pose.translation());
  path.back() = goal.pose.translation();
  return true;
}

Eigen::Array2i Navigator::Impl::NearestPassable(const Eigen::Array2i& cell) const {
  const Costmap& grid = costmap.costmap();
  if (!grid.limits.Contains(cell) || PassableCost(grid.at(cell), config.planner) || grid.at(cell) == kLethalObstacle) {
    return cell;
  }
  const int reach = static_cast<int>(std::ceil(kStartSearch / grid.limits.resolution));
  Eigen::Array2i best = cell;
  int best_d2 = reach * reach + 1;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const Eigen::Array2i c(cell.x() + dx, cell.y() + dy);
      const int d2 = dx * dx + dy * dy;
      if (d2 < best_d2 && grid.limits.Contains(c) && PassableCost(grid.at(c), config.planner)) {
        best = c;
        best_d2 = d2;
      }
    }
  }
  return best;
}

bool Navigator::Impl::PlanEscape(const Rigid2& pose) {
  // Dijkstra on the grid without the keepout layer, to the nearest cell
  // that is clear of it with room to spare: the shortest way out to where
  // the robot can go on. An exit keeps kEscapeRoom beyond the footprint's
  // reach of the zone and of everything else: the nearest cell merely clear
  // of the inflated zone may be a slot between the zone and a wall that the
  // robot can enter only head-on at the wall, where its safety layer stops
  // it, and move on from only along the wall.
  // The grid without the keepout layer is composed only for this (and the
  // controller's drive out, which uses it until the next escape plan).
  const Costmap& free_grid = costmap.UpdateWithoutKeepout();
  const CostmapConfig& cc = costmap.config();
  const double room = costmap.footprint().InscribedRadius() + kEscapeRoom;
  const int exit_cost = room >= cc.inflation_radius
                            ? 0
                            : static_cast<int>(std::floor((kInscribedObstacle - 1) *
                                                          std::exp(-cc.cost_scaling_factor * kEscapeRoom)));
  const Costmap& full = costmap.costmap();
  const MapLimits& limits = free_grid.limits;
  const int w = limits.width, h = limits.height;
  const Eigen::Array2i start = limits.CellOf(pose.translation());
  if (!limits.Contains(start)) return false;
  std::vector<double> dist(limits.num_cells(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(limits.num_cells(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = start.y() * w + start.x();
  dist[s] = 0.0;
  open.push({0.0, s});
  int exit_cell = -1;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = i % w, y = i / w;
    if (full.cost[i] <= exit_cost && costmap.keepout()[i] == 0 && i != s) {
      exit_cell = i;
      break;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int n = ny * w + nx;
        if (free_grid.cost[n] >= kInscribedObstacle) continue;
        if (dx != 0 && dy != 0 && (free_grid.cost[y * w + nx] >= kInscribedObstacle || free_grid.cost[ny * w + x] >= kInscribedObstacle)) continue;
        const double nd = d + ((dx != 0 && dy != 0) ? M_SQRT2 : 1.0);
        if (nd < dist[n]) {
          dist[n] = nd;
          parent[n] = i;
          open.push({nd, n});
        }
      }
    }
  }
  if (exit_cell < 0) return false;
  std::vector<Eigen::Array2i> cells;
  for (int i = exit_cell; i != -1; i = parent[i]) cells.emplace_back(i % w, i / w);
  std::reverse(cells.begin(), cells.end());
  path.clear();
  path.push_back(pose.translation());
  for (std::size_t k = 1; k < cells.size(); ++k) path.push_back(limits.CenterOf(cells[k]));
  return true;
}

double Navigator::Impl::RemainingLength(const Eigen::Vector2d& from) const {
  if (path.empty()) return 0.0;
  std::size_t near = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = (path[i] - from).squaredNorm();
    if (d < best) {
      best = d;
      near = i;
    }
  }
  double length = std::sqrt(best);
  for (std::size_t i = near + 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Velocity2 Navigator::Impl::Finish(Outcome outcome, const std::string& reason, const Rigid2& pose) {
  status.outcome = outcome;
  status.reason = reason;
  status.where = pose.translation();
  status.recovery.clear();
  status.leaving_no_go_zone = false;
  return {};
}

Velocity2 Navigator::Impl::OnBlocked(double stamp, const Rigid2& pose, const std::string& reason) {
  if (blocked_since < 0.0) {
    blocked_since = stamp;
    recovery = Recovery::kWait;
    recovery_started = stamp;
    status.recovery = "wait";
  }
  switch (recovery) {
    case Recovery::kNone:
    case Recovery::kWait:
      if (stamp - recovery_started < config.blocked_wait) return {};
      if (recoveries >= config.max_recoveries) {
        return Finish(Outcome::kBlocked, reason + " at " + Where(pose.translation()), pose);
      }
      ++recoveries;
      // Alternate: rotate on odd recoveries, back up on even ones.
      recovery = recoveries % 2 == 1 ? Recovery::kRotate : Recovery::kBackUp;
      recovery_started = stamp;
      recovery_pose = pose;
      status.recovery = recovery == Recovery::kRotate ? "rotate" : "back up";
      rotate_direction = -rotate_direction;
      return {};
    case Recovery::kRotate: {
      const double turned = std::abs(NormalizeAngle(pose.theta - recovery_pose.theta));
      const Rigid2 next(pose.x, pose.y, pose.theta + rotate_direction * 0.2);
      if (turned >= config.recovery_rotate || stamp - recovery_started > 6.0 ||
          controller.Collides(costmap, costmap.costmap(), next)) {
        recovery = Recovery::kWait;
        recovery_started = stamp;
        status.recovery = "wait";
        last_plan = -1e9;  // replan now
        return {};
      }
      return {0.0, rotate_direction * 0.6};
    }
    case Recovery::kBackUp: {
      const double backed = (pose.translation() - recovery_pose.translation()).norm();
      const Rigid2 behind = pose * Rigid2(-0.1, 0.0, 0.0);
      if (backed >= config.recovery_backup || stamp - recovery_started > 5.0 ||
          controller.Collides(costmap, costmap.costmap(), behind)) {
        recovery = Recovery::kWait;
        recovery_started = stamp;
        status.recovery = "wait";
        last_plan = -1e9;
        return {};
      }
      return {-0.1, 0.0};
    }
  }
  return {};
}

Navigator::Navigator(NavigatorConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
Navigator::~Navigator() = default;

void Navigator::SetMap(const OccupancyGrid& map) {
  impl_->costmap.SetStaticMap(map);
  impl_->tracker.SetMap(map);
  impl_->have_map = !map.empty();
  impl_->costmap.Update();
  impl_->costmap_dirty = false;
}

void Navigator::SetZones(const ZoneSet& zones) {
  impl_->costmap.SetZones(zones);
  if (impl_->have_map) impl_->costmap.Update();
  impl_->last_plan = -1e9;  // replan on the new zones
}

void Navigator::AddScan(double stamp, const Rigid2& map_from_laser, const LaserScan& scan) {
  if (!impl_->have_map) return;
  impl_->costmap.AddScan(map_from_laser, scan);
  impl_->tracker.Update(stamp, map_from_laser, scan);
  impl_->scan_stamp = stamp;
  impl_->obstacles = MergeRecognition(impl_->tracker.tracks(), impl_->recognised, stamp);
  impl_->costmap_dirty = true;
}

void Navigator::SetRecognised(const std::vector<RecognisedObstacle>& recognised) {
  impl_->recognised = recognised;
  impl_->obstacles = MergeRecognition(impl_->tracker.tracks(), impl_->recognised, impl_->scan_stamp);
}

void Navigator::AddDepth(double stamp, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) {
  (void)stamp;
  if (!impl_->have_map) return;
  std::vector<DepthExclusion> people;
  for (const TrackedObstacle& o : impl_->obstacles) {
    if (PersonLike(o)) people.push_back({o.position, o.radius + kPersonDepthMargin});
  }
  impl_->costmap.AddDepth(map_from_camera, frame, people);
  impl_->costmap_dirty = true;
}

void Navigator::AddDepthMarks(const std::vector<DepthMark>& marks) {
  impl_->costmap.AddDepthMarks(marks);
  impl_->costmap_dirty = true;
  if (impl_->have_map) {
    impl_->costmap.Update();
    impl_->costmap_dirty = false;
  }
}

MissionStatus Navigator::Start(const Mission& mission, const Rigid2& map_from_base) {
  Impl& m = *impl_;
  m.mission = mission;
  m.status = MissionStatus{};
  m.status.where = map_from_base.translation();
  m.path.clear();
  m.phase = Impl::Phase::kDrive;
  m.ResetRecovery();
  if (mission.goals.empty()) {
    m.Finish(Outcome::kUnreachable, "the mission has no goal", map_from_base);
    return m.status;
  }
  if (m.have_map) m.costmap.Update();
  for (const Goal& goal : mission.goals) {
    if (std::string problem = m.GoalProblem(goal); !problem.empty()) {
      m.Finish(Outcome::kUnreachable, (goal.name.empty() ? "" : goal.name + ": ") + problem, map_from_base);
      return m.status;
    }
  }
  m.status.outcome = Outcome::kActive;
  m.progress_point = map_from_base.translation();
  m.progress_theta = map_from_base.theta;
  m.progress_stamp = -1.0;
  if (m.InsideKeepout(map_from_base)) {
    m.phase = Impl::Phase::kEscape;
    m.status.leaving_no_go_zone = true;
    if (!m.PlanEscape(map_from_base)) {
      m.Finish(Outcome::kUnreachable, "inside a no-go zone with no way out", map_from_base);
    }
    m.status.path = m.path;
    return m.status;
  }
  std::string why;
  if (!m.Replan(0.0, map_from_base, &why)) {
    m.Finish(Outcome::kUnreachable, why, map_from_base);
    return m.status;
  }
  m.last_plan = -1e9;  // the first Step plans again with its own stamp
  m.status.path = m.path;
  m.status.distance_remaining = PolylineLength(m.path);
  return m.status;
}

void Navigator::Cancel() {
  if (impl_->status.active()) impl_->Finish(Outcome::kCancelled, "cancelled", Rigid2(impl_->status.where.x(), impl_->status.where.y(), 0.0));
}

void Navigator::OnRobotStopped(const std::string& why) {
  if (impl_->status.active()) impl_->Finish(Outcome::kStopped, why, Rigid2(impl_->status.where.x(), impl_->status.where.y(), 0.0));
}

Velocity2 Navigator::Step(double stamp, const Rigid2& pose, const Velocity2& measured) {
  Impl& m = *impl_;
  if (!m.status.active()) return {};
  m.status.where = pose.translation();
  if (m.costmap_dirty && stamp - m.last_costmap_update >= 0.1) {
    m.costmap.Update();
    m.costmap_dirty = false;
    m.last_costmap_update = stamp;
  }
  if (m.progress_stamp < 0.0) m.progress_stamp = stamp;

  // Found inside a no-go zone (placed there, or a zone drawn round it):
  // leave by the shortest way first.
  if (m.phase != Impl::Phase::kEscape && m.InsideKeepout(pose)) {
    m.phase = Impl::Phase::kEscape;
    m.status.leaving_no_go_zone = true;
    if (!m.PlanEscape(pose)) return m.Finish(Outcome::kBlocked, "inside a no-go zone with no way out at " + Where(pose.translation()), pose);
  }
  if (m.phase == Impl::Phase::kEscape) {
    // Out when the centre is clear of the inflated zone and the whole
    // footprint of the zone itself.
    if (!m.InsideKeepout(pose) && !m.controller.Collides(m.costmap, m.costmap.costmap(), pose)) {
      m.phase = Impl::Phase::kDrive;
      m.status.leaving_no_go_zone = false;
      m.last_plan = -1e9;
    } else {
      if (stamp - m.last_plan >= m.config.replan_period && !m.PlanEscape(pose)) {
        return m.Finish(Outcome::kBlocked, "inside a no-go zone with no way out at " + Where(pose.translation()), pose);
      }
      m.last_plan = std::max(m.last_plan, stamp);
      const ControlResult r = m.controller.Compute(
          {pose, measured, &m.path, &m.costmap, &m.costmap.without_keepout(), &m.obstacles});
      m.status.path = m.path;
      m.status.speed_cap = r.speed_cap;
      if (r.blocked) return m.OnBlocked(stamp, pose, r.reason);
      return r.command;
    }
  }

  const Goal& goal = m.mission.goals[static_cast<std::size_t>(m.status.goal_index)];
  const double to_goal = (pose.translation() - goal.pose.translation()).norm();
  if (m.phase == Impl::Phase::kRotateToGoal && to_goal > 2.5 * goal.xy_tolerance) m.phase = Impl::Phase::kDrive;
  if (m.phase == Impl::Phase::kRotateToGoal || to_goal <= 0.7 * goal.xy_tolerance) {
    m.phase = Impl::Phase::kRotateToGoal;
    const double yaw_error = NormalizeAngle(goal.pose.theta - pose.theta);
    if (std::abs(yaw_error) <= 0.6 * goal.yaw_tolerance_deg * kDegree) {
      ++m.status.goals_reached;
      m.ResetRecovery();
      const bool last = m.status.goal_index + 1 >= static_cast<int>(m.mission.goals.size());
      if (last && m.mission.kind != Mission::Kind::kPatrol) return m.Finish(Outcome::kReached, "", pose);
      m.status.goal_index = last ? 0 : m.status.goal_index + 1;
      m.phase = Impl::Phase::kDrive;
      m.last_plan = -1e9;
      return {};
    }
    const double w = std::clamp(1.5 * yaw_error, -m.config.controller.max_angular, m.config.controller.max_angular);
    return {0.0, std::copysign(std::max(std::abs(w), 0.3), yaw_error)};
  }

  // Replan at the replanning rate, and at once when the path runs into
  // something new.
  bool path_blocked = false;
  for (std::size_t i = 0; i < m.path.size() && !path_blocked; i += 2) {
    if ((m.path[i] - pose.translation()).norm() > 2.0) continue;
    path_blocked = m.costmap.costmap().at(m.costmap.limits().CellOf(m.path[i])) >= kInscribedObstacle;
  }
  if (m.path.empty() || path_blocked || stamp - m.last_plan >= m.config.replan_period) {
    std::string why;
    if (!m.Replan(stamp, pose, &why)) {
      m.path.clear();
      m.status.path.clear();
      if (m.recovery != Impl::Recovery::kRotate && m.recovery != Impl::Recovery::kBackUp && m.PeopleNear(pose) &&
          m.WaitForPeople(stamp)) {
        return {};  // children in the doorway: they will move
      }
      return m.OnBlocked(stamp, pose, why);
    }
  }
  m.status.path = m.path;
  m.status.distance_remaining = m.RemainingLength(pose.translation());
  const ControlResult r =
      m.controller.Compute({pose, measured, &m.path, &m.costmap, nullptr, &m.obstacles});
  m.status.speed_cap = r.speed_cap;

  // No progress for a long time counts as blocked (a child standing in a doorway).
  if ((pose.translation() - m.progress_point).norm() > 0.15 || std::abs(NormalizeAngle(pose.theta - m.progress_theta)) > 0.5) {
    m.progress_point = pose.translation();
    m.progress_theta = pose.theta;
    m.progress_stamp = stamp;
    if (m.recovery == Impl::Recovery::kNone || m.recovery == Impl::Recovery::kWait) m.ResetRecovery();
  }
  const bool recovering = m.recovery == Impl::Recovery::kRotate || m.recovery == Impl::Recovery::kBackUp;
  if (r.blocked && r.waiting_for_person && !recovering && m.WaitForPeople(stamp)) return {};
  if (!r.blocked) m.person_wait_since = -1.0;
  if (r.blocked || recovering) {
    return m.OnBlocked(stamp, pose, r.blocked ? r.reason : "no progress");
  }
  if (stamp - m.progress_stamp > 20.0) return m.OnBlocked(stamp, pose, "no progress for 20 s");
  m.blocked_since = -1.0;
  m.status.recovery.clear();
  return r.command;
}

const MissionStatus& Navigator::status() const { return impl_->status; }
const LayeredCostmap& Navigator::costmap() const { return impl_->costmap; }
const std::vector<TrackedObstacle>& Navigator::obstacles() const { return impl_->obstacles; }
const NavigatorConfig& Navigator::config() const { return impl_->config; }

}  // namespace classmate::nav
