#pragma once
// The top-down map: what the SLAM engine built — the occupancy map, the
// robot at its estimated pose, the trajectory (graph nodes and the newest
// ones) and the latest scan, all in the map frame — with a metric scale bar.
// The world's ground truth (floor plan, children where they start, named
// places) is an overlay that can be switched on, never the map.
// The view follows the map as it grows until the user pans or zooms; left
// or middle drag pans, the wheel or right drag zooms, `r` resets.

#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace classmate::world {
struct World;
}
namespace classmate::slam {
struct SlamSnapshot;
}
namespace classmate::nav {
struct MissionStatus;
struct MapSidecar;
}

class QVTKOpenGLNativeWidget;

namespace classmate::gui {

class SiteTool;
struct DetectionMarker;

/// What the map view draws from a snapshot; each can be hidden.
enum class MapLayer { kMap, kTrajectory, kScan, kRobot, kCamera, kDetections };

class MapView2D : public QWidget {
  Q_OBJECT
 public:
  explicit MapView2D(QWidget* parent = nullptr);
  ~MapView2D() override;

  /// Draws a snapshot (one render). The map image is re-uploaded only when
  /// the snapshot's map (or its map_version) differs from the one shown; a
  /// snapshot without a map keeps the map shown.
  void ShowSnapshot(const slam::SlamSnapshot& snapshot);
  /// Forgets the snapshot drawn (a new session starts).
  void ClearSnapshot();
  /// Draws the mission's planned path and goal (nothing once it ended).
  void ShowMission(const nav::MissionStatus& status, const Eigen::Vector3d& goal);
  /// The obstacles only the camera sees (cell centres, map frame), in their own colour.
  void ShowCameraObstacles(const std::vector<Eigen::Vector2d>& cells);
  /// Perception's obstacles: outlines by class, children as filled discs
  /// with their heading, labels (drawn with the next snapshot).
  void ShowDetections(const std::vector<DetectionMarker>& markers);
  std::size_t detectionsShown() const;
  /// The goal tool: while on, a left click places a goal and a drag from
  /// there sets its heading (goalPicked on release); panning is then the
  /// middle button.
  void SetGoalTool(bool on);
  bool goalTool() const;
  /// A site tool (places, zones, walls) takes the left button while set;
  /// null: none. It and the goal tool exclude each other. Not owned.
  void SetSiteTool(SiteTool* tool);
  SiteTool* siteTool() const;
  /// Draws the teacher's places and zones, and paints the map edits into
  /// the SLAM map it shows (this one and every one after).
  void ShowSite(const nav::MapSidecar& site);
  void SetLayerVisible(MapLayer layer, bool visible);

  /// The world the ground-truth overlay draws (null: none).
  void SetGroundTruth(const world::World* world);
  /// Shows or hides the ground-truth overlay (hidden at first).
  void SetGroundTruthVisible(bool visible);
  bool groundTruthVisible() const;

  /// Fits the map (and the overlay, when shown) into the view and follows it again.
  void ResetView();
  /// True once the user panned or zoomed (the view then stays where they put it).
  bool userNavigated() const;
  /// Position in this widget's pixels (origin top-left) of a point in the map frame.
  QPointF MapToWidget(const Eigen::Vector2d& map_point) const;
  /// The VTK widget that renders the view.
  QVTKOpenGLNativeWidget* vtkWidget() const;

  /// The map-frame point under widget pixel `p` (the inverse of MapToWidget).
  Eigen::Vector2d WidgetToMap(const QPointF& p) const;

  /// Snapshots drawn so far, and map images uploaded for them.
  std::uint64_t redraws() const;
  std::uint64_t mapUploads() const;

 signals:
  /// The goal tool picked a goal: map-frame position and heading (rad).
  void goalPicked(double x, double y, double heading);
  /// The goal tool was switched on or off (also when a site tool took over).
  void goalToolChanged(bool on);
  /// The site tool was switched (null: none; also when the goal tool took over).
  void siteToolChanged(classmate::gui::SiteTool* tool);

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void Fit();
  void Render();
  /// Metres one widget pixel spans at the current zoom.
  double MetresPerPixel() const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
