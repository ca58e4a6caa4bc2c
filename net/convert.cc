#include "net/convert.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace classmate::net {

v1::Pose2 ToProto(const Rigid2& pose) {
  v1::Pose2 p;
  p.set_x(pose.x);
  p.set_y(pose.y);
  p.set_theta(pose.theta);
  return p;
}

Rigid2 FromProto(const v1::Pose2& pose) { return {pose.x(), pose.y(), pose.theta()}; }

v1::Odometry ToProto(const OdometryReading& odometry) {
  v1::Odometry o;
  o.set_stamp(odometry.stamp);
  *o.mutable_odom_from_base() = ToProto(odometry.odom_from_base);
  o.set_linear_velocity(odometry.linear_velocity);
  o.set_angular_velocity(odometry.angular_velocity);
  return o;
}

OdometryReading FromProto(const v1::Odometry& odometry) {
  OdometryReading o;
  o.stamp = odometry.stamp();
  o.odom_from_base = FromProto(odometry.odom_from_base());
  o.linear_velocity = odometry.linear_velocity();
  o.angular_velocity = odometry.angular_velocity();
  return o;
}

v1::LaserScan ToProto(const LaserScan& scan, const Rigid2& base_from_laser) {
  v1::LaserScan s;
  s.set_stamp(scan.stamp);
  s.set_angle_min(scan.angle_min);
  s.set_angle_max(scan.angle_max);
  s.set_angle_increment(scan.angle_increment);
  s.set_time_increment(scan.time_increment);
  s.set_scan_time(scan.scan_time);
  s.set_range_min(scan.range_min);
  s.set_range_max(scan.range_max);
  s.mutable_ranges()->Add(scan.ranges.begin(), scan.ranges.end());
  s.mutable_intensities()->Add(scan.intensities.begin(), scan.intensities.end());
  *s.mutable_base_from_laser() = ToProto(base_from_laser);
  return s;
}

std::optional<LaserScan> FromProto(const v1::LaserScan& s) {
  if (s.intensities_size() != 0 && s.intensities_size() != s.ranges_size()) return std::nullopt;
  if (s.ranges_size() > 1 && !(s.angle_increment() > 0.0f || s.angle_increment() < 0.0f)) return std::nullopt;
  LaserScan scan;
  scan.stamp = s.stamp();
  scan.angle_min = s.angle_min();
  scan.angle_max = s.angle_max();
  scan.angle_increment = s.angle_increment();
  scan.time_increment = s.time_increment();
  scan.scan_time = s.scan_time();
  scan.range_min = s.range_min();
  scan.range_max = s.range_max();
  scan.ranges.assign(s.ranges().begin(), s.ranges().end());
  scan.intensities.assign(s.intensities().begin(), s.intensities().end());
  return scan;
}

v1::Transform3 ToProto(const Eigen::Isometry3d& transform) {
  v1::Transform3 t;
  const Eigen::Quaterniond q(transform.rotation());
  t.set_tx(transform.translation().x());
  t.set_ty(transform.translation().y());
  t.set_tz(transform.translation().z());
  t.set_qw(q.w());
  t.set_qx(q.x());
  t.set_qy(q.y());
  t.set_qz(q.z());
  return t;
}

Eigen::Isometry3d FromProto(const v1::Transform3& t) {
  Eigen::Quaterniond q(t.qw(), t.qx(), t.qy(), t.qz());
  if (!(q.norm() > 1e-9)) q = Eigen::Quaterniond::Identity();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.tx(), t.ty(), t.tz());
  return out;
}

std::optional<EncodedCameraReading> EncodeCamera(const CameraReading& reading, const RgbdEncoding& encoding) {
  const RgbdFrame& frame = reading.frame;
  const int w = frame.intrinsics.width, h = frame.intrinsics.height;
  const auto pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (w <= 0 || h <= 0 || frame.rgb.size() != pixels * 3 || frame.depth.size() != pixels) {
    return std::nullopt;
  }
  EncodedCameraReading m;
  m.stamp = frame.stamp;
  m.intrinsics = frame.intrinsics;
  m.depth_scale = frame.depth_scale;
  m.laser_from_camera = reading.laser_from_camera;

  // OpenCV wants BGR; wrap the caller's buffers without copying, convert once.
  const cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat bgr(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    const auto* src = rgb.ptr<std::uint8_t>(y);
    auto* dst = bgr.ptr<std::uint8_t>(y);
    for (int x = 0; x < w * 3; x += 3) {
      dst[x] = src[x + 2];
      dst[x + 1] = src[x + 1];
      dst[x + 2] = src[x];
    }
  }
  std::vector<std::uint8_t> buffer;
  if (!cv::imencode(".jpg", bgr, buffer, {cv::IMWRITE_JPEG_QUALITY, encoding.jpeg_quality})) {
    return std::nullopt;
  }
  m.color_jpeg.assign(buffer.begin(), buffer.end());
  const cv::Mat depth(h, w, CV_16UC1, const_cast<std::uint16_t*>(frame.depth.data()));
  buffer.clear();
  if (!cv::imencode(".png", depth, buffer, {cv::IMWRITE_PNG_COMPRESSION, encoding.png_compression})) {
    return std::nullopt;
  }
  m.depth_png.assign(buffer.begin(), buffer.end());
  return m;
}

