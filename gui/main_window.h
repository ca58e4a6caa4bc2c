#pragma once
// The console's main window: the 2D map beside the 3D scene, a world picker,
// and a banner that shows what went wrong instead of crashing.

#include <QMainWindow>
#include <QString>
#include <cstdint>
#include <memory>

#include "engine/common/rigid2.h"

class QComboBox;
class QLabel;

namespace classmate::world {
struct World;
}

namespace classmate::gui {

class MapView2D;
class SceneView3D;
class CameraView;
class RobotLink;
class LiveSession;
class Teleop;
class BuiltinRobot;
struct LiveStatus;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `worlds_dir` is where the world picker looks for *.yaml.
  explicit MainWindow(QString worlds_dir, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a world file and shows it. On failure the banner shows the error
  /// (file, line, field) and the previous world stays on screen.
  bool OpenWorld(const QString& path);
  /// The last load error, empty after a successful load.
  QString lastError() const { return last_error_; }
  /// Shows `message` in the banner and the status bar (also for errors the
  /// application catches at its boundary, gui/main.cc).
  void ShowError(const QString& message);

  /// Connects the views to a robot link (the window takes it) and starts it.
  /// The robot is drawn at map_from_odom * odom_from_base.
  void AttachRobot(std::unique_ptr<RobotLink> link, const Rigid2& map_from_odom);
  /// Runs the built-in simulated robot in the current world and drives it
  /// from this console; it restarts in each world opened afterwards.
  /// @return false (and the banner says why) when it cannot start.
  bool StartBuiltinRobot(std::uint64_t seed);
  /// Stops and drops the robot link (and the built-in robot), if any.
  void DetachRobot();
  RobotLink* robotLink() const { return link_.get(); }
  LiveSession* liveSession() const { return live_; }

  MapView2D* mapView() const { return map_view_; }
  CameraView* cameraView() const { return camera_view_; }
  SceneView3D* sceneView() const { return scene_view_; }
  const world::World* currentWorld() const { return world_.get(); }

 private:
  void BuildMenus();
  void SaveScreenshotInteractive();
  void BuildRobotToolbar();
  void ShowStatus(const LiveStatus& status);

  QString worlds_dir_;
  MapView2D* map_view_ = nullptr;
  SceneView3D* scene_view_ = nullptr;
  QLabel* banner_ = nullptr;
  QComboBox* world_picker_ = nullptr;
  QLabel* status_ = nullptr;
  CameraView* camera_view_ = nullptr;
  QLabel* link_label_ = nullptr;
  QLabel* robot_label_ = nullptr;
  std::unique_ptr<BuiltinRobot> builtin_;  // declared before link_: the link stops first
  std::uint64_t builtin_seed_ = 1;
  std::unique_ptr<RobotLink> link_;
  LiveSession* live_ = nullptr;
  Teleop* teleop_ = nullptr;
  std::unique_ptr<world::World> world_;
  QString last_error_;
};

}  // namespace classmate::gui
