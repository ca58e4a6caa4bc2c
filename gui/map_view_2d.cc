#include "gui/map_view_2d.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkInteractorStyleImage.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"
#include "gui/palette.h"
#include "gui/scale_bar.h"
#include "gui/vtk_view_util.h"

namespace classmate::gui {

namespace {

constexpr double kMapResolution = 0.02;  // metres per floor-plan pixel

// Map-viewer mouse: left or middle drag pans, right drag and wheel zoom.
class MapInteractorStyle : public vtkInteractorStyleImage {
 public:
  static MapInteractorStyle* New();
  vtkTypeMacro(MapInteractorStyle, vtkInteractorStyleImage)

  void OnLeftButtonDown() override {
    FindPokedRenderer(Interactor->GetEventPosition()[0], Interactor->GetEventPosition()[1]);
    if (CurrentRenderer == nullptr) return;
    GrabFocus(EventCallbackCommand);
    StartPan();
  }
  void OnLeftButtonUp() override {
    if (State == VTKIS_PAN) EndPan();
    if (Interactor) ReleaseFocus();
  }
};
vtkStandardNewMacro(MapInteractorStyle)

// A triangle marking the robot in base_link, 0.37 m long; the actor places it.
vtkSmartPointer<vtkPolyData> RobotMarker() {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.25, 0.0, 0.0);
  points->InsertNextPoint(-0.12, 0.13, 0.0);
  points->InsertNextPoint(-0.12, -0.13, 0.0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[3] = {0, 1, 2};
  cells->InsertNextCell(3, ids);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  return poly;
}

vtkSmartPointer<vtkActor> MakeMarker(vtkAlgorithm* source, Eigen::Vector3d rgb) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb.x(), rgb.y(), rgb.z());
  return actor;
}

}  // namespace

struct MapView2D::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkImageActor> image_actor;
  vtkNew<vtkImageData> image;
  std::unique_ptr<ScaleBar> scale;
  vtkNew<vtkActor> robot_actor;
  vtkNew<vtkPolyDataMapper> robot_mapper;
  vtkNew<vtkPolyData> scan_points;
  vtkNew<vtkActor> scan_actor;
  Eigen::AlignedBox2d bounds{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
  std::vector<vtkSmartPointer<vtkProp>> markers;  // places and children, rebuilt per world
  std::vector<vtkSmartPointer<vtkProp>> child_markers;  // subset of markers
  bool children_visible = true;
  bool user_navigated = false;  // once the user pans or zooms, resizing keeps their view
};

MapView2D::MapView2D(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->widget = new QVTKOpenGLNativeWidget(this);
  impl_->widget->setRenderWindow(impl_->window);
  layout->addWidget(impl_->widget);

  Impl& d = *impl_;
  d.renderer->SetBackground(palette::kUnknown.r / 255.0, palette::kUnknown.g / 255.0,
                            palette::kUnknown.b / 255.0);
  d.window->AddRenderer(d.renderer);
  d.image_actor->InterpolateOff();
  d.image_actor->GetMapper()->SetInputData(d.image);
  d.renderer->AddActor(d.image_actor);

  d.robot_mapper->SetInputData(RobotMarker());
  d.robot_actor->SetMapper(d.robot_mapper);
  d.robot_actor->GetProperty()->SetColor(0.10, 0.55, 0.25);
  d.robot_actor->VisibilityOff();
  d.renderer->AddActor(d.robot_actor);

  vtkNew<vtkPolyDataMapper> scan_mapper;
  scan_mapper->SetInputData(d.scan_points);
  d.scan_actor->SetMapper(scan_mapper);
  d.scan_actor->GetProperty()->SetColor(0.85, 0.1, 0.1);
  d.scan_actor->GetProperty()->SetPointSize(3.0);
  d.renderer->AddActor(d.scan_actor);

  d.scale = std::make_unique<ScaleBar>(d.renderer);

  vtkNew<MapInteractorStyle> style;
  d.window->GetInteractor()->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> on_interaction;
  on_interaction->SetClientData(impl_.get());
  on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->user_navigated = true;
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, on_interaction);
  d.renderer->GetActiveCamera()->ParallelProjectionOn();
}

MapView2D::~MapView2D() = default;

QVTKOpenGLNativeWidget* MapView2D::vtkWidget() const { return impl_->widget; }

