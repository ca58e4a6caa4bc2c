#include "gui/map_view_2d.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

#include "engine/nav/map_sidecar.h"
#include "engine/nav/navigator.h"
#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "gui/edited_map.h"
#include "gui/detection_layer.h"
#include "gui/ground_truth_layer.h"
#include "gui/map_interactor_style.h"
#include "gui/occupancy_layer.h"
#include "gui/palette.h"
#include "gui/scale_bar.h"
#include "gui/site_layer.h"
#include "gui/site_tool.h"
#include "gui/vtk_view_util.h"

namespace classmate::gui {

namespace {

// Heights of the layers (the camera looks down the z axis).
constexpr double kMapZ = 0.0, kOverlayZ = 0.01, kSiteZ = 0.02, kTrajectoryZ = 0.03, kPathZ = 0.035, kCameraZ = 0.038,
                 kScanZ = 0.04, kDetectionZ = 0.045, kRobotZ = 0.05;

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

vtkSmartPointer<vtkActor> PolyActor(vtkPolyData* poly, Colour colour) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  SetColour(actor->GetProperty(), colour);
  return actor;
}

}  // namespace

struct MapView2D::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  std::unique_ptr<OccupancyLayer> map;
  std::unique_ptr<GroundTruthLayer> overlay;
  std::unique_ptr<ScaleBar> scale;
  std::unique_ptr<SiteLayer> site;
  std::unique_ptr<DetectionLayer> detections;
  EditedMap edited;                               // the SLAM map with the teacher's edits
  std::shared_ptr<const OccupancyGrid> last_map;  // the snapshot's, before the edits
  std::uint64_t last_map_version = 0;
  SiteTool* site_tool = nullptr;
  vtkNew<vtkPolyData> trajectory, scan, path, camera;
  vtkSmartPointer<vtkActor> trajectory_actor, scan_actor, robot_actor, path_actor, goal_actor, camera_actor;
  MapInteractorStyle* style = nullptr;  // owned by the interactor
  bool goal_tool = false;
  Eigen::Vector2d goal_press = Eigen::Vector2d::Zero();  // where the goal tool went down
  double goal_heading = 0.0;
  std::vector<Eigen::Vector2d> camera_cells;  // the camera obstacles drawn
  bool layer_visible[6] = {true, true, true, true, true, true};  // by MapLayer
  Eigen::AlignedBox2d world_bounds;                  // empty without a world
  bool has_robot = false;
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  const void* trajectory_of = nullptr;  // the GlobalState the trajectory was built from
  std::size_t trajectory_recent = 0;
  bool user_navigated = false;  // once the user pans or zooms, the view stays
  std::uint64_t redraws = 0;
};

MapView2D::MapView2D(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  impl_->widget = new QVTKOpenGLNativeWidget(this);
  impl_->widget->setRenderWindow(impl_->window);
  layout->addWidget(impl_->widget);

  Impl& d = *impl_;
  const Colour bg = palette::kUnknown;
  d.renderer->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
  // No multisampling: VTK's default (8 samples) doubles every frame's cost
  // on a software renderer (Mesa llvmpipe: measured, docs/benchmarks.md).
  d.window->SetMultiSamples(0);
  d.window->AddRenderer(d.renderer);
  d.map = std::make_unique<OccupancyLayer>(d.renderer, kMapZ);
  d.overlay = std::make_unique<GroundTruthLayer>(d.renderer, kOverlayZ);
  d.site = std::make_unique<SiteLayer>(d.renderer, kSiteZ);
  d.detections = std::make_unique<DetectionLayer>(d.renderer, DetectionLayer::Style::kTopDown, kDetectionZ);

  d.trajectory_actor = PolyActor(d.trajectory, palette::kTrajectory);
  d.trajectory_actor->GetProperty()->SetLineWidth(2.0);
  d.trajectory_actor->SetPosition(0.0, 0.0, kTrajectoryZ);
  d.scan_actor = PolyActor(d.scan, palette::kScan);
  d.scan_actor->GetProperty()->SetPointSize(3.0);
  d.camera_actor = PolyActor(d.camera, palette::kCameraObstacle);
  d.camera_actor->GetProperty()->SetPointSize(4.0);
  d.robot_actor = PolyActor(RobotMarker(), palette::kRobot);
  d.robot_actor->VisibilityOff();
  d.path_actor = PolyActor(d.path, palette::kPath);
  d.path_actor->GetProperty()->SetLineWidth(3.0);
  d.path_actor->SetPosition(0.0, 0.0, kPathZ);
  d.goal_actor = PolyActor(RobotMarker(), palette::kPath);
  d.goal_actor->VisibilityOff();
  for (auto* a : {d.trajectory_actor.Get(), d.path_actor.Get(), d.goal_actor.Get(), d.camera_actor.Get(),
                  d.scan_actor.Get(), d.robot_actor.Get()}) {
    d.renderer->AddActor(a);
  }
  d.scale = std::make_unique<ScaleBar>(d.renderer);

  vtkNew<MapInteractorStyle> style;
  style->on_reset = [this] { ResetView(); };
  d.style = style.Get();
  d.window->GetInteractor()->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> on_interaction;
  on_interaction->SetClientData(impl_.get());
  on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->user_navigated = true;
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, on_interaction);
  d.renderer->GetActiveCamera()->ParallelProjectionOn();
  Fit();
}

