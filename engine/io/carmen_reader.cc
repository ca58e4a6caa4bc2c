#include "engine/io/carmen_reader.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <vector>

namespace classmate::io {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct LaserGeometry {
  bool known = false;
  float angle_min = 0.0f;
  float angle_max = 0.0f;
  float angle_increment = 0.0f;
  float range_max = 80.0f;
};

bool ParseDouble(const std::string& token, double* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size() && std::isfinite(*value);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  std::string t;
  while (in >> t) tokens.push_back(t);
  return tokens;
}

// "# laser: angle_min -1.57 angle_max 1.57 angle_increment 0.0175 range_max 80.00"
void ParseHeader(const std::string& line, LaserGeometry* geometry) {
  if (line.find("laser:") == std::string::npos) return;
  const std::vector<std::string> t = Split(line);
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (!ParseDouble(t[i + 1], &v)) continue;
    if (t[i] == "angle_min") geometry->angle_min = static_cast<float>(v), geometry->known = true;
    if (t[i] == "angle_max") geometry->angle_max = static_cast<float>(v);
    if (t[i] == "angle_increment") geometry->angle_increment = static_cast<float>(v);
    if (t[i] == "range_max") geometry->range_max = static_cast<float>(v);
  }
}

class Parser {
 public:
  Parser(const std::string& name, const ReadOptions& options) : name_(name), options_(options) {}

  void Line(const std::string& raw, int line_number) {
    std::string line = raw;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) return;
    if (line[0] == '#') {
      ParseHeader(line, &geometry_);
      return;
    }
    const std::vector<std::string> t = Split(line);
    if (t.empty()) return;
    if (t[0] == "ODOM") {
      ParseOdom(t, line_number);
    } else if (t[0] == "FLASER") {
      ParseFlaser(t, line_number);
    }
  }

  void Fail(int line_number, const std::string& what) {
    std::ostringstream m;
    m << name_ << ":" << line_number << ": " << what;
    if (options_.strict) throw LogReadError(m.str());
    data_.warnings.push_back(m.str());
  }

  LogData Take() {
    SortByStamp(&data_);
    return std::move(data_);
  }

 private:
  void ParseOdom(const std::vector<std::string>& t, int line_number) {
    // ODOM x y theta tv rv accel timestamp host logger_timestamp
    if (t.size() < 8) return Fail(line_number, "truncated ODOM line");
    double v[7];
    for (int i = 0; i < 7; ++i) {
      if (!ParseDouble(t[static_cast<std::size_t>(i + 1)], &v[i])) {
        return Fail(line_number, "garbled ODOM field '" + t[static_cast<std::size_t>(i + 1)] + "'");
      }
    }
    OdometryReading odom;
    odom.odom_from_base = Rigid2(v[0], v[1], v[2]);
    odom.linear_velocity = v[3];
    odom.angular_velocity = v[4];
    odom.stamp = v[6];
    data_.odometry.push_back(odom);
  }

  void ParseFlaser(const std::vector<std::string>& t, int line_number) {
    double count = 0.0;
    if (t.size() < 2 || !ParseDouble(t[1], &count) || count < 1 || count > 100000 ||
        count != std::floor(count)) {
      return Fail(line_number, "garbled FLASER beam count");
    }
    const std::size_t n = static_cast<std::size_t>(count);
    // n ranges, 6 pose fields, timestamp (host and logger timestamp optional).
    if (t.size() < 2 + n + 7) return Fail(line_number, "truncated FLASER line");
    LaserScan scan;
    scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double r = 0.0;
      if (!ParseDouble(t[2 + i], &r)) return Fail(line_number, "garbled FLASER range '" + t[2 + i] + "'");
      scan.ranges[i] = static_cast<float>(r);
    }
    double pose[6];
    for (std::size_t i = 0; i < 6; ++i) {
      if (!ParseDouble(t[2 + n + i], &pose[i])) return Fail(line_number, "garbled FLASER pose field");
    }
    if (!ParseDouble(t[2 + n + 6], &scan.stamp)) return Fail(line_number, "garbled FLASER timestamp");
    if (geometry_.known && geometry_.angle_increment > 0.0f) {
      scan.angle_min = geometry_.angle_min;
      scan.angle_increment = geometry_.angle_increment;
    } else {
      scan.angle_min = static_cast<float>(-kPi / 2);
      scan.angle_increment = n > 1 ? static_cast<float>(kPi / static_cast<double>(n - 1)) : 0.0f;
    }
    scan.angle_max = scan.angle_min + static_cast<float>(n - 1) * scan.angle_increment;
    if (geometry_.known) scan.angle_max = geometry_.angle_max;
    scan.range_min = 0.0f;
    scan.range_max = geometry_.range_max;
    // CARMEN marks "no return" with a value at or beyond the maximum range.
    for (float& r : scan.ranges) {
      if (r >= scan.range_max) r = LaserScan::kNoReturn;
      if (r <= 0.0f) r = std::numeric_limits<float>::quiet_NaN();
    }
    data_.scans.push_back(std::move(scan));
  }

  std::string name_;
  ReadOptions options_;
  LaserGeometry geometry_;
  LogData data_;
};

