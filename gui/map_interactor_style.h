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
  /// A tool (the goal tool) takes the left button instead of panning while
  /// these are set: press, drag and release at map-frame points.
  std::function<void(double x, double y)> on_tool_press, on_tool_drag, on_tool_release;

  void OnMouseMove() override;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnChar() override;

 private:
  /// The map-frame point under the mouse (z = 0 plane of the parallel view).
  bool EventPoint(double* x, double* y);
  bool tool_down_ = false;
};

}  // namespace classmate::gui
