#pragma once
// The 3D view: the SLAM map on the floor, the robot at its estimated pose,
// its trajectory (the graph's nodes) and the latest scan, and the live 3D
// map (the RGB-D cloud, in its own colours) and perception's obstacles as
// labelled boxes; the world's geometry (walls, furniture, posters, children
// where they start) only as the ground-truth overlay, when it is on. It
// follows the map as it grows until the user moves the camera. Mouse as in
// ParaView: left drag rotates, middle (or shift+left) pans, right drag and
// the wheel zoom, `r` resets.

#include <QWidget>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/common/coloured_point.h"

namespace classmate::world {
struct World;
}
namespace classmate::slam {
struct SlamSnapshot;
}

class QVTKOpenGLNativeWidget;

namespace classmate::gui {

struct DetectionMarker;

class SceneView3D : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView3D(QWidget* parent = nullptr);
  ~SceneView3D() override;

  /// Draws a snapshot (one render; the map is re-uploaded only when its
  /// version changed), at most kMaxHz times a second: one that comes sooner
  /// waits, and a newer one replaces it (the newest is always drawn). The
  /// 2D map view is the one that follows every scan; on a software renderer
  /// (Mesa llvmpipe) a 3D frame costs 15-35 ms of the GUI thread.
  void ShowSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot);
  static constexpr double kMaxHz = 5.0;
  /// Forgets the snapshot drawn (a new session starts).
  void ClearSnapshot();
  /// The live 3D map's points (map frame; null: none). Drawn at the next render.
  void ShowCloud(std::shared_ptr<const std::vector<ColouredPoint>> points);
  void SetCloudVisible(bool visible);
  std::size_t cloudPoints() const;
  /// Perception's obstacles as labelled boxes (drawn with the next snapshot).
  void ShowDetections(const std::vector<DetectionMarker>& markers);
  void SetDetectionsVisible(bool visible);
  std::size_t detectionsShown() const;
  /// The world the ground-truth overlay shows (null: none).
  void SetGroundTruth(const world::World* world);
  /// Shows or hides the world's geometry (hidden at first).
  void SetGroundTruthVisible(bool visible);
  /// Turns the camera `degrees` round the view's centre (as a drag would; the view stops following the map).
  void Orbit(double degrees);
  /// Fits what is shown into the view and follows the map again.
  void ResetView();
  QVTKOpenGLNativeWidget* vtkWidget() const;
  std::uint64_t redraws() const;

 private:
  void Fit();
  void Render();
  void ShowTrajectory(const slam::SlamSnapshot& snapshot);
  void Draw(const slam::SlamSnapshot& snapshot);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace classmate::gui
