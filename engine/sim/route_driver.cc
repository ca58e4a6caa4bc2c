#include "engine/sim/route_driver.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace classmate::sim {

std::vector<Eigen::Vector2d> PlanPath(const ClearanceMap& map, const Eigen::Vector2d& start,
                                      const Eigen::Vector2d& goal, double radius,
                                      const std::vector<Eigen::Vector2d>& obstacles,
                                      double obstacle_radius) {
  int sc, sr, gc, gr;
  if (!map.CellOf(start, &sc, &sr) || !map.CellOf(goal, &gc, &gr)) return {};
  if (map.at(gc, gr) < radius) return {};
  const int W = map.width(), H = map.height();
  const auto idx = [W](int c, int r) { return static_cast<std::size_t>(r) * W + c; };
  std::vector<float> g(static_cast<std::size_t>(W) * H, 1e30f);
  std::vector<int> parent(g.size(), -1);
  using Node = std::pair<float, int>;  // f, index
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  g[idx(sc, sr)] = 0.0f;
  open.push({0.0f, static_cast<int>(idx(sc, sr))});
  const int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const float cost[8] = {1, 1, 1, 1, 1.41421f, 1.41421f, 1.41421f, 1.41421f};
  const int goal_i = static_cast<int>(idx(gc, gr));
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == goal_i) break;
    const int c = i % W, r = i / W;
    const float gi = g[static_cast<std::size_t>(i)];
    if (f - std::hypot(static_cast<float>(c - gc), static_cast<float>(r - gr)) > gi + 1e-3f) continue;
    for (int k = 0; k < 8; ++k) {
      const int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= W || nr >= H) continue;
      const double clear = map.at(nc, nr);
      // The start cell may be tight (the robot is already there); others must be free.
      if (clear < radius) continue;
      bool near_obstacle = false;
      for (const Eigen::Vector2d& o : obstacles) {
        near_obstacle |= (map.CellCenter(nc, nr) - o).squaredNorm() < obstacle_radius * obstacle_radius;
      }
      if (near_obstacle) continue;
      // Prefer keeping away from obstacles.
      const float penalty = clear < radius + 0.3 ? static_cast<float>(3.0 * (radius + 0.3 - clear) / 0.3) : 0.0f;
      const float ng = gi + cost[k] * (1.0f + penalty);
      const std::size_t ni = idx(nc, nr);
      if (ng < g[ni]) {
        g[ni] = ng;
        parent[ni] = i;
        open.push({ng + std::hypot(static_cast<float>(nc - gc), static_cast<float>(nr - gr)), static_cast<int>(ni)});
      }
    }
  }
  if (parent[static_cast<std::size_t>(goal_i)] < 0 && goal_i != static_cast<int>(idx(sc, sr))) return {};
  std::vector<Eigen::Vector2d> path;
  for (int i = goal_i; i >= 0; i = parent[static_cast<std::size_t>(i)]) path.push_back(map.CellCenter(i % W, i / W));
  std::reverse(path.begin(), path.end());
  path.back() = goal;
  return path;
}

RouteDriver::RouteDriver(const ClearanceMap& map, double robot_radius, double max_speed,
                         const Random& rng)
    : map_(map), radius_(robot_radius), max_speed_(max_speed), rng_(rng) {}

bool RouteDriver::PickGoal(const Eigen::Vector2d& from) {
  const double plan_radius = radius_ + 0.08;
  if (!route_.empty()) {
    for (std::size_t tries = 0; tries < route_.size(); ++tries) {
      const Eigen::Vector2d goal = route_[next_goal_];
      next_goal_ = (next_goal_ + 1) % route_.size();
      path_ = PlanPath(map_, from, goal, plan_radius);
      if (!path_.empty()) return true;
    }
    return false;
  }
  const Eigen::Vector2d lo = map_.origin();
  const Eigen::Vector2d hi = lo + map_.resolution() * Eigen::Vector2d(map_.width(), map_.height());
  for (int tries = 0; tries < 60; ++tries) {
    const Eigen::Vector2d goal(rng_.Uniform(lo.x(), hi.x()), rng_.Uniform(lo.y(), hi.y()));
    if (map_.Clearance(goal) < radius_ + 0.2 || (goal - from).norm() < 1.5) continue;
    path_ = PlanPath(map_, from, goal, plan_radius);
    if (!path_.empty()) return true;
  }
  return false;
}

