#pragma once
// The 3D view: walls, furniture, posters, children and the robot as geometry.
// Mouse as in ParaView: left drag rotates, middle (or shift+left) pans, right
// drag and the wheel zoom, `r` resets.

#include <QWidget>
#include <memory>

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
  QVTKOpenGLNativeWidget* vtkWidget() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
