#include "gui/world_geometry.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolygon.h>
#include <vtkProperty.h>
#include <vtkTransform.h>
#include <vtkTriangleFilter.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

#include "engine/world/world.h"

namespace classmate::gui {

namespace {

using world::Solid;

vtkSmartPointer<vtkPolyData> Colored(vtkAlgorithm* source, vtkTransform* transform,
                                     world::Rgb colour) {
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputConnection(source->GetOutputPort());
  move->SetTransform(transform);
  move->Update();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(move->GetOutput());
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < poly->GetNumberOfCells(); ++i) {
    colours->InsertNextTuple3(colour.r, colour.g, colour.b);
  }
  poly->GetCellData()->SetScalars(colours);
  return poly;
}

vtkSmartPointer<vtkPolyData> BoxGeometry(const world::Box& b, world::Rgb colour) {
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(2.0 * b.half_size.x());
  cube->SetYLength(2.0 * b.half_size.y());
  cube->SetZLength(b.z_max - b.z_min);
  vtkNew<vtkTransform> t;
  t->Translate(b.center.x(), b.center.y(), 0.5 * (b.z_min + b.z_max));
  t->RotateZ(b.yaw * 180.0 / M_PI);
  return Colored(cube, t, colour);
}

vtkSmartPointer<vtkPolyData> CylinderGeometry(const world::Cylinder& c, world::Rgb colour) {
  vtkNew<vtkCylinderSource> cyl;  // axis along y, centred at the origin
  cyl->SetRadius(c.radius);
  cyl->SetHeight(c.z_max - c.z_min);
  cyl->SetResolution(24);
  vtkNew<vtkTransform> t;
  t->Translate(c.center.x(), c.center.y(), 0.5 * (c.z_min + c.z_max));
  t->RotateX(90.0);
  return Colored(cyl, t, colour);
}

}  // namespace

// Triangulated (vtkTriangleFilter's ear cutting): OpenGL fills a polygon as
// a fan from its first vertex, which covers the outside of a concave floor
// (corridor_rooms' corridor was floored between the rooms).
vtkSmartPointer<vtkPolyData> FloorGeometry(const world::World& w) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolygon> polygon;
  for (const auto& p : w.floor) {
    polygon->GetPointIds()->InsertNextId(points->InsertNextPoint(p.x(), p.y(), 0.0));
  }
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(polygon);
  vtkNew<vtkPolyData> outline;
  outline->SetPoints(points);
  outline->SetPolys(cells);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(outline);
  triangles->Update();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(triangles->GetOutput());
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");  // every appended piece must carry the same array
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < poly->GetNumberOfCells(); ++i) colours->InsertNextTuple3(214, 196, 160);  // wood
  poly->GetCellData()->SetScalars(colours);
  return poly;
}

namespace {

vtkSmartPointer<vtkActor> MakeActor(vtkAppendPolyData* append, double opacity) {
  append->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(append->GetOutputPort());
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

}  // namespace

vtkSmartPointer<vtkActor> RobotActor3D() {
  vtkNew<vtkAppendPolyData> parts;
  parts->AddInputData(CylinderGeometry({{0.0, 0.0}, 0.17, 0.05, 0.45}, {40, 150, 80}));
  parts->AddInputData(BoxGeometry({{0.15, 0.0}, 0.0, {0.06, 0.04}, 0.45, 0.52}, {250, 250, 250}));
  return MakeActor(parts, 1.0);
}


std::vector<vtkSmartPointer<vtkActor>> MakeWorldActors(const world::World& w) {
  vtkNew<vtkAppendPolyData> opaque;
  vtkNew<vtkAppendPolyData> glass;
  opaque->AddInputData(FloorGeometry(w));
  for (const Solid& s : w.solids) {
    const auto geometry = s.shape == Solid::Shape::kBox ? BoxGeometry(s.box, s.color)
                                                        : CylinderGeometry(s.cylinder, s.color);
    (s.material == world::Material::kGlass ? glass.Get() : opaque.Get())->AddInputData(geometry);
  }
  // Children at their first waypoint.
  vtkNew<vtkAppendPolyData> children;
  for (const auto& child : w.children) {
    world::Cylinder body{child.waypoints.front(), child.radius, 0.0, child.height};
    children->AddInputData(CylinderGeometry(body, child.color));
  }
  std::vector<vtkSmartPointer<vtkActor>> out;
  out.push_back(MakeActor(opaque, 1.0));
  if (glass->GetNumberOfInputConnections(0) > 0) out.push_back(MakeActor(glass, 0.35));
  if (children->GetNumberOfInputConnections(0) > 0) out.push_back(MakeActor(children, 1.0));
  return out;
}

}  // namespace classmate::gui
