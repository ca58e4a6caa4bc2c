#include "gui/vtk_view_util.h"

#include <algorithm>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <QFileInfo>
#include <QString>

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

void SetVertices(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& points, double z) {
  vtkNew<vtkPoints> xyz;
  xyz->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(points.size()), static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    xyz->SetPoint(id, points[i].x(), points[i].y(), z);
    vertices->InsertNextCell(1, &id);
  }
  poly->Initialize();
  poly->SetPoints(xyz);
  poly->SetVerts(vertices);
  poly->Modified();
}

void SetPolyline(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& points, double z) {
  vtkNew<vtkPoints> xyz;
  xyz->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  vtkNew<vtkCellArray> lines;
  if (points.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    xyz->SetPoint(id, points[i].x(), points[i].y(), z);
    if (points.size() >= 2) lines->InsertCellPoint(id);
  }
  poly->Initialize();
  poly->SetPoints(xyz);
  poly->SetLines(lines);
  poly->Modified();
}

void UseFontFor(vtkTextProperty* property, const QString& text) {
  static const QString kCjkFont = QStringLiteral("/usr/share/fonts/truetype/wqy/wqy-microhei.ttc");
  static const bool have_cjk = QFileInfo::exists(kCjkFont);
  const bool latin = std::all_of(text.begin(), text.end(), [](QChar c) { return c.unicode() < 0x0250; });
  if (!latin && have_cjk) {
    property->SetFontFamily(VTK_FONT_FILE);
    property->SetFontFile(kCjkFont.toUtf8().constData());
  } else {
    property->SetFontFamilyToArial();
  }
}

void SetColour(vtkProperty* property, Colour c) {
  property->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

}  // namespace classmate::gui
