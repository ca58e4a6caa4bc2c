#pragma once
// The console's main window: the 2D map beside the 3D scene, the camera, the
// menus and toolbars, the status line, and a banner that shows what went
// wrong instead of crashing. It draws what the controller hands it; the
// session itself (world, robot, link, SLAM engine) is the controller's.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QString>
#include <memory>

class QAction;
class QComboBox;
class QLabel;
class QPushButton;

namespace classmate::perception {
struct PerceptionSnapshot;
}

namespace classmate::gui {

class ConnectDialog;
class ConsoleController;
class MapMenu;
class MapView2D;
class ModeToolbar;
class NavigationToolbar;
class SafetyBanner;
class SitePanel;
class SiteToolbar;
class SceneView3D;
class CameraView;
class RobotToolbar;
class Teleop;

/// The two faces: the teacher's (the map, places, big buttons, plain words)
/// and the engineer's (every view: 3D, camera, SLAM statistics).
enum class ConsoleLayout { kTeacher, kEngineer };

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `worlds_dir` is where the world picker looks for *.yaml. The controller
  /// must outlive the window.
  MainWindow(ConsoleController* controller, QString worlds_dir, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Shows `message` in the banner and the status bar (also for errors the
  /// application catches at its boundary, gui/main.cc).
  void ShowError(const QString& message);
  /// Switches the layout (View > Layout, Ctrl+1 / Ctrl+2) and keeps it in
  /// the settings with the window's arrangement for that layout (unless
  /// `remember` is false: a scripted run must not change the user's choice).
  void SetLayout(ConsoleLayout layout, bool remember = true);
  ConsoleLayout layout() const { return layout_; }
  /// The layout kept in the settings (the teacher's at first).
  static ConsoleLayout SavedLayout();

  /// File > Connect to robot… (Ctrl+K): asks, then connects (Connect).
  void ConnectInteractive();
  /// Acts on an accepted connect dialog: the session stops (asking about
  /// unsaved changes first) and the chosen robot's starts.
  void Connect(const ConnectDialog& dialog);

  /// If the controller's autosave holds places and zones a previous run did
  /// not save, asks (without blocking) whether to recover them; a damaged
  /// recovery file is set aside and the banner says where. Arms the autosave.
  void OfferRecovery();
  /// The banner's message, empty when it is hidden.
  QString bannerText() const;
  /// Switches the ground-truth overlay (View menu) in both views.
  void SetGroundTruthVisible(bool visible);
  /// The status line's SLAM part (mode, map, tracking, closures, nodes, rate, latency).
  QString slamStatusText() const;
  /// The status line's map file part (saving, saved where, unsaved changes).
  QString mapStatusText() const;

  ConsoleController* controller() const { return controller_; }
  MapView2D* mapView() const { return map_view_; }
  SceneView3D* sceneView() const { return scene_view_; }
  /// Null until the first robot session.
  CameraView* cameraView() const { return camera_view_; }
  QAction* groundTruthAction() const { return ground_truth_action_; }
  MapMenu* mapMenu() const { return map_menu_; }
  ModeToolbar* modeToolbar() const { return mode_toolbar_; }
  NavigationToolbar* navigationToolbar() const { return navigation_toolbar_; }
  SiteToolbar* siteToolbar() const { return site_toolbar_; }
  /// The e-stop button, at the top right of every layout.
  QPushButton* stopButton() const { return stop_button_; }
  /// The e-stop, protective stop, low battery and link loss strip.
  SafetyBanner* safetyBanner() const { return safety_banner_; }
  SitePanel* sitePanel() const { return site_panel_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  /// A new language: the widgets are built again in it (Rebuild).
  void changeEvent(QEvent* event) override;

 private:
  void BuildUi();
  void Rebuild();
  void BuildSiteTools();
  void BuildMenus();
  void BuildWorldToolbar();
  void ConnectController();
  void OnWorldChanged();
  void OnSessionStarted(const QString& endpoint);
  void OnRuntimeStarted();
  void ShowPerception(const perception::PerceptionSnapshot& perception);
  /// Opens a world; the built-in robot restarts in it, so unsaved changes may be lost: asks.
  void OpenWorldAsking(const QString& path);
  void SelectWorldInPicker();
  /// Shows and hides what the layout has (also for docks made later).
  void ApplyLayout();
  void SaveScreenshotInteractive();

  ConsoleController* controller_;
  QString worlds_dir_;
  MapView2D* map_view_ = nullptr;
  SceneView3D* scene_view_ = nullptr;
  CameraView* camera_view_ = nullptr;
  QElapsedTimer perception_shown_;  // since the last perception result was drawn
  static constexpr qint64 kStaleDetectionsMs = 1500;
  RobotToolbar* robot_toolbar_ = nullptr;
  MapMenu* map_menu_ = nullptr;
  ModeToolbar* mode_toolbar_ = nullptr;
  NavigationToolbar* navigation_toolbar_ = nullptr;
  SiteToolbar* site_toolbar_ = nullptr;
  SitePanel* site_panel_ = nullptr;
  Teleop* teleop_ = nullptr;
  QLabel* banner_ = nullptr;
  SafetyBanner* safety_banner_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QComboBox* world_picker_ = nullptr;
  QLabel* world_label_ = nullptr;
  QLabel* slam_label_ = nullptr;
  QLabel* map_label_ = nullptr;
  QAction* ground_truth_action_ = nullptr;
  QAction* teacher_action_ = nullptr;
  QAction* engineer_action_ = nullptr;
  ConsoleLayout layout_ = ConsoleLayout::kEngineer;
  bool remember_layout_ = false;  // only once the user (or main) chose one to keep
};

}  // namespace classmate::gui
