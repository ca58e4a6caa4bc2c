#pragma once
// The live 3D map in the 3D view: one coloured point (2 x 2 pixels) per
// voxel of the cloud (engine/cloud), hidden where the scene is nearer.
// Drawn into each frame the renderer renders (the .cc says how and why not
// as VTK points). Internal to gui/; VTK stays in the .cc.

#include <cstddef>
#include <memory>
#include <vector>

#include "engine/common/coloured_point.h"

class vtkRenderer;

namespace classmate::gui {

class CloudLayer {
 public:
  explicit CloudLayer(vtkRenderer* renderer);
  ~CloudLayer();

  /// Replaces the points drawn (map frame; copied), from the next render on.
  void Show(const std::shared_ptr<const std::vector<ColouredPoint>>& points);
  void Clear() { Show(nullptr); }
  void SetVisible(bool visible);
  std::size_t size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
