#pragma once
// The teacher's places and zones on the 2D map: no-go zones filled red,
// slow zones amber, virtual walls as thick red lines, places as a dot with
// their name, the corners of zones and walls as handles, and the shape the
// tool is drawing. Internal to gui/ (VTK).

#include <vtkSmartPointer.h>

#include <vector>

#include <Eigen/Core>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace classmate::nav {
struct MapSidecar;
}

namespace classmate::gui {

class SiteLayer {
 public:
  SiteLayer(vtkRenderer* renderer, double z);
  ~SiteLayer();
  SiteLayer(const SiteLayer&) = delete;
  SiteLayer& operator=(const SiteLayer&) = delete;

  void Show(const nav::MapSidecar& site);
  /// The shape being drawn (empty: none); a polygon is drawn closed.
  void ShowDraft(const std::vector<Eigen::Vector2d>& points, bool polygon);
  /// Corner handles, while a tool that edits them is on.
  void SetHandlesVisible(bool visible);

 private:
  vtkRenderer* renderer_;
  double z_;
  vtkSmartPointer<vtkPolyData> no_go_fill_, slow_fill_, no_go_edges_, slow_edges_, walls_, handles_, places_, draft_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  vtkSmartPointer<vtkActor> handles_actor_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
};

}  // namespace classmate::gui
