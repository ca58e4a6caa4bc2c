#pragma once
// Conversions between the wire messages (classmate.v1) and the engine's plain
// sensor types. Images travel compressed: colour as JPEG, depth as 16-bit PNG.

#include <Eigen/Geometry>
#include <optional>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "net/proto/classmate.pb.h"
#include "net/robot_backend.h"

namespace classmate::net {

v1::Pose2 ToProto(const Rigid2& pose);
Rigid2 FromProto(const v1::Pose2& pose);

v1::Odometry ToProto(const OdometryReading& odometry);
OdometryReading FromProto(const v1::Odometry& odometry);

v1::LaserScan ToProto(const LaserScan& scan, const Rigid2& base_from_laser);
/// Returns nullopt when the message is inconsistent (intensities of the wrong
/// length, non-positive increment with more than one beam).
std::optional<LaserScan> FromProto(const v1::LaserScan& scan);

struct RgbdEncoding {
  int jpeg_quality = 85;    ///< 0..100
  int png_compression = 1;  ///< 0..9; 1 is fast and already halves typical depth images
};

/// Compresses a frame. Returns nullopt if the frame's buffers do not match its
/// intrinsics or encoding fails.
std::optional<EncodedCameraReading> EncodeCamera(const CameraReading& reading, const RgbdEncoding& encoding = {});
std::optional<v1::RgbdFrame> EncodeRgbd(const RgbdFrame& frame, const Eigen::Isometry3d& laser_from_camera,
                                        const RgbdEncoding& encoding = {});
/// A compressed frame as the wire message, and back (the images are not decoded).
v1::RgbdFrame ToProto(const EncodedCameraReading& frame);
EncodedCameraReading EncodedFromProto(const v1::RgbdFrame& frame);

v1::Event ToProto(const RobotEvent& event);
RobotEvent FromProto(const v1::Event& event);
/// Decompresses a frame. Returns nullopt if either image is corrupt or its size
/// differs from the intrinsics.
std::optional<RgbdFrame> DecodeRgbd(const v1::RgbdFrame& message);

v1::Transform3 ToProto(const Eigen::Isometry3d& transform);
Eigen::Isometry3d FromProto(const v1::Transform3& transform);

}  // namespace classmate::net
