#pragma once
// The console's main window: the 2D map beside the 3D scene, a world picker,
// and a banner that shows what went wrong instead of crashing.

#include <QMainWindow>
#include <QString>
#include <memory>

class QComboBox;
class QLabel;

namespace classmate::world {
struct World;
}

namespace classmate::gui {

class MapView2D;
class SceneView3D;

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

  MapView2D* mapView() const { return map_view_; }
  SceneView3D* sceneView() const { return scene_view_; }
  const world::World* currentWorld() const { return world_.get(); }

 private:
  void BuildMenus();
  void ShowError(const QString& message);
  void SaveScreenshotInteractive();

  QString worlds_dir_;
  MapView2D* map_view_ = nullptr;
  SceneView3D* scene_view_ = nullptr;
  QLabel* banner_ = nullptr;
  QComboBox* world_picker_ = nullptr;
  QLabel* status_ = nullptr;
  std::unique_ptr<world::World> world_;
  QString last_error_;
};

}  // namespace classmate::gui
