#include "gui/live_session.h"

#include <cmath>

#include "gui/camera_view.h"
#include "gui/map_view_2d.h"
#include "gui/scene_view_3d.h"

namespace classmate::gui {

LiveSession::LiveSession(RobotLink* link, MapView2D* map, SceneView3D* scene, CameraView* camera,
                         const Rigid2& map_from_odom, QObject* parent)
    : QObject(parent),
      map_(map),
      scene_(scene),
      camera_(camera),
      map_from_odom_(map_from_odom),
      map_from_base_(map_from_odom) {
  connect(link, &RobotLink::odometryReceived, this, [this](const OdometryReading& odom) {
    map_from_base_ = map_from_odom_ * odom.odom_from_base;
    dirty_ = true;
  });
  connect(link, &RobotLink::scanReceived, this, [this](std::shared_ptr<const LiveScan> scan) {
    scan_ = std::move(scan);
    ++scans_;
    dirty_ = true;
  });
  connect(link, &RobotLink::rgbdReceived, this, [this](std::shared_ptr<const RgbdFrame> frame) {
    frame_ = std::move(frame);
    ++frames_;
    dirty_ = true;
  });
  connect(&redraw_, &QTimer::timeout, this, &LiveSession::Redraw);
  redraw_.start(1000 / 15);
}

void LiveSession::Redraw() {
  if (!dirty_) return;
  dirty_ = false;
  map_->SetRobotPose(map_from_base_);
  scene_->SetRobotPose(map_from_base_);
  if (scan_) {
    // End points of valid beams, in the map frame at the latest odometry pose.
    const Rigid2 map_from_laser = map_from_base_ * scan_->base_from_laser;
    std::vector<Eigen::Vector2d> points;
    points.reserve(scan_->scan.ranges.size());
    for (std::size_t i = 0; i < scan_->scan.ranges.size(); ++i) {
      if (!scan_->scan.IsValid(i)) continue;
      const double r = scan_->scan.ranges[i], a = scan_->scan.AngleOf(i);
      points.push_back(map_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
    }
    map_->SetScanPoints(points);
  }
  if (frame_ && camera_) camera_->SetFrame(*frame_);
}

}  // namespace classmate::gui
