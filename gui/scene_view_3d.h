#pragma once
// The 3D view: walls, furniture, posters, children and the robot as geometry.
// Mouse as in ParaView: left drag rotates, middle (or shift+left) pans, right
// drag and the wheel zoom, `r` resets.

#include <QWidget>
#include <memory>

#include "engine/common/rigid2.h"

namespace classmate::world {
struct World;
}

class QVTKOpenGLNativeWidget;

namespace classmate::gui {

class SceneView3D : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView3D(QWidget* parent = nullptr);
  ~SceneView3D() override;

  void SetWorld(const world::World& world);
  void ResetView();
  /// Shows or hides the children at their start positions.
  void SetStartingChildrenVisible(bool visible);
  /// Moves the robot (live or replayed pose).
  void SetRobotPose(const Rigid2& map_from_base);
  QVTKOpenGLNativeWidget* vtkWidget() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