void MapView2D::SetWorld(const world::World& world) {
  Impl& d = *impl_;
  const world::FloorPlan plan = world::RasterizeFloorPlan(world, kMapResolution);
  const std::vector<std::uint8_t> rgb = RenderFloorPlanRgb(world, plan);

  d.image->SetDimensions(plan.limits.width, plan.limits.height, 1);
  // vtkImageData places sample (i, j) at origin + spacing * (i, j): the cell centres.
  d.image->SetSpacing(plan.limits.resolution, plan.limits.resolution, 1.0);
  d.image->SetOrigin(plan.limits.origin.x() + 0.5 * plan.limits.resolution,
                     plan.limits.origin.y() + 0.5 * plan.limits.resolution, 0.0);
  d.image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(d.image->GetScalarPointer(), rgb.data(), rgb.size());
  d.image->Modified();

  for (auto& m : d.markers) d.renderer->RemoveViewProp(m);
  d.markers.clear();
  d.child_markers.clear();
  // Named places: a dot and the name.
  for (const auto& place : world.places) {
    vtkNew<vtkRegularPolygonSource> dot;
    dot->SetCenter(place.map_from_place.x, place.map_from_place.y, 0.02);
    dot->SetRadius(0.07);
    dot->SetNumberOfSides(16);
    d.markers.push_back(MakeMarker(dot, {0.35, 0.25, 0.65}));
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(place.name.c_str());
    label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    label->GetPositionCoordinate()->SetValue(place.map_from_place.x + 0.1,
                                             place.map_from_place.y + 0.05, 0.02);
    label->GetTextProperty()->SetColor(0.35, 0.25, 0.65);
    label->GetTextProperty()->SetFontSize(13);
    d.markers.push_back(label);
  }
  // Children where they start (the simulator moves them).
  for (const auto& child : world.children) {
    vtkNew<vtkRegularPolygonSource> disc;
    disc->SetCenter(child.waypoints.front().x(), child.waypoints.front().y(), 0.03);
    disc->SetRadius(child.radius);
    disc->SetNumberOfSides(24);
    d.markers.push_back(MakeMarker(disc, {palette::kChild.r / 255.0, palette::kChild.g / 255.0,
                                          palette::kChild.b / 255.0}));
    d.markers.back()->SetVisibility(d.children_visible);
    d.child_markers.push_back(d.markers.back());
  }
  for (auto& m : d.markers) d.renderer->AddViewProp(m);

  SetRobotPose(world.robot_start);
  SetScanPoints({});
  d.bounds = world.Bounds();
  ResetView();
}

void MapView2D::SetFloorPlanVisible(bool visible) {
  impl_->image_actor->SetVisibility(visible);
  impl_->window->Render();
  impl_->widget->update();
}

void MapView2D::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (!impl_->user_navigated) ResetView();
}

void MapView2D::ResetView() {
  Impl& d = *impl_;
  d.user_navigated = false;
  vtkCamera* camera = d.renderer->GetActiveCamera();
  const Eigen::Vector2d c = d.bounds.center();
  camera->SetFocalPoint(c.x(), c.y(), 0.0);
  camera->SetPosition(c.x(), c.y(), 50.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  d.renderer->ResetCameraClippingRange();
  // Parallel scale is half the visible height; keep the whole map with a margin
  // for the scale bar, whatever the widget's aspect ratio.
  const double aspect = std::max(1.0, static_cast<double>(width())) / std::max(1, height());
  const Eigen::Vector2d size = d.bounds.sizes();
  camera->SetParallelScale(0.5 * 1.15 * std::max(size.y(), size.x() / aspect) + 0.3);
  d.window->Render();
  d.widget->update();
}

void MapView2D::SetStartingChildrenVisible(bool visible) {
  impl_->children_visible = visible;
  for (auto& m : impl_->child_markers) m->SetVisibility(visible);
  impl_->widget->renderWindow()->Render();
}

void MapView2D::SetRobotPose(const Rigid2& map_from_base) {
  Impl& d = *impl_;
  d.robot_actor->SetPosition(map_from_base.x, map_from_base.y, 0.04);
  d.robot_actor->SetOrientation(0.0, 0.0, map_from_base.theta * 180.0 / M_PI);
  d.robot_actor->VisibilityOn();
  d.widget->renderWindow()->Render();
}

void MapView2D::SetScanPoints(const std::vector<Eigen::Vector2d>& map_points) {
  Impl& d = *impl_;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> vertices;
  for (const auto& p : map_points) {
    const vtkIdType id = points->InsertNextPoint(p.x(), p.y(), 0.03);
    vertices->InsertNextCell(1, &id);
  }
  d.scan_points->SetPoints(points);
  d.scan_points->SetVerts(vertices);
  d.scan_points->Modified();
  d.widget->renderWindow()->Render();
}

QPointF MapView2D::MapToWidget(const Eigen::Vector2d& p) const {
  return WorldToWidget(impl_->renderer, {p.x(), p.y(), 0.0}, impl_->widget->devicePixelRatioF());
}

}  // namespace classmate::gui
