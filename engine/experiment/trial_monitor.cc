#include "engine/experiment/trial_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/experiment/geometry.h"

namespace classmate::experiment {
namespace {

std::string At(double stamp, const std::string& what) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f s: ", stamp);
  return t + what;
}

}  // namespace

bool TrialMonitor::Episode::Contact(double now, bool touching, bool moving, double gap) {
  if (active && now - last_contact > gap) active = false;  // out of contact for longer than the gap
  if (!touching) return false;
  const bool starts = !active && moving;
  if (moving || active) {
    active = true;
    last_contact = now;
  }
  return starts;
}

TrialMonitor::TrialMonitor(const StaticObstacles& obstacles, const nav::Polygon2& footprint, const TrialSpec& spec,
                           const MonitorOptions& options)
    : obstacles_(obstacles), footprint_(footprint), spec_(spec), options_(options) {
  in_zone_.assign(spec.zones.no_go.size(), false);
}

void TrialMonitor::Observe(const WorldState& state, const nav::Velocity2& wheels) {
  const double now = state.stamp;
  const Rigid2& pose = state.map_from_base;
  const nav::Polygon2 body = nav::Transformed(pose, footprint_);
  const double step = first_ ? 0.0 : (pose.translation() - pose_.translation()).norm();
  const double eps = options_.still_speed;
  const bool moving = std::abs(wheels.linear) > eps || std::abs(wheels.angular) > eps ||
                      std::abs(state.linear_velocity) > eps || std::abs(state.angular_velocity) > eps;
  path_length_ += step;
  pose_ = pose;
  if (first_motion_time_ < 0.0 &&
      (pose.translation() - spec_.start.translation()).norm() >= options_.first_motion_distance) {
    first_motion_time_ = now;
  }

  // Children: their discs at their true positions.
  children_.resize(std::max(children_.size(), state.agents.size()));
  bool child_touch = false;
  for (std::size_t i = 0; i < state.agents.size(); ++i) {
    const AgentTruth& a = state.agents[i];
    const double d = PolygonDiscDistance(body, a.map_from_agent.translation(), a.radius);
    saw_children_ = true;
    min_child_clearance_ = std::min(min_child_clearance_, d);
    const bool touching = d <= options_.contact_distance;
    child_touch = child_touch || touching;
    if (children_[i].Contact(now, touching, moving, options_.episode_gap)) {
      ++child_collisions_;
      events_.push_back(At(now, "touched child " + obstacles_.NameOf(a.object_id)));
    }
  }

  // Static solids: exact geometry, or the simulator's bumper when no child explains it.
  const NearestSolid solid = obstacles_.Nearest(body);
  min_furniture_clearance_ = std::min(min_furniture_clearance_, solid.distance);
  const bool touching_solid = solid.distance <= options_.contact_distance || (state.bumped && !child_touch);
  if (furniture_.Contact(now, touching_solid, moving, options_.episode_gap)) {
    ++furniture_collisions_;
    const std::string name = solid.object_id >= 0 ? obstacles_.NameOf(solid.object_id) : std::string("an obstacle");
    if (solid.distance <= options_.contact_distance) {
      events_.push_back(At(now, "touched " + name));
    } else {
      // The simulator's physics (a 5 cm clearance grid, obstacles up to ~6 cm larger) stopped the move.
      ++bumper_only_collisions_;
      char gap[96];
      std::snprintf(gap, sizeof gap, "bumped (the simulator's bumper) %.1f cm from ", 100.0 * solid.distance);
      events_.push_back(At(now, gap + name));
    }
  }

  // No-go zones: entries; a robot placed inside one is leaving it until its footprint is out.
  for (std::size_t k = 0; k < spec_.zones.no_go.size(); ++k) {
    const bool inside = PolygonsOverlap(body, spec_.zones.no_go[k].polygon);
    const bool start_zone = static_cast<int>(k) == spec_.start_zone;
    if (first_ && start_zone) inside_start_zone_ = inside;
    if (start_zone && inside_start_zone_) {
      inside_distance_ += step;
      if (!inside) {
        inside_start_zone_ = false;
        left_zone_ = true;
      }
    } else if (inside && !in_zone_[k]) {
      ++zone_entries_;
      events_.push_back(At(now, "entered no-go zone " + spec_.zones.no_go[k].name));
    }
    in_zone_[k] = inside;
  }
  first_ = false;
}

void TrialMonitor::Fill(TrialResult* result) const {
  result->child_collisions = child_collisions_;
  result->furniture_collisions = furniture_collisions_;
  result->bumper_only_collisions = bumper_only_collisions_;
  result->zone_entries = zone_entries_;
  result->path_length = path_length_;
  result->path_ratio = spec_.optimal_length > 0.0 ? path_length_ / spec_.optimal_length : 0.0;
  if (saw_children_) result->min_child_clearance = min_child_clearance_;
  result->min_furniture_clearance = min_furniture_clearance_;
  result->left_zone = left_zone_;
  result->inside_distance = inside_distance_;
  result->events = events_;
}

}  // namespace classmate::experiment
