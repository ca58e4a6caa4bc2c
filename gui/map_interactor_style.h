#pragma once
// The 2D map's mouse and keys: left or middle drag pans, right drag and the
// wheel zoom, `r` asks the view to reset (fit the map and follow it again).
// Internal to gui/ (VTK).

#include <functional>

#include <vtkInteractorStyleImage.h>

namespace classmate::gui {

class MapInteractorStyle : public vtkInteractorStyleImage {
 public:
  static MapInteractorStyle* New();
  vtkTypeMacro(MapInteractorStyle, vtkInteractorStyleImage)

  /// Called for `r` instead of VTK's own camera and window-level resets.
  std::function<void()> on_reset;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnChar() override;
};

}  // namespace classmate::gui