DriveCommand RouteDriver::Update(double now, const Rigid2& pose,
                                 const std::vector<Eigen::Vector2d>& children) {
  const Eigen::Vector2d here = pose.translation();
  if (path_.empty()) {
    progress_ = 0;
    best_remaining_ = 1e9;
    last_progress_time_ = now;
    if (!PickGoal(here)) return {0.0, 0.3};  // turn on the spot and try again
  }
  // Advance along the path to the first point beyond the look-ahead distance.
  const double lookahead = 0.4;
  while (progress_ + 1 < path_.size() && (path_[progress_] - here).norm() < lookahead) ++progress_;
  const Eigen::Vector2d target = path_[progress_];
  const double remaining = (path_.back() - here).norm();
  if (remaining < 0.2) {
    ++goals_reached_;
    path_.clear();
    return {0.0, 0.0};
  }
  if (remaining < best_remaining_ - 0.05) {
    best_remaining_ = remaining;
    last_progress_time_ = now;
  } else if (now - last_progress_time_ > 8.0) {
    path_.clear();  // stuck (a child, a tight spot): plan to a new goal
    return {0.0, 0.0};
  }
  if (now < backing_until_) {
    const bool rear_free = map_.Clearance(pose * Eigen::Vector2d(-0.15, 0.0)) > radius_ + 0.02 &&
                           std::none_of(children.begin(), children.end(), [&](const Eigen::Vector2d& c) {
                             const Eigen::Vector2d l = pose.inverse() * c;
                             return l.x() < 0.0 && l.x() > -(radius_ + 0.55) && std::abs(l.y()) < radius_ + 0.3;
                           });
    return {rear_free ? -0.15 : 0.0, 0.0};
  }
  const Eigen::Vector2d d = target - here;
  const double alpha = NormalizeAngle(std::atan2(d.y(), d.x()) - pose.theta);
  // Wait for a child in front; if it stays there, plan around the children.
  for (const Eigen::Vector2d& c : children) {
    const Eigen::Vector2d local = pose.inverse() * c;
    if (local.x() > 0.0 && local.x() < radius_ + 0.55 && std::abs(local.y()) < radius_ + 0.3) {
      if (blocked_since_ < 0.0) blocked_since_ = now;
      if (now - blocked_since_ > 1.5) {
        blocked_since_ = -1.0;
        auto detour = PlanPath(map_, here, path_.back(), radius_ + 0.08, children, radius_ + 0.35);
        if (!detour.empty()) {
          path_ = std::move(detour);
          progress_ = 0;
        } else {
          backing_until_ = now + 1.0;  // boxed in: back off a little
        }
      }
      // Turn towards the path on the spot, do not drive into the child.
      return {0.0, std::abs(alpha) > 0.6 ? std::clamp(2.0 * alpha, -1.0, 1.0) : 0.0};
    }
  }
  blocked_since_ = -1.0;
  DriveCommand cmd;
  cmd.angular = std::clamp(2.5 * alpha, -1.5, 1.5);
  if (std::abs(alpha) < 1.0) {
    const double slow = std::min(1.0, remaining / 0.6);
    cmd.linear = max_speed_ * std::cos(alpha) * std::max(0.25, slow);
  }
  return cmd;
}

DriveCommand Steer(RouteDriver* driver, Simulator* simulator) {
  const WorldState state = simulator->State();
  std::vector<Eigen::Vector2d> children;
  for (const AgentTruth& a : state.agents) children.push_back(a.map_from_agent.translation());
  const DriveCommand command = driver->Update(simulator->now(), state.map_from_base, children);
  simulator->SetVelocityCommand(command.linear, command.angular);
  return command;
}

}  // namespace classmate::sim
