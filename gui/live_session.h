#pragma once
// Feeds a robot link's stream into the views. Messages update the latest
// state as they arrive; a timer redraws at most 15 times a second, so a fast
// stream cannot starve the GUI thread.
//
// Until localization is running, the robot is drawn at
// map_from_base = map_from_odom * odom_from_base with map_from_odom taken
// from the world's start pose (the simulated robot starts there).

#include <QObject>
#include <QTimer>
#include <memory>

#include "engine/common/rigid2.h"
#include "gui/robot_link.h"

namespace classmate::gui {

class MapView2D;
class SceneView3D;
class CameraView;

class LiveSession : public QObject {
  Q_OBJECT
 public:
  LiveSession(RobotLink* link, MapView2D* map, SceneView3D* scene, CameraView* camera,
              const Rigid2& map_from_odom, QObject* parent = nullptr);

  const Rigid2& map_from_base() const { return map_from_base_; }
  std::uint64_t scans() const { return scans_; }
  std::uint64_t frames() const { return frames_; }

 private:
  void Redraw();

  MapView2D* map_;
  SceneView3D* scene_;
  CameraView* camera_;
  Rigid2 map_from_odom_;
  Rigid2 map_from_base_;
  std::shared_ptr<const LiveScan> scan_;
  std::shared_ptr<const RgbdFrame> frame_;
  bool dirty_ = false;
  std::uint64_t scans_ = 0, frames_ = 0;
  QTimer redraw_;
};

}  // namespace classmate::gui
