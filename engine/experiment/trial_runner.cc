#include "engine/experiment/trial_runner.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace classmate::experiment {
namespace {

// Time spent in the navigator's calls: this thread's CPU time and the wall clock.
class NavigatorClock {
 public:
  struct Lap {
    double cpu_ms = 0.0, wall_ms = 0.0;
  };
  template <typename Call>
  void Time(Call&& call) {
    const double cpu0 = CpuMs();
    const auto wall0 = std::chrono::steady_clock::now();
    call();
    lap_.cpu_ms += CpuMs() - cpu0;
    lap_.wall_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  }
  /// What was spent since the last Take.
  Lap Take() { return std::exchange(lap_, Lap{}); }

 private:
  static double CpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
  Lap lap_;
};

// The robot's readings, handed on as the robot and the console would.
class Feed : public sim::SensorSink {
 public:
  Feed(slam::SlamRuntime* poses, NavigatorUnderTest* navigator, BaseGuard* guard, const sim::SimConfig& sim,
       const Rigid2& start, NavigatorClock* clock)
      : poses_(poses),
        navigator_(navigator),
        clock_(clock),
        guard_(guard),
        base_from_laser_(sim.base_from_laser),
        base_from_camera_(sim::BaseFromCamera(sim)),
        map_from_odom_(start) {}

