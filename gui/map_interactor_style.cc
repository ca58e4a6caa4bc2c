#include "gui/map_interactor_style.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace classmate::gui {

vtkStandardNewMacro(MapInteractorStyle)

bool MapInteractorStyle::EventPoint(double* x, double* y) {
  FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
  if (CurrentRenderer == nullptr) return false;
  CurrentRenderer->SetDisplayPoint(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1], 0.0);
  CurrentRenderer->DisplayToWorld();
  const double* w = CurrentRenderer->GetWorldPoint();
  if (w[3] == 0.0) return false;
  *x = w[0] / w[3];
  *y = w[1] / w[3];
  return true;
}

void MapInteractorStyle::OnLeftButtonDown() {
  double x = 0.0, y = 0.0;
  if (on_tool_press && EventPoint(&x, &y)) {
    tool_down_ = true;
    on_tool_press(x, y);
    return;
  }
  FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
  if (CurrentRenderer == nullptr) return;
  GrabFocus(EventCallbackCommand);
  StartPan();
}

void MapInteractorStyle::OnMouseMove() {
  double x = 0.0, y = 0.0;
  if (tool_down_ && on_tool_drag && EventPoint(&x, &y)) {
    on_tool_drag(x, y);
    return;
  }
  vtkInteractorStyleImage::OnMouseMove();
}

void MapInteractorStyle::OnLeftButtonUp() {
  if (tool_down_) {
    tool_down_ = false;
    double x = 0.0, y = 0.0;
    if (on_tool_release && EventPoint(&x, &y)) on_tool_release(x, y);
    return;
  }
  if (State == VTKIS_PAN) EndPan();
  if (Interactor) ReleaseFocus();
}

void MapInteractorStyle::OnChar() {
  const char key = Interactor->GetKeyCode();
  if ((key == 'r' || key == 'R') && on_reset) {
    on_reset();
    return;
  }
  vtkInteractorStyleImage::OnChar();
}

}  // namespace classmate::gui
