#include "engine/nav/dwa_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace classmate::nav {
namespace {

/// m a motion near a person may come nearer than standing still would (a
/// turn of the footprint polygon in place changes its distance a little).
constexpr double kNoNearer = 0.01;

double NormalizeAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

constexpr double kCarrotBeyondReach = 0.2;  // m past the fastest rollout's end

// Closest point index on the path to p, searching from the start.
std::size_t Closest(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = (path[i] - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

double DistanceToPath(const std::vector<Eigen::Vector2d>& path, std::size_t from, std::size_t to,
                      const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < to && i < path.size(); ++i) best = std::min(best, (path[i] - p).norm());
  return best;
}

}  // namespace

bool PersonLike(const TrackedObstacle& obstacle) {
  switch (obstacle.recognition) {
    case Recognition::kPerson: return true;
    case Recognition::kObject: return obstacle.dynamic;  // a chair a child pushes
    case Recognition::kUnknown: break;
  }
  return obstacle.dynamic || obstacle.radius <= 0.4;
}

DwaController::DwaController(ControllerConfig config, double control_period)
    : config_(config), control_period_(control_period) {}

bool DwaController::Collides(const LayeredCostmap& layers, const Costmap& costmap, const Rigid2& pose) const {
  const CostmapConfig& cc = layers.config();
  const int c = costmap.at(costmap.limits.CellOf(pose.translation()));
  if (c == kNoInformation) return !cc.unknown_is_free;
  if (c >= kInscribedObstacle) return true;
  const double inscribed = layers.inscribed_radius();
  const double circumscribed = layers.circumscribed_radius();
  // Costs are distances between cell centres, and so is the polygon test:
  // what the planner finds passable the controller may drive.
  if (circumscribed <= cc.inflation_radius) {
    const double at_circumscribed =
        (kInscribedObstacle - 1) * std::exp(-cc.cost_scaling_factor * (circumscribed - inscribed));
    if (c < std::floor(at_circumscribed)) return false;  // every lethal cell is beyond the footprint
  }
  return FootprintCoversCentres(costmap, pose, layers.footprint());
}

double DwaController::SpeedCap(const ControlRequest& request, double* nearest_person) const {
  const Eigen::Vector2d robot = request.map_from_base.translation();
  double cap = std::min(config_.max_linear, request.costmap->SpeedLimitAt(robot));
  *nearest_person = 1e9;
  if (request.obstacles != nullptr) {
    for (const TrackedObstacle& o : *request.obstacles) {
      if (!PersonLike(o)) continue;
      // Nearest over the next half second: a running child closes in.
      double d = 1e9;
      for (double t = 0.0; t <= 0.5; t += 0.25) d = std::min(d, (o.PredictedAt(t) - robot).norm() - o.radius);
      *nearest_person = std::min(*nearest_person, d);
    }
  }
  const double slow = config_.child_slow_speed, r = config_.child_slow_radius;
  if (*nearest_person <= r) {
    cap = std::min(cap, slow);
  } else {
    cap = std::min(cap, std::sqrt(slow * slow + 2.0 * config_.linear_acceleration * (*nearest_person - r)));
  }
  return cap;
}

ControlResult DwaController::Compute(const ControlRequest& request) const {
  ControlResult result;
  const std::vector<Eigen::Vector2d>& path = *request.path;
  const LayeredCostmap& layers = *request.costmap;
  const Costmap& costmap = request.grid != nullptr ? *request.grid : layers.costmap();
  const Rigid2& pose = request.map_from_base;
  result.speed_cap = SpeedCap(request, &result.nearest_person);
  if (path.empty()) {
    result.blocked = true;
    result.reason = "no path";
    return result;
  }
  // The carrot: `lookahead` along the path from its point nearest the
  // robot, and beyond what the fastest rollout covers: a carrot within reach
  // makes the rollout that ends on it, a slower one, the best (at 0.8 of the
  // reach the robot cruised at 0.36 of its 0.45 m/s).
  const std::size_t near = Closest(path, pose.translation());
  const double lookahead = std::max(config_.lookahead, result.speed_cap * config_.horizon + kCarrotBeyondReach);
  std::size_t carrot = near;
  double along = 0.0;
  while (carrot + 1 < path.size() && along < lookahead) {
    along += (path[carrot + 1] - path[carrot]).norm();
    ++carrot;
  }
  const Eigen::Vector2d target = path[carrot];
  const std::size_t path_end = std::min(path.size(), carrot + 1);

  // The dynamic window (reachable within one window of `window` seconds).
  const double window = std::max(control_period_, 0.2);
  const double v0 = request.measured.linear, w0 = request.measured.angular;
  const double v_lo = std::max(config_.min_linear, v0 - config_.linear_acceleration * window);
  const double v_hi = std::max(v_lo, std::min(result.speed_cap, v0 + config_.linear_acceleration * window));
  const double w_lo = std::max(-config_.max_angular, w0 - config_.angular_acceleration * window);
  const double w_hi = std::min(config_.max_angular, w0 + config_.angular_acceleration * window);

  std::vector<const TrackedObstacle*> people;
  if (request.obstacles != nullptr) {
    const double reach = config_.max_linear * config_.horizon + 3.0;
    for (const TrackedObstacle& o : *request.obstacles) {
      if (PersonLike(o) && (o.position - pose.translation()).norm() < reach) people.push_back(&o);
    }
  }
  const Polygon2& footprint = layers.footprint().polygon;
  const double circumscribed = layers.circumscribed_radius();

  // Already touching something (a child stepped close, the pose jumped):
  // any rollout collides at once, so admit those that move away instead —
  // the centre's cost never rising above where it starts.
  const bool stuck = Collides(layers, costmap, pose);
  const int start_cost = costmap.at(costmap.limits.CellOf(pose.translation()));
  // ... and, unless it is leaving a no-go zone, that keep the padded
  // footprint off the zones it is clear of now: from the inscribed band
  // beside a zone every cell's cost is 253, so "never rising" alone let the
  // robot slide along the band into the zone.
  const Costmap& keepout = layers.keepout_grid();
  const bool guard_zones = stuck && request.grid == nullptr && keepout.limits.num_cells() == costmap.limits.num_cells() &&
                           !FootprintCollides(keepout, pose, layers.footprint());
  const int steps = std::max(1, static_cast<int>(std::lround(config_.horizon / config_.time_step)));
  // Where a person will be, and how near the body would be to them if it
  // stood still: within the clearance, a motion is admissible when it comes
  // no nearer than that (stepping aside, backing off, turning). A child
  // standing beside the robot would otherwise forbid every motion, and the
  // robot would wait for a child who waits for it.
  const Polygon2 body_now = Transformed(pose, footprint);
  std::vector<Eigen::Vector2d> predicted(people.size() * static_cast<std::size_t>(steps));
  std::vector<double> standing(predicted.size());
  for (std::size_t j = 0; j < people.size(); ++j) {
    for (int k = 1; k <= steps; ++k) {
      const std::size_t at = j * static_cast<std::size_t>(steps) + static_cast<std::size_t>(k - 1);
      predicted[at] = people[j]->PredictedAt(std::min(k * config_.time_step, 2.0));
      standing[at] = Contains(body_now, predicted[at]) ? 0.0 : DistanceToBoundary(body_now, predicted[at]);
    }
  }

  double best_cost = std::numeric_limits<double>::infinity();
  Velocity2 best;
  const int nv = std::max(2, config_.linear_samples), nw = std::max(3, config_.angular_samples);
  for (int iv = 0; iv <= nv; ++iv) {
    // The last sample is "stop": zero if the window reaches it.
    const double v = iv < nv ? v_lo + (v_hi - v_lo) * iv / (nv - 1) : std::clamp(0.0, v_lo, v_hi);
    for (int iw = 0; iw <= nw; ++iw) {
      const double w = iw < nw ? w_lo + (w_hi - w_lo) * iw / (nw - 1) : std::clamp(0.0, w_lo, w_hi);
      Rigid2 p = pose;
      bool admissible = true;
      double max_cost = 0.0, person_penalty = 0.0;
      for (int k = 1; k <= steps && admissible; ++k) {
        const double dt = config_.time_step;
        p = Rigid2(p.x + v * dt * std::cos(p.theta + 0.5 * w * dt), p.y + v * dt * std::sin(p.theta + 0.5 * w * dt),
                   NormalizeAngle(p.theta + w * dt));
        const bool moving = std::abs(v) > 1e-3 || std::abs(w) > 1e-3;
        const int c = costmap.at(costmap.limits.CellOf(p.translation()));
        if (moving && (stuck ? (c > start_cost || c == kLethalObstacle ||
                                (guard_zones && FootprintCollides(keepout, p, layers.footprint())))
                             : Collides(layers, costmap, p))) {
          admissible = false;
          break;
        }
        if (c != kNoInformation) max_cost = std::max(max_cost, static_cast<double>(c));
        const double t = k * dt;
        if (people.empty()) continue;
        // The body's distance to a person is the polygon's where it matters
        // (within reach of the admissibility test), else bounded by the
        // centre's distance less the circumscribed radius (the penalty's).
        Polygon2 body;
        for (std::size_t j = 0; j < people.size(); ++j) {
          const TrackedObstacle* o = people[j];
          const std::size_t at = j * static_cast<std::size_t>(steps) + static_cast<std::size_t>(k - 1);
          const Eigen::Vector2d& q = predicted[at];
          const double far = (q - p.translation()).norm() - circumscribed;
          double d = far;
          if (far < o->radius + config_.person_clearance) {
            if (body.empty()) body = Transformed(p, footprint);
            d = Contains(body, q) ? 0.0 : DistanceToBoundary(body, q);
          }
          if (moving && t <= config_.person_horizon + 1e-9 && d < o->radius + config_.person_clearance &&
              d < standing[at] - kNoNearer) {
            admissible = false;
            break;
          }
          person_penalty = std::max(person_penalty, std::max(0.0, 1.0 - (d - o->radius)) );
        }
      }
      if (!admissible) continue;
      ++result.admissible;
      const double to_target = (p.translation() - target).norm();
      const double off_path = DistanceToPath(path, near, path_end, p.translation());
      const double bearing = std::atan2(target.y() - p.y, target.x() - p.x);
      const double heading = to_target > 0.15 ? std::abs(NormalizeAngle(bearing - p.theta)) : 0.0;
      const double speed = result.speed_cap > 1e-6 ? (result.speed_cap - v) / result.speed_cap : 0.0;
      const double cost = 1.0 * to_target + 0.5 * off_path + 0.25 * heading + 0.3 * max_cost / kMaxNonObstacle +
                          0.4 * person_penalty + 0.1 * speed;
      if (cost < best_cost) {
        best_cost = cost;
        best = {v, w};
      }
    }
  }
  if (!std::isfinite(best_cost)) {
    result.blocked = true;
    result.reason = "no collision-free motion";
    return result;
  }
  result.command = best;
  if (std::abs(best.linear) < 1e-3 && std::abs(best.angular) < 1e-3) {
    result.blocked = true;
    result.waiting_for_person = !people.empty();
    result.reason = people.empty() ? "no collision-free motion" : "waiting for a person to pass";
  }
  return result;
}

}  // namespace classmate::nav
