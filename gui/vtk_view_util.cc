#include "gui/vtk_view_util.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace classmate::gui {

QPointF WorldToWidget(vtkRenderer* renderer, const Eigen::Vector3d& p, double device_pixel_ratio) {
  renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  const int* size = renderer->GetRenderWindow()->GetSize();
  // Display coordinates have their origin at the bottom-left, in device pixels.
  return {display[0] / device_pixel_ratio, (size[1] - display[1]) / device_pixel_ratio};
}

}  // namespace classmate::gui
