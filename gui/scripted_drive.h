#pragma once
// Drives the robot by a script, through the normal command path (the link's
// client, 20 Hz velocity commands with a short expiry, so the robot's safety
// layer applies exactly as to the arrow keys). A step either holds a twist
// for some seconds, or steers to a point in the map frame by the SLAM pose
// the console shows (giving up after its seconds). Used by the GUI tests and
// the console benchmark.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace classmate::gui {

class ConsoleController;

struct DriveStep {
  double linear = 0.0;   ///< m/s, for a twist step
  double angular = 0.0;  ///< rad/s, for a twist step
  double seconds = 0.0;  ///< how long a twist lasts; the most a goal may take
  std::optional<Eigen::Vector2d> goal;  ///< drive to this map point instead
};

class ScriptedDrive : public QObject {
  Q_OBJECT
 public:
  ScriptedDrive(ConsoleController* controller, std::vector<DriveStep> steps, bool repeat,
                QObject* parent = nullptr);
  ~ScriptedDrive() override;  ///< stops the robot

  void Start();
  /// Sends one zero command and stops sending.
  void Stop();
  bool finished() const { return finished_; }
  std::uint64_t commandsSent() const { return commands_; }
  /// Goal steps given up on (out of time, or blocked, e.g. by a child).
  int goalsMissed() const { return goals_missed_; }

  /// A full turn in place, a metre forward, another turn and back (for tests).
  static std::vector<DriveStep> TurnThenForwardBack();
  /// A full turn, then a loop round the Sunflower classroom's tables back to
  /// the start (resources/worlds/classroom.yaml), for loop closures.
  static std::vector<DriveStep> ClassroomLoop();

 signals:
  void done();

 private:
  void Tick();
  void Send(double linear, double angular);
  enum class Steer { kDriving, kThere, kStuck };
  Steer SteerTo(const Eigen::Vector2d& goal);
  void NextStep();

  ConsoleController* controller_;
  std::vector<DriveStep> steps_;
  bool repeat_;
  std::size_t step_ = 0;
  QElapsedTimer step_clock_;
  QElapsedTimer progress_clock_;   // since the robot last came nearer the goal
  double best_distance_ = 0.0;     // nearest it came to the goal in this step
  QElapsedTimer backing_off_;      // valid while backing off after a stuck goal
  QTimer timer_;
  bool finished_ = false;
  std::uint64_t commands_ = 0;
  int goals_missed_ = 0;
};

}  // namespace classmate::gui