std::optional<v1::RgbdFrame> EncodeRgbd(const RgbdFrame& frame, const Eigen::Isometry3d& laser_from_camera,
                                        const RgbdEncoding& encoding) {
  auto encoded = EncodeCamera(CameraReading{frame, laser_from_camera}, encoding);
  if (!encoded) return std::nullopt;
  return ToProto(*encoded);
}

v1::RgbdFrame ToProto(const EncodedCameraReading& frame) {
  v1::RgbdFrame m;
  m.set_stamp(frame.stamp);
  auto* k = m.mutable_intrinsics();
  k->set_width(static_cast<std::uint32_t>(std::max(frame.intrinsics.width, 0)));
  k->set_height(static_cast<std::uint32_t>(std::max(frame.intrinsics.height, 0)));
  k->set_fx(frame.intrinsics.fx);
  k->set_fy(frame.intrinsics.fy);
  k->set_cx(frame.intrinsics.cx);
  k->set_cy(frame.intrinsics.cy);
  m.set_depth_scale(frame.depth_scale);
  *m.mutable_laser_from_camera() = ToProto(frame.laser_from_camera);
  m.set_color_jpeg(frame.color_jpeg);
  m.set_depth_png(frame.depth_png);
  return m;
}

EncodedCameraReading EncodedFromProto(const v1::RgbdFrame& m) {
  EncodedCameraReading f;
  f.stamp = m.stamp();
  // Sizes beyond int are not images (DecodeRgbd refuses them too).
  f.intrinsics = {static_cast<int>(std::min<std::uint32_t>(m.intrinsics().width(), 1u << 30)),
                  static_cast<int>(std::min<std::uint32_t>(m.intrinsics().height(), 1u << 30)),
                  m.intrinsics().fx(), m.intrinsics().fy(), m.intrinsics().cx(), m.intrinsics().cy()};
  f.color_jpeg = m.color_jpeg();
  f.depth_png = m.depth_png();
  f.depth_scale = m.depth_scale();
  f.laser_from_camera = FromProto(m.laser_from_camera());
  return f;
}

v1::Event ToProto(const RobotEvent& event) {
  v1::Event e;
  e.set_stamp(event.stamp);
  e.set_severity(event.severity == EventSeverity::kCritical  ? v1::Event::CRITICAL
                 : event.severity == EventSeverity::kWarning ? v1::Event::WARNING
                                                             : v1::Event::INFO);
  e.set_code(event.code);
  e.set_text(event.text);
  return e;
}

RobotEvent FromProto(const v1::Event& e) {
  RobotEvent event;
  event.stamp = e.stamp();
  event.severity = e.severity() == v1::Event::CRITICAL  ? EventSeverity::kCritical
                   : e.severity() == v1::Event::WARNING ? EventSeverity::kWarning
                                                        : EventSeverity::kInfo;
  event.code = e.code();
  event.text = e.text();
  return event;
}

std::optional<RgbdFrame> DecodeRgbd(const v1::RgbdFrame& m) {
  const auto w = m.intrinsics().width(), h = m.intrinsics().height();
  if (w == 0 || h == 0 || w > 8192 || h > 8192 || m.color_jpeg().empty() || m.depth_png().empty()) {
    return std::nullopt;
  }
  try {
    const cv::Mat jpeg(1, static_cast<int>(m.color_jpeg().size()), CV_8UC1,
                       const_cast<char*>(m.color_jpeg().data()));
    const cv::Mat bgr = cv::imdecode(jpeg, cv::IMREAD_COLOR);
    const cv::Mat png(1, static_cast<int>(m.depth_png().size()), CV_8UC1,
                      const_cast<char*>(m.depth_png().data()));
    const cv::Mat depth = cv::imdecode(png, cv::IMREAD_UNCHANGED);
    if (bgr.empty() || depth.empty() || bgr.cols != static_cast<int>(w) || bgr.rows != static_cast<int>(h) ||
        depth.cols != bgr.cols || depth.rows != bgr.rows || depth.type() != CV_16UC1 ||
        bgr.type() != CV_8UC3) {
      return std::nullopt;
    }
    RgbdFrame f;
    f.stamp = m.stamp();
    f.intrinsics = {static_cast<int>(w), static_cast<int>(h), m.intrinsics().fx(), m.intrinsics().fy(),
                    m.intrinsics().cx(), m.intrinsics().cy()};
    f.depth_scale = m.depth_scale();
    f.rgb.resize(static_cast<std::size_t>(w) * h * 3);
    f.depth.resize(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < bgr.rows; ++y) {
      const auto* src = bgr.ptr<std::uint8_t>(y);
      auto* dst = f.rgb.data() + static_cast<std::size_t>(y) * w * 3;
      for (int x = 0; x < bgr.cols * 3; x += 3) {
        dst[x] = src[x + 2];
        dst[x + 1] = src[x + 1];
        dst[x + 2] = src[x];
      }
      const auto* d = depth.ptr<std::uint16_t>(y);
      std::copy(d, d + depth.cols, f.depth.data() + static_cast<std::size_t>(y) * w);
    }
    return f;
  } catch (const cv::Exception&) {
    return std::nullopt;  // corrupt image data
  }
}

}  // namespace classmate::net