MapView2D::~MapView2D() = default;

QVTKOpenGLNativeWidget* MapView2D::vtkWidget() const { return impl_->widget; }
std::uint64_t MapView2D::redraws() const { return impl_->redraws; }
std::uint64_t MapView2D::mapUploads() const { return impl_->map->uploads(); }
bool MapView2D::userNavigated() const { return impl_->user_navigated; }
bool MapView2D::groundTruthVisible() const { return impl_->overlay->visible(); }

void MapView2D::ShowSnapshot(const slam::SlamSnapshot& s) {
  Impl& d = *impl_;
  if (s.map) {
    d.last_map = s.map;
    d.last_map_version = s.map_version;
  }
  if (d.map->Show(d.edited.Apply(s.map), s.map_version)) d.overlay->SetTranslucent(true);

  d.robot = s.map_from_base.translation();
  d.has_robot = true;
  d.robot_actor->SetPosition(s.map_from_base.x, s.map_from_base.y, kRobotZ);
  d.robot_actor->SetOrientation(0.0, 0.0, s.map_from_base.theta * 180.0 / M_PI);
  d.robot_actor->SetVisibility(d.layer_visible[static_cast<int>(MapLayer::kRobot)]);

  // The trajectory changes when global SLAM publishes or a node is added.
  if (s.global.get() != d.trajectory_of || s.recent_nodes.size() != d.trajectory_recent) {
    std::vector<Eigen::Vector2d> path;
    if (s.global) {
      path.reserve(s.global->nodes.size() + s.recent_nodes.size());
      for (const auto& n : s.global->nodes) path.push_back(n.map_from_base.translation());
    }
    for (const auto& n : s.recent_nodes) path.push_back(n.map_from_base.translation());
    SetPolyline(d.trajectory, path, 0.0);
    d.trajectory_of = s.global.get();
    d.trajectory_recent = s.recent_nodes.size();
  }
  SetVertices(d.scan, s.scan_in_map, kScanZ);
  if (!d.user_navigated) Fit();
  Render();
  ++d.redraws;
}

void MapView2D::ClearSnapshot() {
  Impl& d = *impl_;
  d.map->Clear();
  d.last_map.reset();
  d.overlay->SetTranslucent(false);
  d.has_robot = false;
  d.robot_actor->VisibilityOff();
  SetPolyline(d.trajectory, {}, 0.0);
  SetPolyline(d.path, {}, 0.0);
  d.camera_cells.clear();
  SetVertices(d.camera, {}, kCameraZ);
  d.detections->Clear();
  d.goal_actor->VisibilityOff();
  SetVertices(d.scan, {}, kScanZ);
  d.trajectory_of = nullptr;
  d.trajectory_recent = 0;
  if (!d.user_navigated) Fit();
  Render();
}

void MapView2D::ShowMission(const nav::MissionStatus& status, const Eigen::Vector3d& goal) {
  Impl& d = *impl_;
  const bool show = status.active();
  SetPolyline(d.path, show ? status.path : std::vector<Eigen::Vector2d>{}, 0.0);
  d.goal_actor->SetVisibility(show);
  if (show) {
    d.goal_actor->SetPosition(goal.x(), goal.y(), kPathZ);
    d.goal_actor->SetOrientation(0.0, 0.0, goal.z() * 180.0 / M_PI);
  }
  Render();
}

