#pragma once
// Helpers shared by the VTK views. Internal to gui/ (includes VTK headers).

#include <QPointF>
#include <Eigen/Core>

class vtkRenderer;

namespace classmate::gui {

/// Widget pixel (origin top-left, logical pixels) of a world point as the renderer draws it.
QPointF WorldToWidget(vtkRenderer* renderer, const Eigen::Vector3d& world_point,
                      double device_pixel_ratio);

}  // namespace classmate::gui
