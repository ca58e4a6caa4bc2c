#include "gui/scene_view_3d.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <cmath>

#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "gui/cloud_layer.h"
#include "gui/detection_layer.h"
#include "gui/occupancy_layer.h"
#include "gui/palette.h"
#include "gui/vtk_view_util.h"
#include "gui/world_geometry.h"

namespace classmate::gui {

namespace {
// The SLAM map lies just above the world's floor; the scan at the LiDAR's height.
constexpr double kMapZ = 0.02, kScanZ = 0.25;
}  // namespace

struct SceneView3D::Impl {
  QVTKOpenGLNativeWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  std::unique_ptr<OccupancyLayer> map;
  std::vector<vtkSmartPointer<vtkActor>> world_actors;  // the ground truth
  Eigen::AlignedBox2d world_bounds;                     // empty without a world
  bool ground_truth_visible = false;
  vtkSmartPointer<vtkActor> robot = RobotActor3D();
  vtkNew<vtkPolyData> scan;
  vtkNew<vtkActor> scan_actor;
  vtkNew<vtkPolyData> trajectory;
  vtkNew<vtkActor> trajectory_actor;
  std::unique_ptr<CloudLayer> cloud;
  std::unique_ptr<DetectionLayer> detections;
  Eigen::AlignedBox2d cloud_bounds;  // the cloud's footprint (empty: none)
  QTimer* pending_timer = nullptr;   // draws `pending` when its turn comes
  std::shared_ptr<const slam::SlamSnapshot> pending;
  QElapsedTimer since_draw;
  bool has_robot = false;
  Eigen::Vector2d robot_at = Eigen::Vector2d::Zero();
  bool user_navigated = false;
  std::uint64_t redraws = 0;
};

SceneView3D::SceneView3D(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  Impl& d = *impl_;
  d.widget = new QVTKOpenGLNativeWidget(this);
  d.widget->setRenderWindow(d.window);
  layout->addWidget(d.widget);
  const Colour bg = palette::kBackground3d;
  d.renderer->SetBackground(bg.r / 255.0, bg.g / 255.0, bg.b / 255.0);
  d.renderer->SetBackground2(0.55, 0.60, 0.68);
  d.renderer->GradientBackgroundOn();
  // No multisampling: VTK's default (8 samples) doubles every frame's cost
  // on a software renderer (Mesa llvmpipe: measured, docs/benchmarks.md).
  d.window->SetMultiSamples(0);
  d.window->AddRenderer(d.renderer);
  d.map = std::make_unique<OccupancyLayer>(d.renderer, kMapZ, /*clear_unknown=*/true);
  d.robot->VisibilityOff();
  d.renderer->AddActor(d.robot);
  vtkNew<vtkPolyDataMapper> scan_mapper;
  scan_mapper->SetInputData(d.scan);
  d.scan_actor->SetMapper(scan_mapper);
  SetColour(d.scan_actor->GetProperty(), palette::kScan);
  d.scan_actor->GetProperty()->SetPointSize(3.0);
  d.renderer->AddActor(d.scan_actor);
  vtkNew<vtkPolyDataMapper> trajectory_mapper;
  trajectory_mapper->SetInputData(d.trajectory);
  d.trajectory_actor->SetMapper(trajectory_mapper);
  SetColour(d.trajectory_actor->GetProperty(), palette::kTrajectory);
  d.trajectory_actor->GetProperty()->SetLineWidth(2.0);
  d.renderer->AddActor(d.trajectory_actor);
  d.cloud = std::make_unique<CloudLayer>(d.renderer);
  d.detections = std::make_unique<DetectionLayer>(d.renderer, DetectionLayer::Style::kBoxes);
  d.pending_timer = new QTimer(this);
  d.pending_timer->setSingleShot(true);
  connect(d.pending_timer, &QTimer::timeout, this, [this] {
    if (std::shared_ptr<const slam::SlamSnapshot> s = std::move(impl_->pending)) Draw(*s);
  });

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  d.window->GetInteractor()->SetInteractorStyle(style);
  vtkNew<vtkCallbackCommand> on_interaction;
  on_interaction->SetClientData(impl_.get());
  on_interaction->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<Impl*>(client)->user_navigated = true;
  });
  style->AddObserver(vtkCommand::StartInteractionEvent, on_interaction);
}

SceneView3D::~SceneView3D() = default;

QVTKOpenGLNativeWidget* SceneView3D::vtkWidget() const { return impl_->widget; }
std::uint64_t SceneView3D::redraws() const { return impl_->redraws; }

void SceneView3D::ShowSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot) {
  Impl& d = *impl_;
  if (!snapshot) return;
  const qint64 period_ms = static_cast<qint64>(1000.0 / kMaxHz);
  if (!d.since_draw.isValid() || d.since_draw.elapsed() >= period_ms) {
    d.pending.reset();
    d.pending_timer->stop();
    Draw(*snapshot);
    return;
  }
  d.pending = std::move(snapshot);
  if (!d.pending_timer->isActive()) d.pending_timer->start(static_cast<int>(period_ms - d.since_draw.elapsed()));
}

void SceneView3D::Draw(const slam::SlamSnapshot& s) {
  Impl& d = *impl_;
  d.since_draw.start();
  const bool uploaded = d.map->Show(s.map, s.map_version);
  d.robot->SetPosition(s.map_from_base.x, s.map_from_base.y, 0.0);
  d.robot->SetOrientation(0.0, 0.0, s.map_from_base.theta * 180.0 / M_PI);
  d.robot->VisibilityOn();
  const bool first = !d.has_robot;
  d.has_robot = true;
  d.robot_at = s.map_from_base.translation();
  SetVertices(d.scan, s.scan_in_map, kScanZ);
  ShowTrajectory(s);
  // Follow the map as it grows (a camera that moves with every scan would
  // make the view swim), unless the user has taken the camera.
  if (!d.user_navigated && (uploaded || first)) Fit();
  Render();
  ++d.redraws;
}

