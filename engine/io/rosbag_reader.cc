#include "engine/io/rosbag_reader.h"

#include <bzlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace classmate::io {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpMessage = 0x02, kOpBagHeader = 0x03, kOpChunk = 0x05, kOpConnection = 0x07;

struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Little-endian cursor over a byte range; throws Malformed when it would run off the end.
class Cursor {
 public:
  Cursor(const std::uint8_t* begin, std::size_t size) : p_(begin), end_(begin + size) {}
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  const std::uint8_t* Take(std::size_t n) {
    if (n > left()) throw Malformed("record runs past the end of its buffer");
    const std::uint8_t* at = p_;
    p_ += n;
    return at;
  }
  template <typename T>
  T Read() {
    T value;
    std::memcpy(&value, Take(sizeof(T)), sizeof(T));
    return value;
  }
  std::string String() {
    const std::uint32_t n = Read<std::uint32_t>();
    const std::uint8_t* s = Take(n);
    return std::string(reinterpret_cast<const char*>(s), n);
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

using Fields = std::map<std::string, std::string>;

Fields ParseFields(Cursor c) {
  Fields fields;
  while (c.left() > 0) {
    const std::uint32_t n = c.Read<std::uint32_t>();
    const char* f = reinterpret_cast<const char*>(c.Take(n));
    const char* eq = static_cast<const char*>(std::memchr(f, '=', n));
    if (eq == nullptr) throw Malformed("header field without '='");
    fields[std::string(f, eq)] = std::string(eq + 1, f + n);
  }
  return fields;
}

template <typename T>
T FieldAs(const Fields& fields, const std::string& name) {
  const auto it = fields.find(name);
  if (it == fields.end() || it->second.size() != sizeof(T)) throw Malformed("missing field '" + name + "'");
  T value;
  std::memcpy(&value, it->second.data(), sizeof(T));
  return value;
}

double ReadStamp(Cursor* c) {
  const auto sec = c->Read<std::uint32_t>();
  const auto nsec = c->Read<std::uint32_t>();
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

double YawOf(double qx, double qy, double qz, double qw) {
  return std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
}

class BagParser {
 public:
  BagParser(const std::string& path, const ReadOptions& options) : path_(path), options_(options) {}

  void Fail(std::size_t offset, const std::string& what) {
    std::ostringstream m;
    m << path_ << ": byte " << offset << ": " << what;
    if (options_.strict) throw LogReadError(m.str());
    data_.warnings.push_back(m.str());
  }

  // Walks the records of a buffer (the file after its magic line, or one
  // decompressed chunk). `base` is the buffer's file offset for messages.
  void Records(const std::uint8_t* begin, std::size_t size, std::size_t base) {
    Cursor c(begin, size);
    while (c.left() > 0) {
      const std::size_t at = base + (size - c.left());
      try {
        const std::uint32_t header_len = c.Read<std::uint32_t>();
        const std::uint8_t* header = c.Take(header_len);
        const std::uint32_t data_len = c.Read<std::uint32_t>();
        const std::uint8_t* body = c.Take(data_len);
        Record(ParseFields(Cursor(header, header_len)), body, data_len, at);
      } catch (const Malformed& e) {
        Fail(at, std::string("damaged record: ") + e.what());
        return;  // record boundaries are lost after a damaged length
      }
    }
  }

  LogData Take() {
    data_.base_from_laser = BaseFromLaser();
    SortByStamp(&data_);
    return std::move(data_);
  }

 private:
  void Record(const Fields& fields, const std::uint8_t* body, std::uint32_t size, std::size_t at) {
    const auto op = FieldAs<std::uint8_t>(fields, "op");
    if (op == kOpChunk) {
      const auto it = fields.find("compression");
      const std::string compression = it == fields.end() ? "none" : it->second;
      const auto unpacked = FieldAs<std::uint32_t>(fields, "size");
      if (compression == "none") {
        Records(body, size, at);
      } else if (compression == "bz2") {
        std::vector<std::uint8_t> out(unpacked);
        unsigned int out_len = unpacked;
        const int rc = BZ2_bzBuffToBuffDecompress(
            reinterpret_cast<char*>(out.data()), &out_len,
            const_cast<char*>(reinterpret_cast<const char*>(body)), size, 0, 0);
        if (rc != BZ_OK) throw Malformed("bz2 chunk does not decompress (error " + std::to_string(rc) + ")");
        Records(out.data(), out_len, at);
      } else {
        throw Malformed("unsupported chunk compression '" + compression + "'");
      }
    } else if (op == kOpConnection) {
      const auto id = FieldAs<std::uint32_t>(fields, "conn");
      const Fields connection = ParseFields(Cursor(body, size));
      const auto type = connection.find("type");
      if (type != connection.end()) types_[id] = type->second;
      const auto topic = fields.find("topic");
      if (topic != fields.end()) topics_[id] = topic->second;
    } else if (op == kOpMessage) {
      const auto id = FieldAs<std::uint32_t>(fields, "conn");
      const auto type = types_.find(id);
      if (type == types_.end()) return;
      if (type->second == "sensor_msgs/LaserScan") {
        data_.scans.push_back(DecodeScan(Cursor(body, size), laser_frame_.empty() ? &laser_frame_ : nullptr));
      } else if (type->second == "nav_msgs/Odometry") {
        data_.odometry.push_back(DecodeOdometry(Cursor(body, size), base_frame_.empty() ? &base_frame_ : nullptr));
      } else if (type->second == "tf2_msgs/TFMessage" && topics_[id] == "/tf_static") {
        DecodeStaticTransforms(Cursor(body, size));
      }
    } else if (op == kOpBagHeader) {
      saw_header_ = true;
    }
    // Index data (0x04) and chunk info (0x06) only speed up random access.
  }

  // `frame_id`, if not null, receives the header's frame_id.
  static LaserScan DecodeScan(Cursor c, std::string* frame_id) {
    LaserScan s;
    c.Read<std::uint32_t>();  // seq
    s.stamp = ReadStamp(&c);
    const std::string frame = c.String();
    if (frame_id) *frame_id = frame;
    s.angle_min = c.Read<float>();
    s.angle_max = c.Read<float>();
    s.angle_increment = c.Read<float>();
    s.time_increment = c.Read<float>();
    s.scan_time = c.Read<float>();
    s.range_min = c.Read<float>();
    s.range_max = c.Read<float>();
    s.ranges.resize(c.Read<std::uint32_t>());
    std::memcpy(s.ranges.data(), c.Take(4 * s.ranges.size()), 4 * s.ranges.size());
    s.intensities.resize(c.Read<std::uint32_t>());
    std::memcpy(s.intensities.data(), c.Take(4 * s.intensities.size()), 4 * s.intensities.size());
    return s;
  }

  // `child_frame_id`, if not null, receives the base frame the pose is of.
  static OdometryReading DecodeOdometry(Cursor c, std::string* child_frame_id) {
    OdometryReading o;
    c.Read<std::uint32_t>();  // seq
    o.stamp = ReadStamp(&c);
    c.String();  // frame_id
    const std::string child = c.String();
    if (child_frame_id) *child_frame_id = child;
    double p[7];
    for (double& v : p) v = c.Read<double>();
    c.Take(36 * 8);  // pose covariance
    double t[6];
    for (double& v : t) v = c.Read<double>();
    c.Take(36 * 8);  // twist covariance
    o.odom_from_base = Rigid2(p[0], p[1], YawOf(p[3], p[4], p[5], p[6]));
    o.linear_velocity = t[0];
    o.angular_velocity = t[5];
    return o;
  }

  // tf2_msgs/TFMessage: geometry_msgs/TransformStamped[], each a header, the
  // child frame, translation (x, y, z) and rotation (x, y, z, w). Only the
  // planar part is kept: a 2D laser's mount is (x, y, yaw).
  void DecodeStaticTransforms(Cursor c) {
    const std::uint32_t n = c.Read<std::uint32_t>();
    for (std::uint32_t i = 0; i < n; ++i) {
      c.Read<std::uint32_t>();  // seq
      ReadStamp(&c);
      StaticTransform t;
      t.parent = c.String();
      const std::string child = c.String();
      double v[7];
      for (double& x : v) x = c.Read<double>();
      t.parent_from_child = Rigid2(v[0], v[1], YawOf(v[3], v[4], v[5], v[6]));
      static_transforms_[child] = t;
    }
  }

  // base_from_laser from the static transforms, walking up from the scans'
  // frame to the odometry's child frame; identity when they do not connect.
  Rigid2 BaseFromLaser() const {
    const std::string base = base_frame_.empty() ? "base_link" : base_frame_;
    std::string frame = laser_frame_;
    Rigid2 frame_from_laser;
    for (int hops = 0; hops < 16 && frame != base; ++hops) {  // a bound: tf trees are shallow, cycles are not trees
      const auto it = static_transforms_.find(frame);
      if (it == static_transforms_.end()) return Rigid2();
      frame_from_laser = it->second.parent_from_child * frame_from_laser;
      frame = it->second.parent;
    }
    return frame == base ? frame_from_laser : Rigid2();
  }

 public:
  bool saw_header_ = false;

 private:
  std::string path_;
  ReadOptions options_;
  std::map<std::uint32_t, std::string> types_, topics_;
  struct StaticTransform {
    std::string parent;
    Rigid2 parent_from_child;
  };
  std::map<std::string, StaticTransform> static_transforms_;  // by child frame
  std::string laser_frame_, base_frame_;                      // of the first scan and odometry message
  LogData data_;
};

}  // namespace

LogData ReadRosBag(const std::string& path, const ReadOptions& options) {
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw LogReadError(path + ": cannot open file");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, file.tellg())));
  file.seekg(0);
  file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw LogReadError(path + ": cannot read file");
  const std::size_t magic = sizeof(kMagic) - 1;
  if (bytes.size() < magic || std::memcmp(bytes.data(), kMagic, magic) != 0) {
    throw LogReadError(path + ": not a ROS bag 2.0 file");
  }
  BagParser parser(path, options);
  parser.Records(bytes.data() + magic, bytes.size() - magic, magic);
  if (!parser.saw_header_) throw LogReadError(path + ": bag has no header record");
  LogData data = parser.Take();
  if (data.scans.empty()) throw LogReadError(path + ": no sensor_msgs/LaserScan messages in bag");
  return data;
}

