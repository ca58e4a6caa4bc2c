#include "net/console_messages.h"

#include <cmath>

#include <google/protobuf/unknown_field_set.h>

namespace classmate::net {

int UnknownMember(const v1::ConsoleMessage& message) {
  const auto& unknown = message.GetReflection()->GetUnknownFields(message);
  return unknown.field_count() > 0 ? unknown.field(0).number() : 0;
}

v1::SensorConfig DefaultSensorConfig() {
  v1::SensorConfig c;
  c.set_odometry(true);
  c.set_scans(true);
  c.set_rgbd(true);
  c.set_max_rgbd_rate_hz(0.0f);
  c.set_max_scan_rate_hz(0.0f);
  return c;
}

std::string ApplySensorConfig(const v1::SensorConfig& update, v1::SensorConfig* current) {
  const auto bad = [](bool has, float rate) { return has && !(std::isfinite(rate) && rate >= 0.0f); };
  if (bad(update.has_max_rgbd_rate_hz(), update.max_rgbd_rate_hz())) {
    return "SensorConfig.max_rgbd_rate_hz must be finite and >= 0 (0: no limit); nothing changed";
  }
  if (bad(update.has_max_scan_rate_hz(), update.max_scan_rate_hz())) {
    return "SensorConfig.max_scan_rate_hz must be finite and >= 0 (0: no limit); nothing changed";
  }
  current->MergeFrom(update);  // proto3 `optional`: only the fields update sets
  return {};
}

}  // namespace classmate::net