void SceneView3D::ClearSnapshot() {
  Impl& d = *impl_;
  d.pending.reset();
  d.pending_timer->stop();
  d.map->Clear();
  d.robot->VisibilityOff();
  d.has_robot = false;
  SetVertices(d.scan, {}, kScanZ);
  SetPolyline(d.trajectory, {}, kScanZ);
  d.detections->Clear();
  if (!d.user_navigated) Fit();
  Render();
}

// The graph's nodes at their optimised poses, then local SLAM's newest: the path driven.
void SceneView3D::ShowTrajectory(const slam::SlamSnapshot& s) {
  std::vector<Eigen::Vector2d> path;
  if (s.global) {
    path.reserve(s.global->nodes.size() + s.recent_nodes.size());
    for (const slam::NodePose& n : s.global->nodes) path.push_back(n.map_from_base.translation());
  }
  const int last = s.global ? s.global->last_node : -1;
  for (const slam::NodePose& n : s.recent_nodes) {
    if (n.id > last) path.push_back(n.map_from_base.translation());
  }
  SetPolyline(impl_->trajectory, path, kMapZ + 0.01);
}

void SceneView3D::ShowCloud(std::shared_ptr<const std::vector<ColouredPoint>> points) {
  Impl& d = *impl_;
  const bool had_bounds = !d.cloud_bounds.isEmpty();
  d.cloud_bounds.setEmpty();
  if (points) {
    for (const ColouredPoint& p : *points) d.cloud_bounds.extend(p.xyz.head<2>().cast<double>());
  }
  d.cloud->Show(points);
  // A cloud alone (a saved 3D map shown without a robot) is what the view frames.
  if (!d.user_navigated && d.map->fit_bounds().isEmpty() && (had_bounds || !d.cloud_bounds.isEmpty())) Fit();
  Render();
}

void SceneView3D::SetCloudVisible(bool visible) {
  impl_->cloud->SetVisible(visible);
  Render();
}

// Drawn with the next snapshot's render (the view's rate).
void SceneView3D::ShowDetections(const std::vector<DetectionMarker>& markers) { impl_->detections->Show(markers); }

void SceneView3D::SetDetectionsVisible(bool visible) {
  impl_->detections->SetVisible(visible);
  Render();
}

std::size_t SceneView3D::detectionsShown() const { return impl_->detections->size(); }

std::size_t SceneView3D::cloudPoints() const { return impl_->cloud->size(); }

void SceneView3D::SetGroundTruth(const world::World* w) {
  Impl& d = *impl_;
  for (auto& a : d.world_actors) d.renderer->RemoveActor(a);
  d.world_actors = w ? MakeWorldActors(*w) : std::vector<vtkSmartPointer<vtkActor>>();
  d.world_bounds = w ? w->Bounds() : Eigen::AlignedBox2d();
  for (auto& a : d.world_actors) {
    a->SetVisibility(d.ground_truth_visible);
    d.renderer->AddActor(a);
  }
  if (!d.user_navigated) Fit();
  Render();
}

void SceneView3D::SetGroundTruthVisible(bool visible) {
  Impl& d = *impl_;
  d.ground_truth_visible = visible;
  for (auto& a : d.world_actors) a->SetVisibility(visible);
  if (!d.user_navigated) Fit();
  Render();
}

void SceneView3D::Orbit(double degrees) {
  impl_->user_navigated = true;
  impl_->renderer->GetActiveCamera()->Azimuth(degrees);
  impl_->renderer->ResetCameraClippingRange();
  Render();
}

void SceneView3D::ResetView() {
  impl_->user_navigated = false;
  Fit();
  Render();
}

// Frames the SLAM map's walls (OccupancyLayer::fit_bounds), and the world when it is shown.
void SceneView3D::Fit() {
  Impl& d = *impl_;
  Eigen::AlignedBox2d box = d.map->fit_bounds();
  if (box.isEmpty() && d.ground_truth_visible) box = d.world_bounds;  // no SLAM map: the world
  if (box.isEmpty()) box = d.cloud_bounds;                              // or the 3D map
  if (box.isEmpty() && d.has_robot) {
    box.extend(d.robot_at - Eigen::Vector2d(3, 3));
    box.extend(d.robot_at + Eigen::Vector2d(3, 3));
  }
  if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  const Eigen::Vector2d centre = box.center();
  const double extent = std::max(2.0, box.sizes().maxCoeff());
  vtkCamera* camera = d.renderer->GetActiveCamera();
  camera->SetFocalPoint(centre.x(), centre.y(), 0.3);
  // From the south-west, looking down at about 45 degrees; then fit the box
  // (not every prop: the map image spans unknown cells too).
  camera->SetPosition(centre.x() - 0.45 * extent, centre.y() - 0.8 * extent, 0.95 * extent);
  camera->SetViewUp(0.0, 0.0, 1.0);
  d.renderer->ResetCamera(box.min().x(), box.max().x(), box.min().y(), box.max().y(), 0.0,
                          d.ground_truth_visible || !d.cloud_bounds.isEmpty() ? 2.6 : 0.5);
  camera->Zoom(1.1);
  d.renderer->ResetCameraClippingRange();
}

void SceneView3D::Render() {
  impl_->window->Render();
  impl_->widget->update();
}

}  // namespace classmate::gui