void MapView2D::SetGoalTool(bool on) {
  Impl& d = *impl_;
  if (on && d.site_tool) SetSiteTool(nullptr);
  const bool was = d.goal_tool;
  d.goal_tool = on;
  if (!on) {
    if (!d.site_tool) d.style->on_tool_press = d.style->on_tool_drag = d.style->on_tool_release = nullptr;
    if (was) emit goalToolChanged(false);
    return;
  }
  if (!was) emit goalToolChanged(true);
  d.style->on_tool_press = [this](double x, double y) {
    Impl& i = *impl_;
    i.goal_press = {x, y};
    // Heading at first: facing away from the robot, as one walks to a place.
    i.goal_heading = i.has_robot ? std::atan2(y - i.robot.y(), x - i.robot.x()) : 0.0;
    i.goal_actor->SetPosition(x, y, kPathZ);
    i.goal_actor->SetOrientation(0.0, 0.0, i.goal_heading * 180.0 / M_PI);
    i.goal_actor->VisibilityOn();
    Render();
  };
  d.style->on_tool_drag = [this](double x, double y) {
    Impl& i = *impl_;
    const Eigen::Vector2d drag = Eigen::Vector2d(x, y) - i.goal_press;
    if (drag.norm() < 0.1) return;  // a click, not a drag
    i.goal_heading = std::atan2(drag.y(), drag.x());
    i.goal_actor->SetOrientation(0.0, 0.0, i.goal_heading * 180.0 / M_PI);
    Render();
  };
  d.style->on_tool_release = [this](double x, double y) {
    Impl& i = *impl_;
    const Eigen::Vector2d drag = Eigen::Vector2d(x, y) - i.goal_press;
    if (drag.norm() >= 0.1) i.goal_heading = std::atan2(drag.y(), drag.x());
    emit goalPicked(i.goal_press.x(), i.goal_press.y(), i.goal_heading);
  };
}

bool MapView2D::goalTool() const { return impl_->goal_tool; }

void MapView2D::SetSiteTool(SiteTool* tool) {
  Impl& d = *impl_;
  if (tool == d.site_tool) return;
  if (tool && d.goal_tool) SetGoalTool(false);
  if (d.site_tool) {
    d.site_tool->disconnect(this);
    d.site_tool->Discard();
  }
  d.site_tool = tool;
  d.site->SetHandlesVisible(tool != nullptr);
  d.site->ShowDraft({}, false);
  if (!tool) {
    d.style->on_tool_press = d.style->on_tool_drag = d.style->on_tool_release = nullptr;
  } else {
    connect(tool, &SiteTool::draftChanged, this, [this] {
      if (impl_->site_tool) impl_->site->ShowDraft(impl_->site_tool->draft(), impl_->site_tool->draftIsPolygon());
      Render();
    });
    d.style->on_tool_press = [this](double x, double y) {
      // Ten pixels count as on a corner, whatever the zoom.
      if (impl_->site_tool) impl_->site_tool->Press({x, y}, 10.0 * MetresPerPixel());
    };
    d.style->on_tool_drag = [this](double x, double y) {
      if (impl_->site_tool) impl_->site_tool->Drag({x, y});
    };
    d.style->on_tool_release = [this](double x, double y) {
      if (impl_->site_tool) impl_->site_tool->Release({x, y});
    };
  }
  Render();
  emit siteToolChanged(tool);
}

SiteTool* MapView2D::siteTool() const { return impl_->site_tool; }

void MapView2D::ShowSite(const nav::MapSidecar& site) {
  Impl& d = *impl_;
  d.site->Show(site);
  if (!(site.edits.empty() && d.edited.edits().empty())) {
    d.edited.SetEdits(site.edits);
    if (d.last_map) d.map->Show(d.edited.Apply(d.last_map), d.last_map_version);
  }
  Render();
}

double MapView2D::MetresPerPixel() const {
  return 2.0 * impl_->renderer->GetActiveCamera()->GetParallelScale() / std::max(1, impl_->widget->height());
}

