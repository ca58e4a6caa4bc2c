#include "gui/scene_view_3d.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolygon.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

#include "engine/world/world.h"
#include "gui/palette.h"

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

vtkSmartPointer<vtkPolyData> FloorGeometry(const world::World& w) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkPolygon> polygon;
  for (const auto& p : w.floor) {
    polygon->GetPointIds()->InsertNextId(points->InsertNextPoint(p.x(), p.y(), 0.0));
  }
  vtkNew<vtkCellArray> cells;
  cells->InsertNextCell(polygon);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("colour");  // every appended piece must carry the same array
  colours->SetNumberOfComponents(3);
  colours->InsertNextTuple3(214, 196, 160);  // wooden floor
  poly->GetCellData()->SetScalars(colours);
  return poly;
}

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

// The robot in base_link: a 0.35 m body with a white nose showing its heading.
vtkSmartPointer<vtkActor> RobotActor() {
  vtkNew<vtkAppendPolyData> parts;
  parts->AddInputData(CylinderGeometry({{0.0, 0.0}, 0.17, 0.05, 0.45}, {40, 150, 80}));
  parts->AddInputData(BoxGeometry({{0.15, 0.0}, 0.0, {0.06, 0.04}, 0.45, 0.52}, {250, 250, 250}));
  return MakeActor(parts, 1.0);
}

}  // namespace

struct SceneView3D::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  std::vector<vtkSmartPointer<vtkActor>> actors;
  vtkSmartPointer<vtkActor> robot = RobotActor();
  vtkSmartPointer<vtkActor> children;  // also in actors
  bool children_visible = true;
  double extent = 10.0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
};

SceneView3D::SceneView3D(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->widget = new QVTKOpenGLNativeWidget(this);
  impl_->widget->setRenderWindow(impl_->window);
  layout->addWidget(impl_->widget);
  const Colour bg = palette::kBackground3d;
  impl_->renderer->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
  impl_->renderer->SetBackground2(0.55, 0.60, 0.68);
  impl_->renderer->GradientBackgroundOn();
  impl_->window->AddRenderer(impl_->renderer);
  impl_->renderer->AddActor(impl_->robot);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  impl_->window->GetInteractor()->SetInteractorStyle(style);
}

SceneView3D::~SceneView3D() = default;

QVTKOpenGLNativeWidget* SceneView3D::vtkWidget() const { return impl_->widget; }

void SceneView3D::SetWorld(const world::World& w) {
  Impl& d = *impl_;
  for (auto& a : d.actors) d.renderer->RemoveActor(a);
  d.actors.clear();

  vtkNew<vtkAppendPolyData> opaque;
  vtkNew<vtkAppendPolyData> glass;
  opaque->AddInputData(FloorGeometry(w));
  for (const Solid& s : w.solids) {
    const auto geometry = s.shape == Solid::Shape::kBox ? BoxGeometry(s.box, s.color)
                                                        : CylinderGeometry(s.cylinder, s.color);
    (s.material == world::Material::kGlass ? glass.Get() : opaque.Get())->AddInputData(geometry);
  }
  // Children at their first waypoint, shown while no robot streams.
  vtkNew<vtkAppendPolyData> children;
  for (const auto& child : w.children) {
    world::Cylinder body{child.waypoints.front(), child.radius, 0.0, child.height};
    children->AddInputData(CylinderGeometry(body, child.color));
  }
  d.actors.push_back(MakeActor(opaque, 1.0));
  if (glass->GetNumberOfInputConnections(0) > 0) d.actors.push_back(MakeActor(glass, 0.35));
  d.children = nullptr;
  if (children->GetNumberOfInputConnections(0) > 0) {
    d.children = MakeActor(children, 1.0);
    d.children->SetVisibility(d.children_visible);
    d.actors.push_back(d.children);
  }
  for (auto& a : d.actors) d.renderer->AddActor(a);
  SetRobotPose(w.robot_start);

  const Eigen::AlignedBox2d b = w.Bounds();
  d.centre = b.center();
  d.extent = b.sizes().maxCoeff();
  ResetView();
}

void SceneView3D::SetStartingChildrenVisible(bool visible) {
  impl_->children_visible = visible;
  if (impl_->children) impl_->children->SetVisibility(visible);
  impl_->widget->renderWindow()->Render();
}

void SceneView3D::SetRobotPose(const Rigid2& map_from_base) {
  impl_->robot->SetPosition(map_from_base.x, map_from_base.y, 0.0);
  impl_->robot->SetOrientation(0.0, 0.0, map_from_base.theta * 180.0 / M_PI);
  impl_->widget->renderWindow()->Render();
}

void SceneView3D::ResetView() {
  Impl& d = *impl_;
  vtkCamera* camera = d.renderer->GetActiveCamera();
  camera->SetFocalPoint(d.centre.x(), d.centre.y(), 0.3);
  // From the south-west, looking down at about 45 degrees; then fit everything.
  camera->SetPosition(d.centre.x() - 0.45 * d.extent, d.centre.y() - 0.8 * d.extent,
                      0.95 * d.extent);
  camera->SetViewUp(0.0, 0.0, 1.0);
  d.renderer->ResetCamera();
  camera->Zoom(1.1);
  d.renderer->ResetCameraClippingRange();
  d.window->Render();
  d.widget->update();
}

}  // namespace classmate::gui
