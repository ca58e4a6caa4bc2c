#include "gui/scale_bar.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <cstdio>

namespace classmate::gui {

double RoundScaleLength(double metres) {
  if (!(metres > 0.0)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(metres)));
  for (const double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= metres) return step * decade;
  }
  return decade;
}

ScaleBar::ScaleBar(vtkRenderer* renderer)
    : renderer_(renderer),
      bar_(vtkSmartPointer<vtkPolyData>::New()),
      bar_actor_(vtkSmartPointer<vtkActor2D>::New()),
      label_(vtkSmartPointer<vtkTextActor>::New()),
      on_render_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(bar_);
  bar_actor_->SetMapper(mapper);
  bar_actor_->GetProperty()->SetColor(0.1, 0.1, 0.12);
  bar_actor_->GetProperty()->SetLineWidth(3.0);
  label_->GetTextProperty()->SetColor(0.1, 0.1, 0.12);
  label_->GetTextProperty()->SetFontSize(14);
  label_->GetTextProperty()->BoldOn();
  label_->GetTextProperty()->SetJustificationToCentered();
  renderer_->AddActor2D(bar_actor_);
  renderer_->AddActor2D(label_);
  on_render_->SetClientData(this);
  on_render_->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<ScaleBar*>(self)->Update(); });
  renderer_->AddObserver(vtkCommand::StartEvent, on_render_);
}

ScaleBar::~ScaleBar() {
  renderer_->RemoveObserver(on_render_);
  renderer_->RemoveActor2D(bar_actor_);
  renderer_->RemoveActor2D(label_);
}

void ScaleBar::Update() {
  const int* size = renderer_->GetSize();
  if (size[0] <= 0 || size[1] <= 0) return;
  // Parallel projection: the view's height spans 2 * parallel scale metres.
  const double metres_per_pixel = 2.0 * renderer_->GetActiveCamera()->GetParallelScale() / size[1];
  length_m_ = RoundScaleLength(0.2 * size[0] * metres_per_pixel);
  const double pixels = length_m_ / metres_per_pixel;
  const double x0 = 20.0, y0 = 20.0, tick = 6.0;

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(x0, y0 + tick, 0);
  points->InsertNextPoint(x0, y0, 0);
  points->InsertNextPoint(x0 + pixels, y0, 0);
  points->InsertNextPoint(x0 + pixels, y0 + tick, 0);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[4] = {0, 1, 2, 3};
  lines->InsertNextCell(4, ids);
  bar_->SetPoints(points);
  bar_->SetLines(lines);
  bar_->Modified();

  char text[32];
  if (length_m_ >= 1.0) {
    std::snprintf(text, sizeof text, "%g m", length_m_);
  } else {
    std::snprintf(text, sizeof text, "%g cm", length_m_ * 100.0);
  }
  label_->SetInput(text);
  label_->SetDisplayPosition(static_cast<int>(x0 + 0.5 * pixels), static_cast<int>(y0 + 8));
}

}  // namespace classmate::gui