  void OnOdometry(const OdometryReading& odom) override {
    poses_->AddOdometry(odom);
    odom_ = odom;
  }
  void OnScan(const LaserScan& scan, const ScanTruth&) override {
    guard_->OnScan(scan.stamp, scan, base_from_laser_);
    poses_->AddScan(scan, base_from_laser_);
    poses_->Flush();  // this scan's pose before the next control cycle
    if (const auto snapshot = poses_->LatestSnapshot()) {
      map_from_odom_ = snapshot->map_from_odom;
      clock_->Time([&] { navigator_->AddScan(scan.stamp, snapshot->map_from_laser, scan); });
    }
  }
  // The camera's frame goes to the navigator at the pose localized now (the
  // odometry of the frame's stamp: readings come in stamp order).
  void OnRgbd(const RgbdFrame& frame, const FrameTruth&) override {
    const Rigid2 base = Pose();
    Eigen::Isometry3d map_from_base = Eigen::Isometry3d::Identity();
    map_from_base.translation() = Eigen::Vector3d(base.x, base.y, 0.0);
    map_from_base.linear() = Eigen::AngleAxisd(base.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    clock_->Time([&] { navigator_->AddDepth(frame.stamp, map_from_base * base_from_camera_, frame); });
  }
  /// Where the localization says the robot is now.
  Rigid2 Pose() const { return map_from_odom_ * odom_.odom_from_base; }
  nav::Velocity2 Measured() const { return {odom_.linear_velocity, odom_.angular_velocity}; }

 private:
  slam::SlamRuntime* poses_;
  NavigatorUnderTest* navigator_;
  NavigatorClock* clock_;
  BaseGuard* guard_;

  Rigid2 base_from_laser_;
  Eigen::Isometry3d base_from_camera_;
  Rigid2 map_from_odom_;
  OdometryReading odom_;  // odom starts at the robot's start: identity
};

nav::ZoneSet InMap(const Rigid2& map_from_world, nav::ZoneSet zones) {
  for (nav::NoGoZone& z : zones.no_go) z.polygon = nav::Transformed(map_from_world, z.polygon);
  for (nav::SpeedZone& z : zones.speed) z.polygon = nav::Transformed(map_from_world, z.polygon);
  for (nav::VirtualWall& w : zones.walls) w.points = nav::Transformed(map_from_world, w.points);
  return zones;
}

// What a trace line was last printed for (RunnerOptions::trace).
struct TraceState {
  double stamp = -1e9;
  std::string recovery;
  bool leaving = false;
  RobotStop::Kind stop = RobotStop::Kind::kNone;
};

void Trace(const std::function<void(const std::string&)>& out, double t, const Rigid2& truth, const Rigid2& localized,
           const nav::Velocity2& command, const nav::MissionStatus& status, const RobotStop& stop,
           const WorldState& world, TraceState* last) {
  const bool changed = status.recovery != last->recovery || status.leaving_no_go_zone != last->leaving ||
                       stop.kind != last->stop;
  if (!changed && t - last->stamp < 1.0 - 1e-9) return;
  *last = {t, status.recovery, status.leaving_no_go_zone, stop.kind};
  char line[512];
  std::snprintf(line, sizeof line,
                "  %6.2f s: at (%.2f, %.2f, %.0f deg), localized %.3f m off; command %.2f m/s %.2f rad/s, cap %.2f; "
                "path %zu points, %.2f m to go; replans %d%s%s%s%s%s",
                t, truth.x, truth.y, truth.theta * 180.0 / M_PI, (localized.translation() - truth.translation()).norm(),
                command.linear, command.angular, status.speed_cap, status.path.size(), status.distance_remaining,
                status.replans, status.leaving_no_go_zone ? "; leaving a no-go zone" : "",
                status.recovery.empty() ? "" : "; recovery: ", status.recovery.c_str(),
                stop.kind == RobotStop::Kind::kNone ? "" : "; robot stopped: ", stop.why.c_str());
  std::string text = line;
  if (!status.plan_problem.empty()) text += "; " + status.plan_problem;
  for (const AgentTruth& a : world.agents) {
    const double gap = (a.map_from_agent.translation() - truth.translation()).norm();
    if (gap > 2.0) continue;
    std::snprintf(line, sizeof line, "; child at (%.2f, %.2f) %.2f m/s", a.map_from_agent.x, a.map_from_agent.y,
                  a.velocity.norm());
    text += line;
  }
  out(text);
}

}  // namespace

TrialOutcome OutcomeOf(nav::Outcome outcome) {
  switch (outcome) {
    case nav::Outcome::kReached: return TrialOutcome::kReached;
    case nav::Outcome::kBlocked: return TrialOutcome::kBlocked;
    case nav::Outcome::kUnreachable: return TrialOutcome::kUnreachable;
    case nav::Outcome::kStopped: return TrialOutcome::kStopped;
    case nav::Outcome::kCancelled:
    case nav::Outcome::kIdle:
    case nav::Outcome::kActive: break;
  }
  return TrialOutcome::kCancelled;
}

TrialRunner::TrialRunner(TrialContext context, NavigatorFactory navigators, GuardFactory guards)
    : context_(std::move(context)),
      navigators_(std::move(navigators)),
      guards_(std::move(guards)),
      obstacles_(context_.world, 0.04, context_.sim.base.body_height) {
  if (!navigators_ || !context_.pose_source || !context_.map) {
    throw std::invalid_argument("a trial needs a navigator, a pose source and a map");
  }
}

TrialResult TrialRunner::Run(const TrialSpec& spec) const {
  const RunnerOptions& options = context_.options;
  world::World world = context_.world;
  world.robot_start = spec.start;
  sim::SimConfig sim_config = context_.sim;
  sim_config.seed = spec.seed;
  sim_config.camera_enabled = options.camera;
  sim_config.defer_camera = false;  // frames rendered in step, in simulated time
  sim::Simulator simulator(world, sim_config);
  const Rigid2& map_from_world = context_.map_from_world;
  const Rigid2 start_in_map = map_from_world * spec.start;
  const std::unique_ptr<slam::SlamRuntime> poses = context_.pose_source(start_in_map);
  const std::unique_ptr<NavigatorUnderTest> navigator = navigators_(context_.navigator);
  const std::unique_ptr<BaseGuard> guard = guards_ ? guards_() : std::make_unique<DirectDrive>();
  navigator->SetMap(*context_.map);
  if (context_.depth_marks) navigator->AddDepthMarks(*context_.depth_marks);
  navigator->SetZones(InMap(map_from_world, spec.zones));
  TrialMonitor monitor(obstacles_, context_.footprint, spec, options.monitor);
  NavigatorClock clock;
  Feed feed(poses.get(), navigator.get(), guard.get(), sim_config, start_in_map, &clock);

  simulator.AdvanceTo(0.0, &feed);  // the readings at t = 0
  monitor.Observe(simulator.State(), {});
  nav::Mission mission;
  mission.goals.push_back({map_from_world * spec.goal, "", spec.xy_tolerance, spec.yaw_tolerance_deg});

  TrialResult result;
  double end_time = 0.0;
  const nav::MissionStatus started = navigator->Start(mission, feed.Pose());
  bool done = !started.active();
  if (done) {
    result.outcome = OutcomeOf(started.outcome);
    result.reason = started.reason;
  }
  const int substeps = std::max(1, static_cast<int>(std::lround(options.control_period / options.robot_period)));
  RobotStop held;  // the stop holding the robot (one that lapses for less than a control cycle goes on)
  double held_since = 0.0, held_seen = 0.0;
  bool reported = false;
  double next_map = context_.live_map_period;
  TraceState last_trace;
  if (options.trace) {
    char line[160];
    std::snprintf(line, sizeof line, "  start (%.2f, %.2f, %.0f deg), goal (%.2f, %.2f, %.0f deg)", spec.start.x,
                  spec.start.y, spec.start.theta * 180.0 / M_PI, spec.goal.x, spec.goal.y, spec.goal.theta * 180.0 / M_PI);
    options.trace(line);
    for (const nav::NoGoZone& zone : spec.zones.no_go) {
      std::string text = "  no-go zone " + zone.name + ":";
      for (const Eigen::Vector2d& v : zone.polygon) {
        std::snprintf(line, sizeof line, " (%.2f, %.2f)", v.x(), v.y());
        text += line;
      }
      options.trace(text);
    }
  }
  for (long k = 0; !done; ++k) {
    const double t = static_cast<double>(k) * options.control_period;
    end_time = t;
    const double elapsed = options.clock_from_first_motion && monitor.first_motion_time() >= 0.0
                               ? t - monitor.first_motion_time()
                               : t;
    if (elapsed >= spec.time_limit) {
      navigator->Cancel();
      result.outcome = TrialOutcome::kTimeout;
      result.reason = "the time limit passed";
      break;
    }
    nav::Velocity2 command;
    clock.Time([&] { command = navigator->Step(t, feed.Pose(), feed.Measured()); });
    const NavigatorClock::Lap lap = clock.Take();
    result.cycle_cpu_ms.push_back(static_cast<float>(lap.cpu_ms));
    result.cycle_wall_ms.push_back(static_cast<float>(lap.wall_ms));
    if (options.trace) Trace(options.trace, t, monitor.pose(), map_from_world.inverse() * feed.Pose(), command,
                             navigator->status(), held, simulator.State(), &last_trace);
    if (!navigator->status().active()) {
      result.outcome = OutcomeOf(navigator->status().outcome);
      result.reason = navigator->status().reason;
      break;
    }
    if (context_.live_map && t >= next_map) {
      next_map = t + context_.live_map_period;
      navigator->SetMap(context_.live_map(*poses));
    }
    guard->OnCommand(t, command);
    for (int j = 0; j < substeps && !done; ++j) {
      const double now = t + j * options.robot_period;
      const nav::Velocity2 wheels = guard->Update(now, options.robot_period);
      simulator.SetVelocityCommand(wheels.linear, wheels.angular);
      simulator.AdvanceTo(now + options.robot_period, &feed);
      monitor.Observe(simulator.State(), wheels);
      // The robot's own stops, reported to the navigator as the link would (RunnerOptions).
      const RobotStop stop = guard->Stop();
      using Kind = RobotStop::Kind;
      if (stop.kind != Kind::kNone) {
        if (held.kind == Kind::kNone || (stop.kind == Kind::kEstop && held.kind != Kind::kEstop)) {
          held = stop;
          held_since = now;
          reported = false;
          result.protective_stops += stop.kind == Kind::kProtective;
        }
        held_seen = now;
      } else if (held.kind != Kind::kNone && now - held_seen >= options.control_period) {
        held = {};
      }
      const double report_after = held.kind == Kind::kEstop ? 0.0 : options.protective_stop_report_after;
      if (held.kind != Kind::kNone && !reported && now + options.robot_period - held_since >= report_after) {
        navigator->OnRobotStopped(held.why);
        reported = true;
      }
      if (options.end_on_collision && monitor.collisions() > 0) {
        result.outcome = TrialOutcome::kStopped;
        result.reason = "collision";
        done = true;
      } else if (options.referee_goal_radius > 0.0 &&
                 (monitor.pose().translation() - spec.goal.translation()).norm() <= options.referee_goal_radius) {
        result.outcome = TrialOutcome::kReached;
        result.reason = "within the referee's radius of the goal";
        done = true;
      }
      end_time = now + options.robot_period;
    }
    if (done) navigator->Cancel();
  }

  // Come to rest (zero commands through the guard), still watched by ground truth.
  for (double s = 0.0; s < options.settle_time; s += options.robot_period) {
    const double now = end_time + s;
    guard->OnCommand(now, {});
    const nav::Velocity2 wheels = guard->Update(now, options.robot_period);
    simulator.SetVelocityCommand(wheels.linear, wheels.angular);
    simulator.AdvanceTo(now + options.robot_period, &feed);
    const WorldState state = simulator.State();
    monitor.Observe(state, wheels);
    if (std::abs(state.linear_velocity) < 1e-3 && std::abs(state.angular_velocity) < 1e-3 && wheels.linear == 0.0 &&
        wheels.angular == 0.0) {
      break;
    }
  }

  result.replans = navigator->status().replans;
  monitor.Fill(&result);
  const Rigid2& final_pose = monitor.pose();
  result.time_s = end_time;
  if (options.clock_from_first_motion) {
    result.time_s = monitor.first_motion_time() < 0.0 ? 0.0 : end_time - monitor.first_motion_time();
  }
  result.goal_distance = (final_pose.translation() - spec.goal.translation()).norm();
  result.localization_error = ((map_from_world.inverse() * feed.Pose()).translation() - final_pose.translation()).norm();
  result.goal_yaw_error_deg = std::abs(NormalizeAngle(final_pose.theta - spec.goal.theta)) * 180.0 / M_PI;
  result.within_tolerance =
      result.goal_distance <= spec.xy_tolerance && result.goal_yaw_error_deg <= spec.yaw_tolerance_deg;
  result.success = result.outcome == TrialOutcome::kReached && result.within_tolerance &&
                   result.time_s <= spec.time_limit && result.child_collisions == 0 &&
                   result.furniture_collisions == 0 && result.zone_entries == 0;
  return result;
}

const char* ToString(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kReached: return "reached";
    case TrialOutcome::kCancelled: return "cancelled";
    case TrialOutcome::kBlocked: return "blocked";
    case TrialOutcome::kUnreachable: return "unreachable";
    case TrialOutcome::kStopped: return "stopped";
    case TrialOutcome::kTimeout: return "timeout";
  }
  return "?";
}

}  // namespace classmate::experiment
