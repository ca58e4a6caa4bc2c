#include "tests/experiment/tiny_navigator.h"

#include <algorithm>
#include <cmath>

namespace classmate::experiment::testing {

TinyNavigator::TinyNavigator(const nav::NavigatorConfig& config)
    : config_(config), costmap_(config.costmap), planner_(config.planner) {}

void TinyNavigator::End(nav::Outcome outcome, const std::string& reason) {
  if (!status_.active()) return;
  status_.outcome = outcome;
  status_.reason = reason;
}

bool TinyNavigator::Plan(const Rigid2& from) {
  const nav::Costmap& costmap = costmap_.Update();
  const nav::GridPath path = planner_.Plan(costmap, costmap.limits.CellOf(from.translation()),
                                           costmap.limits.CellOf(goal_.pose.translation()));
  if (!path.found()) return false;
  path_.clear();
  for (const Eigen::Array2i& c : path.cells) path_.push_back(costmap.limits.CenterOf(c));
  path_.back() = goal_.pose.translation();
  return true;
}

nav::MissionStatus TinyNavigator::Start(const nav::Mission& mission, const Rigid2& map_from_base) {
  status_ = nav::MissionStatus();
  if (mission.goals.empty()) {
    status_.outcome = nav::Outcome::kUnreachable;
    status_.reason = "no goal";
    return status_;
  }
  goal_ = mission.goals.front();
  turning_to_goal_ = false;
  status_.outcome = nav::Outcome::kActive;
  if (!Plan(map_from_base)) {
    status_.outcome = nav::Outcome::kUnreachable;
    status_.reason = "no path";
  }
  return status_;
}

nav::Velocity2 TinyNavigator::Step(double stamp, const Rigid2& pose, const nav::Velocity2&) {
  if (!status_.active()) return {};
  if (stamp - last_plan_ >= 1.0) {
    last_plan_ = stamp;
    Plan(pose);  // keeps the old path when the new costmap has none
  }
  const Eigen::Vector2d here = pose.translation();
  const Eigen::Vector2d to_goal = goal_.pose.translation() - here;
  const double max_speed = std::min(0.4, config_.controller.max_linear);
  // At the goal's position: turn to its heading.
  if (turning_to_goal_ || to_goal.norm() < 0.6 * goal_.xy_tolerance) {
    turning_to_goal_ = to_goal.norm() < goal_.xy_tolerance;
    const double error = NormalizeAngle(goal_.pose.theta - pose.theta);
    if (std::abs(error) < 0.4 * goal_.yaw_tolerance_deg * M_PI / 180.0) {
      status_.outcome = nav::Outcome::kReached;
      status_.goals_reached = 1;
      return {};
    }
    if (turning_to_goal_) return {0.0, std::clamp(2.0 * error, -0.8, 0.8)};
  }
  // Pure pursuit: the first path point 0.4 m away (the goal itself near the end).
  Eigen::Vector2d target = goal_.pose.translation();
  std::size_t nearest = 0;
  for (std::size_t i = 0; i < path_.size(); ++i) {
    if ((path_[i] - here).norm() < (path_[nearest] - here).norm()) nearest = i;
  }
  for (std::size_t i = nearest; i < path_.size(); ++i) {
    if ((path_[i] - here).norm() >= 0.4) {
      target = path_[i];
      break;
    }
  }
  const Eigen::Vector2d d = target - here;
  const double alpha = NormalizeAngle(std::atan2(d.y(), d.x()) - pose.theta);
  if (std::abs(alpha) > 0.6) return {0.0, std::clamp(2.0 * alpha, -1.0, 1.0)};
  const double v = std::min(max_speed, 0.6 * to_goal.norm() + 0.03);
  return {v, std::clamp(2.0 * v * std::sin(alpha) / std::max(d.norm(), 0.1), -1.0, 1.0)};
}

}  // namespace classmate::experiment::testing
