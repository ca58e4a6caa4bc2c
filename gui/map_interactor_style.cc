#include "gui/map_interactor_style.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

namespace classmate::gui {

vtkStandardNewMacro(MapInteractorStyle)

void MapInteractorStyle::OnLeftButtonDown() {
  FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
  if (CurrentRenderer == nullptr) return;
  GrabFocus(EventCallbackCommand);
  StartPan();
}

void MapInteractorStyle::OnLeftButtonUp() {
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
