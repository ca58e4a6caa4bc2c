#include "engine/io/log_data.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "engine/io/carmen_reader.h"
#include "engine/io/rosbag_reader.h"
#include "engine/io/session_format.h"
#include "engine/io/session_log.h"

namespace classmate::io {

namespace {

double Round(double v, double unit) { return std::round(v / unit) * unit; }
float RoundF(float v, double unit) { return std::isfinite(v) ? static_cast<float>(Round(v, unit)) : v; }

LogData Canonical(LogData data) {
  Canonicalize(&data);
  return data;
}

}  // namespace

void SortByStamp(LogData* data) {
  auto by_stamp = [](const auto& a, const auto& b) { return a.stamp < b.stamp; };
  std::stable_sort(data->scans.begin(), data->scans.end(), by_stamp);
  std::stable_sort(data->odometry.begin(), data->odometry.end(), by_stamp);
  std::stable_sort(data->ground_truth.begin(), data->ground_truth.end(), by_stamp);
}

void Canonicalize(LogData* data) {
  for (LaserScan& s : data->scans) {
    s.angle_min = RoundF(s.angle_min, 1e-6);
    s.angle_max = RoundF(s.angle_max, 1e-6);
    s.angle_increment = RoundF(s.angle_increment, 1e-6);
    for (float& r : s.ranges) r = RoundF(r, 1e-3);
  }
  for (OdometryReading& o : data->odometry) {
    o.odom_from_base = Rigid2(Round(o.odom_from_base.x, 1e-6), Round(o.odom_from_base.y, 1e-6),
                              Round(o.odom_from_base.theta, 1e-6));
    o.linear_velocity = Round(o.linear_velocity, 1e-6);
    o.angular_velocity = Round(o.angular_velocity, 1e-6);
  }
}

LogData ReadLog(const std::string& path, const ReadOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw LogReadError(path + ": cannot open file");
  char head[13] = {};
  file.read(head, sizeof(head));
  if (file.gcount() == 0) throw LogReadError(path + ": empty log");
  if (file.gcount() == sizeof(head) && std::memcmp(head, "#ROSBAG V2.0\n", sizeof(head)) == 0) {
    return Canonical(ReadRosBag(path, options));
  }
  if (file.gcount() >= 8 && std::memcmp(head, kSessionFile.magic, sizeof(kSessionFile.magic)) == 0) {
    return Canonical(ReadSessionLog(path, options));
  }
  return Canonical(ReadCarmenLog(path, options));
}

}  // namespace classmate::io