namespace {

void PutU32(std::string* out, std::uint32_t v) { out->append(reinterpret_cast<const char*>(&v), 4); }
template <typename T>
void Put(std::string* out, T v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void PutField(std::string* header, const std::string& name, const std::string& value) {
  PutU32(header, static_cast<std::uint32_t>(name.size() + 1 + value.size()));
  *header += name + "=" + value;
}
template <typename T>
std::string Bytes(T v) {
  return std::string(reinterpret_cast<const char*>(&v), sizeof(T));
}
void PutRecord(std::string* out, const std::string& header, const std::string& data) {
  PutU32(out, static_cast<std::uint32_t>(header.size()));
  *out += header;
  PutU32(out, static_cast<std::uint32_t>(data.size()));
  *out += data;
}
void PutStamp(std::string* out, double stamp) {
  const double sec = std::floor(stamp);
  PutU32(out, static_cast<std::uint32_t>(sec));
  PutU32(out, static_cast<std::uint32_t>(std::llround((stamp - sec) * 1e9)));
}
std::string Connection(std::uint32_t id, const std::string& topic, const std::string& type) {
  std::string header, data;
  PutField(&header, "op", Bytes(kOpConnection));
  PutField(&header, "conn", Bytes(id));
  PutField(&header, "topic", topic);
  PutField(&data, "topic", topic);
  PutField(&data, "type", type);
  PutField(&data, "md5sum", "*");
  std::string record;
  PutRecord(&record, header, data);
  return record;
}
std::string Message(std::uint32_t id, double stamp, const std::string& data) {
  std::string header, time;
  PutStamp(&time, stamp);
  PutField(&header, "op", Bytes(kOpMessage));
  PutField(&header, "conn", Bytes(id));
  PutField(&header, "time", time);
  std::string record;
  PutRecord(&record, header, data);
  return record;
}

}  // namespace

void WriteRosBag(const LogData& data, const std::string& path) {
  std::vector<std::string> messages;
  {
    // /tf_static first, as recorders write it: base_link -> laser.
    std::string m;
    PutU32(&m, 1);  // one transform
    PutU32(&m, 0);
    PutStamp(&m, data.scans.empty() ? 0.0 : data.scans.front().stamp);
    PutU32(&m, 9);
    m += "base_link";
    PutU32(&m, 5);
    m += "laser";
    const Rigid2& t = data.base_from_laser;
    for (double v : {t.x, t.y, 0.0, 0.0, 0.0, std::sin(t.theta / 2), std::cos(t.theta / 2)}) Put(&m, v);
    messages.push_back(Message(2, data.scans.empty() ? 0.0 : data.scans.front().stamp, m));
  }
  for (const LaserScan& s : data.scans) {
    std::string m;
    PutU32(&m, 0);
    PutStamp(&m, s.stamp);
    PutU32(&m, 5);
    m += "laser";
    for (float v : {s.angle_min, s.angle_max, s.angle_increment, s.time_increment, s.scan_time,
                    s.range_min, s.range_max}) {
      Put(&m, v);
    }
    PutU32(&m, static_cast<std::uint32_t>(s.ranges.size()));
    for (float r : s.ranges) Put(&m, r);
    PutU32(&m, static_cast<std::uint32_t>(s.intensities.size()));
    for (float r : s.intensities) Put(&m, r);
    messages.push_back(Message(0, s.stamp, m));
  }
  for (const OdometryReading& o : data.odometry) {
    std::string m;
    PutU32(&m, 0);
    PutStamp(&m, o.stamp);
    PutU32(&m, 4);
    m += "odom";
    PutU32(&m, 9);
    m += "base_link";
    const double t = o.odom_from_base.theta;
    for (double v : {o.odom_from_base.x, o.odom_from_base.y, 0.0, 0.0, 0.0, std::sin(t / 2), std::cos(t / 2)}) {
      Put(&m, v);
    }
    m.append(36 * 8, '\0');
    for (double v : {o.linear_velocity, 0.0, 0.0, 0.0, 0.0, o.angular_velocity}) Put(&m, v);
    m.append(36 * 8, '\0');
    messages.push_back(Message(1, o.stamp, m));
  }
  std::string out = kMagic;
  std::string header;
  PutField(&header, "op", Bytes(kOpBagHeader));
  PutField(&header, "index_pos", Bytes(std::uint64_t{0}));
  PutField(&header, "conn_count", Bytes(std::uint32_t{3}));
  PutField(&header, "chunk_count", Bytes(std::uint32_t{1}));
  PutRecord(&out, header, std::string(16, ' '));
  // Small uncompressed chunks of four messages, the connections in the first.
  for (std::size_t first = 0; first < messages.size(); first += 4) {
    std::string chunk = first == 0 ? Connection(0, "/scan", "sensor_msgs/LaserScan") +
                                         Connection(1, "/odom", "nav_msgs/Odometry") +
                                         Connection(2, "/tf_static", "tf2_msgs/TFMessage")
                                   : std::string();
    for (std::size_t k = first; k < messages.size() && k < first + 4; ++k) chunk += messages[k];
    std::string chunk_header;
    PutField(&chunk_header, "op", Bytes(kOpChunk));
    PutField(&chunk_header, "compression", "none");
    PutField(&chunk_header, "size", Bytes(static_cast<std::uint32_t>(chunk.size())));
    PutRecord(&out, chunk_header, chunk);
  }
  std::ofstream file(path, std::ios::binary);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!file) throw LogReadError(path + ": cannot write bag");
}

}  // namespace classmate::io
