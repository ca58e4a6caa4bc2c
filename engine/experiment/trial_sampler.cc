#include "engine/experiment/trial_sampler.h"

#include <cmath>
#include <string>

#include "engine/experiment/free_space.h"
#include "engine/experiment/geometry.h"
#include "engine/sim/random.h"

namespace classmate::experiment {
namespace {

// Stream numbers of the seed: one per trial for drawing, one per trial for its simulator.
constexpr std::uint64_t kDrawStream = 1;
constexpr std::uint64_t kSimStream = 1u << 20;

FreeSpace Blocked(const sim::ClearanceMap& clearance, double radius, const nav::ZoneSet& zones, int except = -1) {
  FreeSpace space(clearance, radius);
  for (std::size_t k = 0; k < zones.no_go.size(); ++k) {
    if (static_cast<int>(k) != except) space.Block(zones.no_go[k].polygon);
  }
  return space;
}

nav::Polygon2 Rectangle(const Eigen::Vector2d& centre, double length, double width, double yaw) {
  world::Box box;
  box.center = centre;
  box.yaw = yaw;
  box.half_size = Eigen::Vector2d(length / 2, width / 2);
  return BoxPolygon(box);
}

class Drawer {
 public:
  Drawer(const sim::ClearanceMap& clearance, const world::World& world, const SamplerOptions& o)
      : clearance_(clearance), o_(o), space_(Blocked(clearance, o.robot_radius, o.fixed_zones)) {
    for (const Eigen::Vector2d& p : space_.FreeCells(o.robot_radius + o.place_margin)) {
      bool near_child = false;
      for (const world::ChildSpec& c : world.children) {
        near_child = near_child || (p - c.waypoints.front()).norm() < o.robot_radius + c.radius + o.child_margin;
      }
      if (!near_child) places_.push_back(p);
    }
  }

  TrialSpec Draw(int index) const {
    sim::Random rng = sim::Random(o_.seed).Fork(kDrawStream + static_cast<std::uint64_t>(index));
    const bool inside = o_.zones == ZoneMode::kRandom && o_.inside_every > 0 && index % o_.inside_every == o_.inside_every - 1;
    for (int attempt = 0; attempt < o_.max_attempts && places_.size() >= 2; ++attempt) {
      const Rigid2 start = Place(&rng), goal = Place(&rng);
      if ((goal.translation() - start.translation()).norm() < o_.min_separation) continue;
      if (!space_.Connected(start.translation(), goal.translation())) continue;
      nav::ZoneSet zones = o_.zones == ZoneMode::kFixed ? o_.fixed_zones : nav::ZoneSet{};
      int start_zone = -1;
      if (inside) {
        if (!ZoneAroundStart(start, goal, &rng, &zones)) continue;
        start_zone = 0;
      }
      if (o_.zones == ZoneMode::kRandom) {
        const int count = 1 + static_cast<int>(rng.Next() % static_cast<std::uint64_t>(std::max(1, o_.max_random_zones)));
        for (int k = 0; k < count; ++k) AddRandomZone(start, goal, start_zone, &rng, &zones);
      }
      try {
        TrialSpec spec = MakeTrial(clearance_, o_.robot_radius, start, goal, zones, start_zone, o_.nominal_speed);
        spec.index = index;
        spec.seed = sim::Random(o_.seed).Fork(kSimStream + static_cast<std::uint64_t>(index)).Next();
        return spec;
      } catch (const std::runtime_error&) {
        continue;  // the zones left no way: draw again
      }
    }
    throw std::runtime_error("cannot draw trial " + std::to_string(index + 1) + ": no two reachable free places " +
                             std::to_string(o_.min_separation) + " m apart (after " +
                             std::to_string(o_.max_attempts) + " draws)");
  }

 private:
  Rigid2 Place(sim::Random* rng) const {
    const Eigen::Vector2d p = places_[rng->Next() % places_.size()];
    const double h = clearance_.resolution() / 2;  // anywhere in the cell
    return {p.x() + rng->Uniform(-h, h), p.y() + rng->Uniform(-h, h), rng->Uniform(-M_PI, M_PI)};
  }

  bool Clear(const nav::Polygon2& zone, const Rigid2& pose) const {
    return PolygonDiscDistance(zone, pose.translation(), o_.robot_radius + o_.zone_margin) > 0.0;
  }

