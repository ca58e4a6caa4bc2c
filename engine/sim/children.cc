#include "engine/sim/children.h"

#include <cmath>

namespace classmate::sim {

Children::Children(const world::World& world, const ClearanceMap& clearance, const Random& rng)
    : clearance_(clearance), specs_(world.children), rng_(rng), bounds_(world.Bounds()) {
  for (const world::ChildSpec& s : specs_) {
    AgentState a;
    a.object_id = s.object_id;
    a.position = s.waypoints.front();
    a.pausing = true;
    agents_.push_back(a);
    Plan p;
    p.pause_left = rng_.Uniform(0.0, s.pause_max);
    p.target = a.position;
    plans_.push_back(p);
  }
}

bool Children::Free(std::size_t i, const Eigen::Vector2d& p, const Rigid2& robot,
                    double robot_radius) const {
  const double r = specs_[i].radius;
  if (clearance_.Clearance(p) < r) return false;
  const Eigen::Vector2d here = agents_[i].position;
  // Do not step into the robot or another child (stepping away is allowed).
  auto blocks = [&](const Eigen::Vector2d& c, double rr) {
    const double need = r + rr + 0.05;
    return (p - c).norm() < need && (p - c).norm() < (here - c).norm();
  };
  if (blocks(robot.translation(), robot_radius)) return false;
  for (std::size_t j = 0; j < agents_.size(); ++j) {
    if (j != i && blocks(agents_[j].position, specs_[j].radius)) return false;
  }
  return true;
}

bool Children::LegClear(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double r) const {
  // The first few centimetres are exempt: a child may stand close to a table.
  const Eigen::Vector2d d = to - from;
  if (d.norm() < 0.2) return false;
  return clearance_.SegmentClear(from + 0.1 * d.normalized(), to, r);
}

void Children::NewLeg(std::size_t i, const Rigid2& robot) {
  const world::ChildSpec& s = specs_[i];
  AgentState& a = agents_[i];
  Plan& p = plans_[i];
  p.speed = rng_.Uniform(s.speed_min, s.speed_max);
  p.blocked_for = 0.0;
  a.crossing = false;
  const double r = s.radius + 0.03;

  // Sometimes: run across the robot's path, a little ahead of it.
  const double u_cross = rng_.Uniform();
  const double ahead = rng_.Uniform(0.8, 2.0);
  if (u_cross < s.cross_robot_path_probability &&
      (robot.translation() - a.position).norm() < 5.0) {
    const Eigen::Vector2d x = robot * Eigen::Vector2d(ahead, 0.0);
    const Eigen::Vector2d dir = x - a.position;
    if (dir.norm() > 0.3) {
      for (const double beyond : {1.2, 0.6, 0.0}) {
        const Eigen::Vector2d goal = x + dir.normalized() * beyond;
        if (LegClear(a.position, goal, r)) {
          p.target = goal;
          a.crossing = true;
          return;
        }
      }
    }
  }
  if (s.behaviour == world::ChildSpec::Behaviour::kWaypoints) {
    p.target = s.waypoints[p.next_waypoint];
    p.next_waypoint = (p.next_waypoint + 1) % s.waypoints.size();
    return;
  }
  for (int tries = 0; tries < 40; ++tries) {
    const Eigen::Vector2d goal(rng_.Uniform(bounds_.min().x(), bounds_.max().x()),
                               rng_.Uniform(bounds_.min().y(), bounds_.max().y()));
    if ((goal - a.position).norm() > 5.0 || clearance_.Clearance(goal) < r + 0.05) continue;
    if (LegClear(a.position, goal, r)) {
      p.target = goal;
      return;
    }
  }
  p.target = a.position;  // nowhere to go: stay and try again after a pause
}

void Children::Step(double dt, const Rigid2& robot, double robot_radius) {
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    AgentState& a = agents_[i];
    Plan& p = plans_[i];
    const world::ChildSpec& s = specs_[i];
    if (a.pausing) {
      a.velocity.setZero();
      p.pause_left -= dt;
      if (p.pause_left > 0.0) continue;
      a.pausing = false;
      NewLeg(i, robot);
    }
    const Eigen::Vector2d to_goal = p.target - a.position;
    const double dist = to_goal.norm();
    if (dist < 0.1 || p.blocked_for > 2.0) {
      a.pausing = true;
      a.crossing = false;
      a.velocity.setZero();
      p.pause_left = p.blocked_for > 2.0 ? 0.5 : rng_.Uniform(s.pause_min, s.pause_max);
      continue;
    }
    const double step = std::min(dist, p.speed * dt);
    const double goal_heading = std::atan2(to_goal.y(), to_goal.x());
    bool moved = false, straight = false;
    // Straight at the goal, else veer around what is in the way.
    for (const double veer : {0.0, 0.5, -0.5, 1.0, -1.0, 1.5, -1.5}) {
      const double h = goal_heading + veer;
      const Eigen::Vector2d next = a.position + step * Eigen::Vector2d(std::cos(h), std::sin(h));
      if (!Free(i, next, robot, robot_radius)) continue;
      a.velocity = (next - a.position) / dt;
      a.position = next;
      a.heading = h;
      moved = true;
      straight = veer == 0.0;
      break;
    }
    if (straight) {
      p.blocked_for = 0.0;
    } else if (moved) {
      p.blocked_for += 0.5 * dt;  // veering for long: give up this leg
    } else {
      a.velocity.setZero();
      p.blocked_for += dt;
    }
  }
}

void SetChildCount(world::World* world, const ClearanceMap& clearance, int count,
                   std::uint64_t seed) {
  if (count < 0) return;
  // Dropping children keeps their Object entries (ids stay stable) but removes the agents.
  while (static_cast<int>(world->children.size()) > count) world->children.pop_back();
  Random rng(seed ^ 0xC4A1D5EEDull);
  const Eigen::AlignedBox2d b = world->Bounds();
  const world::Rgb shirts[] = {{220, 60, 60}, {60, 110, 220}, {250, 190, 40}, {90, 180, 90},
                               {170, 80, 200}, {240, 130, 40}};
  int guard = 0;
  while (static_cast<int>(world->children.size()) < count && guard++ < 10000) {
    const Eigen::Vector2d p(rng.Uniform(b.min().x(), b.max().x()), rng.Uniform(b.min().y(), b.max().y()));
    if (clearance.Clearance(p) < 0.45) continue;
    if ((p - world->robot_start.translation()).norm() < 1.0) continue;
    bool near_other = false;
    for (const auto& c : world->children) near_other |= (c.waypoints.front() - p).norm() < 0.8;
    if (near_other) continue;
    world::ChildSpec c;
    const std::size_t k = world->children.size();
    c.name = "extra child " + std::to_string(k + 1);
    c.radius = rng.Uniform(0.15, 0.25);
    c.height = rng.Uniform(0.9, 1.2);
    c.behaviour = world::ChildSpec::Behaviour::kRandom;
    c.waypoints = {p};
    c.color = shirts[k % 6];
    world::Object o;
    o.id = static_cast<int>(world->objects.size());
    o.name = c.name;
    o.cls = world::ObjectClass::kChild;
    o.dynamic = true;
    world->objects.push_back(o);
    c.object_id = o.id;
    world->children.push_back(c);
  }
}

}  // namespace classmate::sim
