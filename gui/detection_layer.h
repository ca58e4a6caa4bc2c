#pragma once
// Perception's obstacles in a VTK view: in the 2D map, footprints outlined in
// their class's colour and children as filled discs with where they are
// heading; in the 3D view, boxes. Each carries its label (its class). All
// of it is two poly-data actors and a few text actors, set
// at once; nothing renders here (the view renders with its next snapshot).
// Internal to gui/ (VTK).

#include <vtkSmartPointer.h>

#include <map>
#include <vector>

#include "gui/detection_markers.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace classmate::gui {

class DetectionLayer {
 public:
  enum class Style {
    kTopDown,  ///< the 2D map: footprints and discs at height z
    kBoxes,    ///< the 3D view: boxes as perception measured them
  };
  DetectionLayer(vtkRenderer* renderer, Style style, double z = 0.0);
  ~DetectionLayer();
  DetectionLayer(const DetectionLayer&) = delete;
  DetectionLayer& operator=(const DetectionLayer&) = delete;

  void Show(const std::vector<DetectionMarker>& markers);
  void Clear() { Show({}); }
  void SetVisible(bool visible);
  bool visible() const { return visible_; }
  std::size_t size() const { return shown_; }

 private:
  vtkRenderer* renderer_;
  Style style_;
  double z_;
  vtkSmartPointer<vtkPolyData> lines_, discs_;
  vtkSmartPointer<vtkActor> lines_actor_, discs_actor_;
  struct LabelPool {
    std::vector<vtkSmartPointer<vtkTextActor>> actors;
    std::size_t used = 0;  // the first `used` are shown
  };
  void ApplyLabelVisibility();
  std::map<QString, LabelPool> labels_;  // by text (the text actors never change theirs)
  std::size_t shown_ = 0;
  bool visible_ = true;
};

}  // namespace classmate::gui
