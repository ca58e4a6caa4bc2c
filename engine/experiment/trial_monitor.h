#pragma once
// Ground truth of a running trial, sample by sample (the harness samples at
// the robot's 100 Hz control rate): contacts with static solids and with
// children, counted as episodes while the robot moves (a contact is the
// footprint within 1 cm of a solid or a child, exact geometry, or the
// simulator's bumper stopping a move: its collision grid is conservative, so
// it stops the robot a few centimetres before the shapes would touch); entries into no-go
// zones; the distance driven; the smallest clearances; and, for a robot
// placed inside a zone, what it drove before it was out.

#include <string>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/experiment/static_obstacles.h"
#include "engine/experiment/trial.h"
#include "engine/nav/polygon.h"
#include "engine/nav/velocity.h"

namespace classmate::experiment {

struct MonitorOptions {
  /// m: a footprint closer than this to a solid or a child touches it (the
  /// simulator's bumper stops a move before the shapes overlap).
  double contact_distance = 0.01;
  /// s out of contact before a new contact counts as a new collision.
  double episode_gap = 1.0;
  /// m/s (and rad/s): below this, with zero commanded to the wheels, the robot stands still.
  double still_speed = 1e-3;
  /// m from the start that count as "has started to move" (BARN's rule).
  double first_motion_distance = 0.1;
};

class TrialMonitor {
 public:
  /// `footprint`: the robot's body polygon in base_link. References must outlive the monitor.
  TrialMonitor(const StaticObstacles& obstacles, const nav::Polygon2& footprint, const TrialSpec& spec,
               const MonitorOptions& options = {});

  /// One sample: the true state, and what the wheels were told to do since the previous one.
  void Observe(const WorldState& state, const nav::Velocity2& wheels);

  /// Copies the counts, distances and events into `result`.
  void Fill(TrialResult* result) const;
  int collisions() const { return child_collisions_ + furniture_collisions_; }
  /// Stamp at which the robot was first `first_motion_distance` from its start; < 0 before.
  double first_motion_time() const { return first_motion_time_; }
  const Rigid2& pose() const { return pose_; }

 private:
  struct Episode {
    bool active = false;
    double last_contact = -1e9;
    /// Returns true when this contact starts a new episode.
    bool Contact(double now, bool touching, bool moving, double gap);
  };

  const StaticObstacles& obstacles_;
  nav::Polygon2 footprint_;
  const TrialSpec& spec_;
  MonitorOptions options_;

  bool first_ = true;
  Rigid2 pose_;
  double path_length_ = 0.0;
  double first_motion_time_ = -1.0;
  Episode furniture_;
  std::vector<Episode> children_;
  std::vector<bool> in_zone_;
  bool inside_start_zone_ = false;
  bool left_zone_ = false;
  double inside_distance_ = 0.0;
  int child_collisions_ = 0, furniture_collisions_ = 0, bumper_only_collisions_ = 0, zone_entries_ = 0;
  bool saw_children_ = false;
  double min_child_clearance_ = 1e9, min_furniture_clearance_ = 1e9;
  std::vector<std::string> events_;
};

}  // namespace classmate::experiment
