#include "gui/ground_truth_layer.h"

#include <vtkActor.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegularPolygonSource.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <cstring>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"
#include "gui/palette.h"
#include "gui/vtk_view_util.h"

namespace classmate::gui {

namespace {

constexpr double kPlanResolution = 0.02;  // metres per floor-plan pixel

vtkSmartPointer<vtkActor> Disc(const Eigen::Vector2d& centre, double radius, double z, Colour colour) {
  vtkNew<vtkRegularPolygonSource> disc;
  disc->SetCenter(centre.x(), centre.y(), z);
  disc->SetRadius(radius);
  disc->SetNumberOfSides(24);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(disc->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  SetColour(actor->GetProperty(), colour);
  return actor;
}

}  // namespace

GroundTruthLayer::GroundTruthLayer(vtkRenderer* renderer, double z)
    : renderer_(renderer),
      z_(z),
      plan_actor_(vtkSmartPointer<vtkImageActor>::New()),
      plan_image_(vtkSmartPointer<vtkImageData>::New()) {
  plan_actor_->InterpolateOff();
  plan_actor_->GetMapper()->SetInputData(plan_image_);
  plan_actor_->VisibilityOff();
  renderer_->AddActor(plan_actor_);
}

GroundTruthLayer::~GroundTruthLayer() {
  renderer_->RemoveActor(plan_actor_);
  for (auto& m : markers_) renderer_->RemoveViewProp(m);
}

void GroundTruthLayer::SetWorld(const world::World* world) {
  for (auto& m : markers_) renderer_->RemoveViewProp(m);
  markers_.clear();
  world_ = world ? std::make_unique<world::World>(*world) : nullptr;
  plan_ = world ? std::make_unique<world::FloorPlan>(world::RasterizeFloorPlan(*world, kPlanResolution))
                : nullptr;
  if (world_) {
    // Named places: a dot and the name.
    for (const auto& place : world_->places) {
      markers_.push_back(Disc(place.map_from_place.translation(), 0.07, z_ + 0.01, palette::kPlace));
      auto label = vtkSmartPointer<vtkTextActor>::New();
      label->SetInput(place.name.c_str());
      label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
      label->GetPositionCoordinate()->SetValue(place.map_from_place.x + 0.1, place.map_from_place.y + 0.05,
                                               z_ + 0.01);
      const Colour c = palette::kPlace;
      label->GetTextProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
      label->GetTextProperty()->SetFontSize(13);
      markers_.push_back(label);
    }
    // Children where they start (the simulator moves them; the scan shows where they are).
    for (const auto& child : world_->children) {
      markers_.push_back(Disc(child.waypoints.front(), child.radius, z_ + 0.02, palette::kChild));
    }
    for (auto& m : markers_) renderer_->AddViewProp(m);
  }
  UploadPlan();
  ApplyVisibility();
}

void GroundTruthLayer::SetVisible(bool visible) {
  visible_ = visible;
  ApplyVisibility();
}

void GroundTruthLayer::SetTranslucent(bool translucent) {
  if (translucent == translucent_) return;
  translucent_ = translucent;
  UploadPlan();
  ApplyVisibility();
}

void GroundTruthLayer::UploadPlan() {
  if (!world_) return;
  const world::FloorPlan& plan = *plan_;
  const std::vector<std::uint8_t> rgba = RenderFloorPlanRgba(*world_, plan, translucent_);
  plan_image_->SetDimensions(plan.limits.width, plan.limits.height, 1);
  // vtkImageData places sample (i, j) at origin + spacing * (i, j): the cell centres.
  plan_image_->SetSpacing(plan.limits.resolution, plan.limits.resolution, 1.0);
  plan_image_->SetOrigin(plan.limits.origin.x() + 0.5 * plan.limits.resolution, plan.limits.origin.y() + 0.5 * plan.limits.resolution, z_);
  plan_image_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  std::memcpy(plan_image_->GetScalarPointer(), rgba.data(), rgba.size());
  plan_image_->Modified();
}

void GroundTruthLayer::ApplyVisibility() {
  const bool on = visible_ && world_ != nullptr;
  plan_actor_->SetVisibility(on);
  for (auto& m : markers_) {
    m->SetVisibility(on);
    if (auto* actor = vtkActor::SafeDownCast(m)) actor->GetProperty()->SetOpacity(translucent_ ? 0.6 : 1.0);
  }
}

}  // namespace classmate::gui
