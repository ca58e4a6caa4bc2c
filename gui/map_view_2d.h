#pragma once
// The top-down map: the floor plan as an occupancy image in the map frame,
// with a metric scale bar. Left or middle drag pans, the wheel or right drag
// zooms, `r` resets the view.

#include <QWidget>
#include <memory>

#include <Eigen/Core>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::world {
struct World;
}

class QVTKOpenGLNativeWidget;

namespace classmate::gui {

class MapView2D : public QWidget {
  Q_OBJECT
 public:
  explicit MapView2D(QWidget* parent = nullptr);
  ~MapView2D() override;

  /// Rasterizes the world's floor plan and frames it in the view.
  void SetWorld(const world::World& world);
  /// Shows or hides the occupancy image (tests use it to prove a blank view is caught).
  void SetFloorPlanVisible(bool visible);
  /// Fits the whole map into the view.
  void ResetView();
  /// Shows or hides the children at their start positions (hidden while a
  /// robot streams: its scans show where the children really are).
  void SetStartingChildrenVisible(bool visible);
  /// Moves the robot marker (live or replayed pose).
  void SetRobotPose(const Rigid2& map_from_base);
  /// Draws the latest laser scan's end points, in the map frame.
  void SetScanPoints(const std::vector<Eigen::Vector2d>& map_points);
  /// Position in this widget's pixels (origin top-left) of a point in the map frame.
  QPointF MapToWidget(const Eigen::Vector2d& map_point) const;
  /// The VTK widget that renders the view.
  QVTKOpenGLNativeWidget* vtkWidget() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
