#pragma once
// The SLAM map in a VTK view: an occupancy grid as an image in the map frame
// (unknown, free and occupied in the palette's colours). The texture is
// uploaded only when the map changes (its version, or another grid: a saved
// map shown before the engine's first). Internal to gui/ (VTK).

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>

#include <vtkSmartPointer.h>

#include "engine/common/grid.h"

class vtkImageActor;
class vtkImageData;
class vtkRenderer;

namespace classmate::gui {

class OccupancyLayer {
 public:
  /// Adds the image to `renderer`, at height `z` in the map frame. With
  /// `clear_unknown`, unknown cells are transparent (the 3D view's floor);
  /// else they are drawn in the unknown colour (the 2D view's background).
  OccupancyLayer(vtkRenderer* renderer, double z, bool clear_unknown = false);
  ~OccupancyLayer();
  OccupancyLayer(const OccupancyLayer&) = delete;
  OccupancyLayer& operator=(const OccupancyLayer&) = delete;

  /// Shows `grid`; null keeps what is shown (a runtime's first snapshots
  /// come before its first map; Clear() forgets it). Uploads only when
  /// `grid` or `version` differs from the one shown. @return true when it uploaded.
  bool Show(const std::shared_ptr<const OccupancyGrid>& grid, std::uint64_t version);
  void Clear();
  void SetVisible(bool visible);

  bool has_map() const { return has_map_; }
  /// Map-frame box of the cells that are known (empty when none is).
  const Eigen::AlignedBox2d& known_bounds() const { return known_; }
  /// What a view should frame: the box of the occupied cells once there are
  /// a few (the room's walls; a stray return seen once, beyond a wall, does
  /// not count), else the known cells' box.
  const Eigen::AlignedBox2d& fit_bounds() const;
  std::uint64_t uploads() const { return uploads_; }

 private:
  vtkRenderer* renderer_;
  vtkSmartPointer<vtkImageActor> actor_;
  vtkSmartPointer<vtkImageData> image_;
  double z_;
  bool clear_unknown_;
  bool visible_ = true;
  bool has_map_ = false;
  std::shared_ptr<const OccupancyGrid> shown_;
  std::uint64_t version_ = 0;
  Eigen::AlignedBox2d known_, occupied_;
  int occupied_cells_ = 0;
  std::uint64_t uploads_ = 0;
};

}  // namespace classmate::gui
