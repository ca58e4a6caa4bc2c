#include "gui/scripted_drive.h"

#include <algorithm>
#include <cmath>

#include "engine/common/rigid2.h"
#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"

namespace classmate::gui {

namespace {
constexpr int kPeriodMs = 50;           // 20 Hz, as the teleop sends
constexpr std::uint32_t kTtlMs = 150;   // the robot stops if the console goes quiet
constexpr double kMaxLinear = 0.3, kMaxAngular = 0.8;
constexpr double kReached = 0.15;       // metres
constexpr double kProgress = 0.05;      // metres nearer the goal ...
constexpr qint64 kStuckMs = 4000;       // ... within this long, or the goal is given up
constexpr qint64 kBackOffMs = 2000;     // then back off, turning, this long
}  // namespace

ScriptedDrive::ScriptedDrive(ConsoleController* controller, std::vector<DriveStep> steps, bool repeat,
                             QObject* parent)
    : QObject(parent), controller_(controller), steps_(std::move(steps)), repeat_(repeat) {
  connect(&timer_, &QTimer::timeout, this, &ScriptedDrive::Tick);
}

ScriptedDrive::~ScriptedDrive() { Stop(); }

std::vector<DriveStep> ScriptedDrive::TurnThenForwardBack() {
  const double turn = 2.0 * M_PI / kMaxAngular + 0.5;  // a full turn (the start and stop ramps take 0.5 s)
  return {{0.0, kMaxAngular, turn, {}},
          {0.25, 0.0, 4.0, {}},
          {0.0, kMaxAngular, turn, {}},
          {-0.25, 0.0, 4.0, {}},
          {0.0, 0.0, 0.5, {}}};
}

std::vector<DriveStep> ScriptedDrive::ClassroomLoop() {
  // From the start (1, 1): north beside the window, east below the
  // round-corner table, south between the craft and snack tables, west back
  // below the chairs. Each leg may take 30 s (children cross it).
  auto to = [](double x, double y) { return DriveStep{0.0, 0.0, 30.0, Eigen::Vector2d(x, y)}; };
  return {{0.0, kMaxAngular, 2.0 * M_PI / kMaxAngular + 0.5, {}},
          to(1.0, 4.6), to(4.15, 4.6), to(4.15, 1.15), to(1.2, 1.0)};
}

void ScriptedDrive::Start() {
  step_ = 0;
  finished_ = steps_.empty();
  backing_off_.invalidate();
  step_clock_.start();
  progress_clock_.start();
  best_distance_ = 1e9;
  if (!finished_) timer_.start(kPeriodMs);
}

void ScriptedDrive::Stop() {
  if (!timer_.isActive()) return;
  timer_.stop();
  Send(0.0, 0.0);
}

void ScriptedDrive::Send(double linear, double angular) {
  if (RobotLink* link = controller_->link()) {
    link->client().SendVelocity(linear, angular, kTtlMs);
    ++commands_;
  }
}

ScriptedDrive::Steer ScriptedDrive::SteerTo(const Eigen::Vector2d& goal) {
  const auto snapshot = controller_->latestSnapshot();
  if (!snapshot) {
    Send(0.0, 0.0);
    return Steer::kDriving;
  }
  const Rigid2& pose = snapshot->map_from_base;
  const Eigen::Vector2d to_goal = goal - pose.translation();
  const double distance = to_goal.norm();
  if (distance < kReached) return Steer::kThere;
  const double heading = NormalizeAngle(std::atan2(to_goal.y(), to_goal.x()) - pose.theta);
  if (distance < best_distance_ - kProgress || std::abs(heading) > 0.35) {
    // Nearer, or still turning towards it: progress.
    best_distance_ = std::min(best_distance_, distance);
    progress_clock_.start();
  } else if (progress_clock_.elapsed() > kStuckMs) {
    return Steer::kStuck;
  }
  const double angular = std::clamp(1.5 * heading, -kMaxAngular, kMaxAngular);
  // Turn on the spot while far off the heading, then drive and correct.
  const double linear = std::abs(heading) > 0.35 ? 0.0 : std::min(kMaxLinear, 0.8 * distance);
  Send(linear, angular);
  return Steer::kDriving;
}

void ScriptedDrive::Tick() {
  if (backing_off_.isValid()) {
    if (backing_off_.elapsed() < kBackOffMs) return Send(-0.15, 0.6);
    backing_off_.invalidate();
    NextStep();
    if (finished_) return;
  }
  const DriveStep& s = steps_[step_];
  const bool out_of_time = step_clock_.elapsed() >= static_cast<qint64>(s.seconds * 1000.0);
  if (s.goal) {
    const Steer steer = SteerTo(*s.goal);
    if (steer == Steer::kThere) return NextStep();
    if (steer == Steer::kStuck) {
      ++goals_missed_;
      backing_off_.start();
    } else if (out_of_time) {
      ++goals_missed_;
      NextStep();
    }
    return;
  }
  if (!out_of_time) return Send(s.linear, s.angular);
  NextStep();
}

void ScriptedDrive::NextStep() {
  step_clock_.start();
  progress_clock_.start();
  best_distance_ = 1e9;
  if (++step_ < steps_.size()) return;
  step_ = 0;
  if (repeat_) return;
  finished_ = true;
  Stop();
  emit done();
}

}  // namespace classmate::gui