  // A rectangle holding the start (the robot finds itself inside a zone); the goal stays clear of it.
  bool ZoneAroundStart(const Rigid2& start, const Rigid2& goal, sim::Random* rng, nav::ZoneSet* zones) const {
    const double length = rng->Uniform(0.8, 1.6), width = rng->Uniform(0.8, 1.6), yaw = rng->Uniform(-M_PI, M_PI);
    const Eigen::Vector2d offset(rng->Uniform(-length / 2 + 0.05, length / 2 - 0.05),
                                 rng->Uniform(-width / 2 + 0.05, width / 2 - 0.05));
    const Rigid2 map_from_zone(start.x, start.y, yaw);
    const nav::Polygon2 zone = Rectangle(map_from_zone * (-offset), length, width, yaw);
    if (!Clear(zone, goal)) return false;
    zones->no_go.insert(zones->no_go.begin(), {"zone drawn around the start", zone});
    return true;
  }

  // A rectangle on the way (half of them on the straight line between start and goal) or anywhere free.
  // (`start_zone`: the zone around the start, left out of the check; MakeTrial checks the way out.)
  void AddRandomZone(const Rigid2& start, const Rigid2& goal, int start_zone, sim::Random* rng,
                     nav::ZoneSet* zones) const {
    for (int attempt = 0; attempt < 30; ++attempt) {
      const Eigen::Vector2d centre =
          rng->Uniform() < 0.5 ? start.translation() + rng->Uniform(0.2, 0.8) * (goal.translation() - start.translation())
                               : places_[rng->Next() % places_.size()];
      const nav::Polygon2 zone =
          Rectangle(centre, rng->Uniform(0.6, 2.0), rng->Uniform(0.4, 1.2), rng->Uniform(-M_PI, M_PI));
      if (!Clear(zone, start) || !Clear(zone, goal)) continue;
      nav::ZoneSet with = *zones;
      with.no_go.push_back({"random zone " + std::to_string(zones->no_go.size() + 1), zone});
      if (!Blocked(clearance_, o_.robot_radius, with, start_zone).Connected(start.translation(), goal.translation())) {
        continue;
      }
      *zones = std::move(with);
      return;
    }
  }

  const sim::ClearanceMap& clearance_;
  const SamplerOptions& o_;
  FreeSpace space_;                    // with the fixed zones
  std::vector<Eigen::Vector2d> places_;  // where a robot may be placed
};

}  // namespace

TrialSpec MakeTrial(const sim::ClearanceMap& clearance, double robot_radius, const Rigid2& start, const Rigid2& goal,
                    const nav::ZoneSet& zones, int start_zone, double nominal_speed) {
  TrialSpec spec;
  spec.start = start;
  spec.goal = goal;
  spec.zones = zones;
  spec.start_zone = start_zone;
  const FreeSpace space = Blocked(clearance, robot_radius, zones);
  if (start_zone < 0) {
    const FreePath path = space.ShortestPath(start.translation(), goal.translation());
    if (!path.found) throw std::runtime_error("the goal cannot be reached from the start on ground truth");
    spec.optimal_length = path.length;
  } else {
    // Out of the zone by the shortest way, to a place from where the goal can be reached.
    const FreeSpace others = Blocked(clearance, robot_radius, zones, start_zone);
    const FreePath out = others.ShortestPathTo(start.translation(), [&](const Eigen::Vector2d& p) {
      return space.Connected(p, goal.translation());
    });
    if (!out.found) throw std::runtime_error("no way out of the start zone leads to the goal");
    const FreePath onward = space.ShortestPath(out.points.back(), goal.translation());
    if (!onward.found) throw std::runtime_error("the goal cannot be reached from the start zone's exit");
    spec.shortest_exit = out.length;
    spec.optimal_length = out.length + onward.length;
  }
  spec.time_limit = TimeLimit(spec.optimal_length, nominal_speed);
  return spec;
}

std::vector<TrialSpec> SampleTrials(const sim::ClearanceMap& clearance, const world::World& world,
                                    const SamplerOptions& options) {
  const Drawer drawer(clearance, world, options);
  std::vector<TrialSpec> specs;
  for (int i = 0; i < options.trials; ++i) specs.push_back(drawer.Draw(i));
  return specs;
}

}  // namespace classmate::experiment
