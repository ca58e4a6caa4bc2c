#pragma once
// The world's ground truth in the 2D view, for teaching and checking: the
// floor plan, the children where they start and the named places. It is an
// overlay, never the map: over a SLAM map it is see-through (objects
// translucent, free floor clear); with no SLAM map (no robot) it is drawn
// opaque, the world as a map. Internal to gui/ (VTK).

#include <memory>
#include <vector>

#include <vtkSmartPointer.h>

class vtkImageActor;
class vtkImageData;
class vtkProp;
class vtkRenderer;

namespace classmate::world {
struct World;
struct FloorPlan;
}

namespace classmate::gui {

class GroundTruthLayer {
 public:
  /// Adds the overlay's props to `renderer` at height `z` (hidden at first).
  GroundTruthLayer(vtkRenderer* renderer, double z);
  ~GroundTruthLayer();
  GroundTruthLayer(const GroundTruthLayer&) = delete;
  GroundTruthLayer& operator=(const GroundTruthLayer&) = delete;

  /// The world to draw (null: none; the layer then shows nothing).
  void SetWorld(const world::World* world);
  void SetVisible(bool visible);
  /// Translucent over a SLAM map, opaque without one.
  void SetTranslucent(bool translucent);

  bool visible() const { return visible_; }

 private:
  void UploadPlan();
  void ApplyVisibility();

  vtkRenderer* renderer_;
  double z_;
  vtkSmartPointer<vtkImageActor> plan_actor_;
  vtkSmartPointer<vtkImageData> plan_image_;
  std::vector<vtkSmartPointer<vtkProp>> markers_;  // places and children
  std::unique_ptr<world::World> world_;            // a copy: the overlay outlives a reload
  std::unique_ptr<world::FloorPlan> plan_;
  bool visible_ = false;
  bool translucent_ = false;
};

}  // namespace classmate::gui