Eigen::Vector2d MapView2D::WidgetToMap(const QPointF& p) const {
  Impl& d = *impl_;
  const double ratio = d.widget->devicePixelRatioF();
  // Display coordinates have their origin at the bottom left, in device pixels.
  const double display_y = (d.widget->height() - p.y()) * ratio;
  d.renderer->SetDisplayPoint(p.x() * ratio, display_y, 0.0);
  d.renderer->DisplayToWorld();
  const double* w = d.renderer->GetWorldPoint();
  return w[3] != 0.0 ? Eigen::Vector2d(w[0] / w[3], w[1] / w[3]) : Eigen::Vector2d::Zero();
}

// Drawn with the next snapshot's render (ten a second while the robot streams).
void MapView2D::ShowCameraObstacles(const std::vector<Eigen::Vector2d>& cells) {
  if (cells == impl_->camera_cells) return;
  impl_->camera_cells = cells;
  SetVertices(impl_->camera, cells, kCameraZ);
}

// Drawn with the next snapshot's render, as the camera obstacles.
void MapView2D::ShowDetections(const std::vector<DetectionMarker>& markers) { impl_->detections->Show(markers); }

std::size_t MapView2D::detectionsShown() const { return impl_->detections->size(); }

void MapView2D::SetLayerVisible(MapLayer layer, bool visible) {
  Impl& d = *impl_;
  d.layer_visible[static_cast<int>(layer)] = visible;
  switch (layer) {
    case MapLayer::kMap: d.map->SetVisible(visible); break;
    case MapLayer::kTrajectory: d.trajectory_actor->SetVisibility(visible); break;
    case MapLayer::kScan: d.scan_actor->SetVisibility(visible); break;
    case MapLayer::kCamera: d.camera_actor->SetVisibility(visible); break;
    case MapLayer::kDetections: d.detections->SetVisible(visible); break;
    case MapLayer::kRobot: d.robot_actor->SetVisibility(visible && d.has_robot); break;
  }
  Render();
}

void MapView2D::SetGroundTruth(const world::World* world) {
  Impl& d = *impl_;
  d.overlay->SetWorld(world);
  d.world_bounds = world ? world->Bounds() : Eigen::AlignedBox2d();
  if (!d.user_navigated) Fit();
  Render();
}

void MapView2D::SetGroundTruthVisible(bool visible) {
  impl_->overlay->SetVisible(visible);
  if (!impl_->user_navigated) Fit();
  Render();
}

void MapView2D::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (!impl_->user_navigated) Fit();
}

void MapView2D::ResetView() {
  impl_->user_navigated = false;
  Fit();
  Render();
}

// Frames what there is: the SLAM map's walls (OccupancyLayer::fit_bounds)
// and the robot; without a map, the world when it is shown, else the robot's
// surroundings, else the world, else a 10 m square. The robot moves inside
// the mapped room, so following the map does not make the view jitter.
void MapView2D::Fit() {
  Impl& d = *impl_;
  Eigen::AlignedBox2d box = d.map->fit_bounds();
  // The overlay is framed only when there is no SLAM map: switching it on
  // over a map does not move the view.
  if (box.isEmpty() && d.overlay->visible()) box = d.world_bounds;
  if (d.has_robot) {
    const Eigen::Vector2d margin(box.isEmpty() ? 3.0 : 0.5, box.isEmpty() ? 3.0 : 0.5);
    box.extend(d.robot - margin);
    box.extend(d.robot + margin);
  }
  if (box.isEmpty()) box = d.world_bounds;
  if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  vtkCamera* camera = d.renderer->GetActiveCamera();
  const Eigen::Vector2d c = box.center();
  camera->SetFocalPoint(c.x(), c.y(), 0.0);
  camera->SetPosition(c.x(), c.y(), 50.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  d.renderer->ResetCameraClippingRange();
  // Parallel scale is half the visible height; keep the whole box with a
  // margin for the scale bar, whatever the widget's aspect ratio.
  const double aspect = std::max(1.0, static_cast<double>(width())) / std::max(1, height());
  const Eigen::Vector2d size = box.sizes();
  camera->SetParallelScale(0.5 * 1.15 * std::max(size.y(), size.x() / aspect) + 0.3);
}

void MapView2D::Render() {
  impl_->window->Render();
  impl_->widget->update();
}

QPointF MapView2D::MapToWidget(const Eigen::Vector2d& p) const {
  return WorldToWidget(impl_->renderer, {p.x(), p.y(), 0.0}, impl_->widget->devicePixelRatioF());
}

}  // namespace classmate::gui
