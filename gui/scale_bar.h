#pragma once
// A metric scale bar for a top-down, parallel-projection VTK view: a bar of a
// round length (1, 2 or 5 times a power of ten) with its label, kept at about
// a fifth of the view's width as the user zooms. Internal to gui/.

#include <vtkSmartPointer.h>

class vtkRenderer;
class vtkActor2D;
class vtkTextActor;
class vtkPolyData;
class vtkCallbackCommand;

namespace classmate::gui {

class ScaleBar {
 public:
  explicit ScaleBar(vtkRenderer* renderer);
  ~ScaleBar();
  ScaleBar(const ScaleBar&) = delete;
  ScaleBar& operator=(const ScaleBar&) = delete;

  /// Metres the bar currently stands for.
  double length_m() const { return length_m_; }

  /// Recomputes the bar from the renderer's camera (called before each render).
  void Update();

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkPolyData> bar_;
  vtkSmartPointer<vtkActor2D> bar_actor_;
  vtkSmartPointer<vtkTextActor> label_;
  vtkSmartPointer<vtkCallbackCommand> on_render_;
  double length_m_ = 1.0;
};

/// Largest 1/2/5 x 10^k not above `metres`.
double RoundScaleLength(double metres);

}  // namespace classmate::gui