void CheckNotEmpty(const LogData& data, const std::string& name) {
  if (data.scans.empty()) throw LogReadError(name + ": no laser scans (FLASER lines) in log");
}

}  // namespace

LogData ParseCarmenLog(std::istream& in, const std::string& name, const ReadOptions& options) {
  Parser parser(name, options);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) parser.Line(line, ++line_number);
  LogData data = parser.Take();
  CheckNotEmpty(data, name);
  return data;
}

LogData ReadCarmenLog(const std::string& path, const ReadOptions& options) {
  gzFile file = gzopen(path.c_str(), "rb");  // reads plain text transparently
  if (file == nullptr) throw LogReadError(path + ": cannot open file");
  gzbuffer(file, 1 << 17);
  Parser parser(path, options);
  std::vector<char> buffer(1 << 16);
  std::string line;
  int line_number = 0;
  try {
    for (;;) {
      char* got = gzgets(file, buffer.data(), static_cast<int>(buffer.size()));
      if (got == nullptr) {
        int error = Z_OK;
        const char* message = gzerror(file, &error);
        if (error != Z_OK && error != Z_STREAM_END) {
          if (!line.empty()) parser.Fail(line_number + 1, "truncated line at end of file");
          parser.Fail(line_number + 1, std::string("damaged compressed stream (") + message + ")");
          break;
        }
        if (!line.empty()) parser.Line(line, ++line_number);
        break;
      }
      line += got;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        parser.Line(line, ++line_number);
        line.clear();
      }
    }
  } catch (...) {
    gzclose(file);
    throw;
  }
  gzclose(file);
  if (line_number == 0) throw LogReadError(path + ": empty or unreadable log");
  LogData data = parser.Take();
  CheckNotEmpty(data, path);
  return data;
}

void WriteCarmenLog(const LogData& data, std::ostream& out) {
  out << std::fixed;
  if (!data.scans.empty()) {
    const LaserScan& s = data.scans.front();
    out << std::setprecision(6) << "# laser: angle_min " << s.angle_min << " angle_max " << s.angle_max
        << " angle_increment " << s.angle_increment << std::setprecision(2) << " range_max "
        << s.range_max << "\n";
  }
  std::size_t o = 0;
  Rigid2 last_odom;
  for (const LaserScan& s : data.scans) {
    while (o < data.odometry.size() && data.odometry[o].stamp <= s.stamp) {
      const OdometryReading& r = data.odometry[o++];
      last_odom = r.odom_from_base;
      out << std::setprecision(6) << "ODOM " << r.odom_from_base.x << " " << r.odom_from_base.y << " "
          << r.odom_from_base.theta << " " << r.linear_velocity << " " << r.angular_velocity << " 0 "
          << r.stamp << " log " << r.stamp << "\n";
    }
    out << "FLASER " << s.ranges.size() << std::setprecision(3);
    for (float r : s.ranges) out << " " << (std::isfinite(r) ? r : s.range_max);
    out << std::setprecision(6);
    for (int k = 0; k < 2; ++k) out << " " << last_odom.x << " " << last_odom.y << " " << last_odom.theta;
    out << " " << s.stamp << " log " << s.stamp << "\n";
  }
  for (; o < data.odometry.size(); ++o) {
    const OdometryReading& r = data.odometry[o];
    out << std::setprecision(6) << "ODOM " << r.odom_from_base.x << " " << r.odom_from_base.y << " "
        << r.odom_from_base.theta << " " << r.linear_velocity << " " << r.angular_velocity << " 0 "
        << r.stamp << " log " << r.stamp << "\n";
  }
}

}  // namespace classmate::io
