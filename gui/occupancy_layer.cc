#include "gui/occupancy_layer.h"

#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkRenderer.h>

#include "gui/palette.h"

namespace classmate::gui {

namespace {
constexpr int kOccupied = 65;          // percent: as palette's OccupancyColour
constexpr int kEnoughOccupied = 20;    // cells, before the walls frame the view
}  // namespace

OccupancyLayer::OccupancyLayer(vtkRenderer* renderer, double z, bool clear_unknown)
    : renderer_(renderer),
      actor_(vtkSmartPointer<vtkImageActor>::New()),
      image_(vtkSmartPointer<vtkImageData>::New()),
      z_(z),
      clear_unknown_(clear_unknown) {
  actor_->InterpolateOff();
  actor_->GetMapper()->SetInputData(image_);
  actor_->VisibilityOff();
  renderer_->AddActor(actor_);
}

OccupancyLayer::~OccupancyLayer() { renderer_->RemoveActor(actor_); }

bool OccupancyLayer::Show(const std::shared_ptr<const OccupancyGrid>& grid, std::uint64_t version) {
  if (!grid) return false;
  if (grid->empty()) {
    Clear();
    return false;
  }
  if (has_map_ && version == version_ && grid == shown_) return false;
  const MapLimits& l = grid->limits;
  image_->SetDimensions(l.width, l.height, 1);
  // vtkImageData places sample (i, j) at origin + spacing * (i, j): the cell centres.
  image_->SetSpacing(l.resolution, l.resolution, 1.0);
  image_->SetOrigin(l.origin.x() + 0.5 * l.resolution, l.origin.y() + 0.5 * l.resolution, z_);
  const int channels = clear_unknown_ ? 4 : 3;
  image_->AllocateScalars(VTK_UNSIGNED_CHAR, channels);
  auto* px = static_cast<unsigned char*>(image_->GetScalarPointer());
  known_.setEmpty();
  occupied_.setEmpty();
  occupied_cells_ = 0;
  for (int j = 0; j < l.height; ++j) {
    for (int i = 0; i < l.width; ++i) {
      const std::int8_t cell = grid->cells[l.Index({i, j})];
      const Colour c = OccupancyColour(cell);
      px[0] = c.r;
      px[1] = c.g;
      px[2] = c.b;
      if (clear_unknown_) px[3] = cell == OccupancyGrid::kUnknown ? 0 : 255;
      px += channels;
      if (cell == OccupancyGrid::kUnknown) continue;
      const Eigen::Vector2d lower = l.origin + l.resolution * Eigen::Vector2d(i, j);
      known_.extend(lower);
      known_.extend(lower + Eigen::Vector2d::Constant(l.resolution));
      if (cell >= kOccupied) {
        ++occupied_cells_;
        occupied_.extend(lower);
        occupied_.extend(lower + Eigen::Vector2d::Constant(l.resolution));
      }
    }
  }
  image_->Modified();
  has_map_ = true;
  shown_ = grid;
  version_ = version;
  ++uploads_;
  actor_->SetVisibility(visible_);
  return true;
}

const Eigen::AlignedBox2d& OccupancyLayer::fit_bounds() const {
  return occupied_cells_ >= kEnoughOccupied ? occupied_ : known_;
}

void OccupancyLayer::Clear() {
  has_map_ = false;
  shown_.reset();
  known_.setEmpty();
  occupied_.setEmpty();
  occupied_cells_ = 0;
  actor_->VisibilityOff();
}

void OccupancyLayer::SetVisible(bool visible) {
  visible_ = visible;
  actor_->SetVisibility(visible_ && has_map_);
}

}  // namespace classmate::gui
