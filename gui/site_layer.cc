#include "gui/site_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTriangleFilter.h>

#include "engine/nav/map_sidecar.h"
#include "gui/palette.h"
#include "gui/vtk_view_util.h"

namespace classmate::gui {

namespace {

using Rings = std::vector<std::vector<Eigen::Vector2d>>;

// One polygon cell (filled) or one polyline cell (edges) per ring.
void SetRings(vtkPolyData* poly, const Rings& rings, double z, bool fill, bool closed) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& ring : rings) {
    if (ring.size() < 2) continue;
    std::vector<vtkIdType> ids;
    for (const Eigen::Vector2d& p : ring) ids.push_back(points->InsertNextPoint(p.x(), p.y(), z));
    if (closed && !fill) ids.push_back(ids.front());
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  poly->Initialize();
  poly->SetPoints(points);
  if (fill) {
    poly->SetPolys(cells);
  } else {
    poly->SetLines(cells);
  }
  poly->Modified();
}

}  // namespace

SiteLayer::SiteLayer(vtkRenderer* renderer, double z) : renderer_(renderer), z_(z) {
  const auto make = [&](vtkSmartPointer<vtkPolyData>* poly, Colour colour, double opacity, double width,
                        bool triangulate) {
    *poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPolyDataMapper> mapper;
    if (triangulate) {  // concave zones: OpenGL fills only convex polygons
      vtkNew<vtkTriangleFilter> triangles;
      triangles->SetInputData(*poly);
      mapper->SetInputConnection(triangles->GetOutputPort());
    } else {
      mapper->SetInputData(*poly);
    }
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    SetColour(actor->GetProperty(), colour);
    actor->GetProperty()->SetOpacity(opacity);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetPointSize(width);
    renderer_->AddActor(actor);
    actors_.push_back(actor);
    return actor;
  };
  make(&no_go_fill_, palette::kNoGo, 0.30, 1.0, true);
  make(&slow_fill_, palette::kSlowZone, 0.30, 1.0, true);
  make(&no_go_edges_, palette::kNoGo, 1.0, 2.0, false);
  make(&slow_edges_, palette::kSlowZone, 1.0, 2.0, false);
  make(&walls_, palette::kNoGo, 1.0, 5.0, false);
  make(&places_, palette::kPlace, 1.0, 11.0, false);
  handles_actor_ = make(&handles_, palette::kDraft, 1.0, 7.0, false);
  handles_actor_->VisibilityOff();
  make(&draft_, palette::kDraft, 1.0, 2.0, false)->GetProperty()->SetLineStipplePattern(0xf0f0);
}

SiteLayer::~SiteLayer() {
  for (auto& a : actors_) renderer_->RemoveActor(a);
  for (auto& l : labels_) renderer_->RemoveViewProp(l);
}

void SiteLayer::Show(const nav::MapSidecar& site) {
  Rings no_go, slow, walls;
  std::vector<Eigen::Vector2d> corners, places;
  for (const auto& zone : site.zones.no_go) no_go.push_back(zone.polygon);
  for (const auto& zone : site.zones.speed) slow.push_back(zone.polygon);
  for (const auto& wall : site.zones.walls) walls.push_back(wall.points);
  for (const Rings* rings : {&no_go, &slow, &walls}) {
    for (const auto& ring : *rings) corners.insert(corners.end(), ring.begin(), ring.end());
  }
  SetRings(no_go_fill_, no_go, z_, true, true);
  SetRings(slow_fill_, slow, z_, true, true);
  SetRings(no_go_edges_, no_go, z_ + 0.001, false, true);
  SetRings(slow_edges_, slow, z_ + 0.001, false, true);
  SetRings(walls_, walls, z_ + 0.002, false, false);
  SetVertices(handles_, corners, z_ + 0.003);

  for (auto& l : labels_) renderer_->RemoveViewProp(l);
  labels_.clear();
  const auto label = [&](const Eigen::Vector2d& at, const std::string& text, Colour colour) {
    auto actor = vtkSmartPointer<vtkTextActor>::New();
    actor->SetInput(text.c_str());
    actor->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    actor->GetPositionCoordinate()->SetValue(at.x() + 0.1, at.y() + 0.05, z_ + 0.004);
    actor->GetTextProperty()->SetColor(colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
    actor->GetTextProperty()->SetFontSize(14);
    actor->GetTextProperty()->BoldOn();
    renderer_->AddViewProp(actor);
    labels_.push_back(actor);
  };
  for (const auto& place : site.places) {
    places.push_back(place.pose.translation());
    label(place.pose.translation(), place.name, palette::kPlace);
  }
  for (const auto& zone : site.zones.no_go) {
    if (!zone.polygon.empty()) label(zone.polygon.front(), zone.name, palette::kNoGo);
  }
  for (const auto& zone : site.zones.speed) {
    if (!zone.polygon.empty()) label(zone.polygon.front(), zone.name, palette::kSlowZone);
  }
  SetVertices(places_, places, z_ + 0.004);
}

void SiteLayer::ShowDraft(const std::vector<Eigen::Vector2d>& points, bool polygon) {
  SetRings(draft_, points.empty() ? Rings{} : Rings{points}, z_ + 0.005, false, polygon && points.size() >= 3);
}

void SiteLayer::SetHandlesVisible(bool visible) { handles_actor_->SetVisibility(visible); }

}  // namespace classmate::gui
