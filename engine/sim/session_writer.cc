#include "engine/sim/session_writer.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

namespace classmate::sim {

std::string ChunkName(std::uint32_t type) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((type >> (8 * i)) & 0xFFu);
    s[static_cast<std::size_t>(i)] = (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

SessionWriter::SessionWriter(std::string path, const std::string& meta_json, int compression)
    : path_(std::move(path)), compression_(compression < 0 ? 0 : compression > 9 ? 9 : compression) {
  tmp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (!file_) {
    throw SessionError(path_ + ": cannot create " + tmp_path_ + ": " + std::strerror(errno));
  }
  ByteWriter header;
  for (const char c : kSessionMagic) header.Put(c);
  header.Put(kSessionVersion);
  header.Put(std::uint32_t{0});
  if (std::fwrite(header.bytes().data(), 1, header.bytes().size(), file_) != header.bytes().size()) {
    Fail("cannot write the header");
  }
  bytes_ = header.bytes().size();
  ByteWriter meta;
  meta.bytes().assign(meta_json.begin(), meta_json.end());
  WriteChunk(ChunkType::kMeta, meta, false);
}

SessionWriter::~SessionWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_path_.c_str());
  }
}

void SessionWriter::Fail(const std::string& what) {
  const std::string reason = std::strerror(errno);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_path_.c_str());
  throw SessionError(path_ + ": " + what + ": " + reason);
}

void SessionWriter::WriteChunk(ChunkType type, ByteWriter& payload, bool compress) {
  if (!file_) throw SessionError(path_ + ": the session is already finished or failed");
  const std::vector<std::uint8_t>& raw = payload.bytes();
  const std::vector<std::uint8_t>* stored = &raw;
  std::vector<std::uint8_t> deflated;
  std::uint32_t flags = 0;
  if (compress && compression_ > 0 && !raw.empty()) {
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    deflated.resize(size);
    if (compress2(deflated.data(), &size, raw.data(), static_cast<uLong>(raw.size()), compression_) == Z_OK &&
        size < raw.size()) {
      deflated.resize(size);
      stored = &deflated;
      flags |= kChunkCompressed;
    }
  }
  ByteWriter h;
  h.Put(static_cast<std::uint32_t>(type));
  h.Put(flags);
  h.Put(static_cast<std::uint64_t>(stored->size()));
  h.Put(static_cast<std::uint64_t>(raw.size()));
  h.Put(static_cast<std::uint32_t>(crc32(0L, stored->data(), static_cast<uInt>(stored->size()))));
  if (std::fwrite(h.bytes().data(), 1, h.bytes().size(), file_) != h.bytes().size() ||
      std::fwrite(stored->data(), 1, stored->size(), file_) != stored->size()) {
    Fail("write failed");
  }
  bytes_ += h.bytes().size() + stored->size();
  ++counts_[ChunkName(static_cast<std::uint32_t>(type))];
}

void SessionWriter::OnState(const WorldState& state) {
  scratch_.bytes().clear();
  EncodeState(state, &scratch_);
  last_stamp_ = state.stamp;
  WriteChunk(ChunkType::kState, scratch_, false);
}

void SessionWriter::OnOdometry(const OdometryReading& odom) {
  scratch_.bytes().clear();
  EncodeOdometry(odom, &scratch_);
  last_stamp_ = odom.stamp;
  WriteChunk(ChunkType::kOdom, scratch_, false);
}

void SessionWriter::OnScan(const LaserScan& scan, const ScanTruth& truth) {
  scratch_.bytes().clear();
  EncodeScan(scan, &truth, &scratch_);
  last_stamp_ = scan.stamp;
  WriteChunk(ChunkType::kScan, scratch_, true);
}

void SessionWriter::OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) {
  scratch_.bytes().clear();
  EncodeRgbd(frame, &truth, &scratch_);
  last_stamp_ = frame.stamp;
  WriteChunk(ChunkType::kRgbd, scratch_, true);
}

void SessionWriter::WriteScan(const LaserScan& scan) {
  scratch_.bytes().clear();
  EncodeScan(scan, nullptr, &scratch_);
  last_stamp_ = scan.stamp;
  WriteChunk(ChunkType::kScan, scratch_, true);
}

void SessionWriter::WriteRgbd(const RgbdFrame& frame) {
  scratch_.bytes().clear();
  EncodeRgbd(frame, nullptr, &scratch_);
  last_stamp_ = frame.stamp;
  WriteChunk(ChunkType::kRgbd, scratch_, true);
}

void SessionWriter::WriteCommand(const VelocityCommand& command) {
  scratch_.bytes().clear();
  EncodeCommand(command, &scratch_);
  WriteChunk(ChunkType::kCommand, scratch_, false);
}

void SessionWriter::Finish() {
  ByteWriter end;
  end.Put(last_stamp_);
  std::uint64_t total = 0;
  for (const auto& [name, n] : counts_) total += n;
  end.Put(total);  // chunks before END, META included
  WriteChunk(ChunkType::kEnd, end, false);
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) Fail("cannot flush");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    std::remove(tmp_path_.c_str());
    throw SessionError(path_ + ": cannot close: " + std::strerror(errno));
  }
  file_ = nullptr;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    throw SessionError(path_ + ": cannot rename " + tmp_path_ + " into place: " + reason);
  }
}

std::string SessionMetaJson(const world::World& world, const SimConfig& c, const std::string& source) {
  using nlohmann::json;
  json j;
  j["format"] = "classmate-session";
  j["version"] = kSessionVersion;
  j["source"] = source;
  j["world"] = {{"name", world.name}, {"file", world.source_path}};
  j["seed"] = c.seed;
  j["robot"] = {{"wheel_radius", c.base.wheel_radius},
                {"wheelbase", c.base.wheelbase},
                {"left_wheel_radius_error", c.base.left_wheel_radius_error},
                {"right_wheel_radius_error", c.base.right_wheel_radius_error},
                {"wheelbase_error", c.base.wheelbase_error},
                {"max_linear_speed", c.base.max_linear_speed},
                {"max_angular_speed", c.base.max_angular_speed},
                {"max_linear_accel", c.base.max_linear_accel},
                {"max_angular_accel", c.base.max_angular_accel},
                {"max_linear_decel", c.base.max_linear_decel},
                {"max_angular_decel", c.base.max_angular_decel},
                {"command_latency", c.base.command_latency},
                {"footprint_radius", c.base.footprint_radius},
                {"start", {world.robot_start.x, world.robot_start.y, world.robot_start.theta}}};
  j["odometry"] = {{"rate_hz", c.odometry_rate_hz},
                   {"wheel_travel_noise", c.odometry.wheel_travel_noise},
                   {"ticks_per_revolution", c.odometry.ticks_per_revolution}};
  const LidarProfile& l = c.lidar;
  j["lidar"] = {{"enabled", c.lidar_enabled}, {"profile", l.name}, {"beams", l.beams},
                {"rate_hz", l.rate_hz}, {"range_min", l.range_min}, {"range_max", l.range_max},
                {"range_noise_stddev", l.range_noise_stddev},
                {"range_noise_proportional", l.range_noise_proportional},
                {"short_return_probability", l.short_return_probability},
                {"short_return_lambda", l.short_return_lambda},
                {"glass_failure_probability", l.glass_failure_probability},
                {"dark_failure_probability", l.dark_failure_probability},
                {"opaque_failure_probability", l.opaque_failure_probability},
                {"random_return_probability", l.random_return_probability},
                {"height", c.lidar_height},
                {"base_from_laser", {c.base_from_laser.x, c.base_from_laser.y, c.base_from_laser.theta}}};
  const CameraProfile& k = c.camera;
  const CameraIntrinsics in = k.Intrinsics();
  const Eigen::Isometry3d lc = c.camera_mount.LidarFromCamera();
  json delta = json::array();
  for (int r = 0; r < 3; ++r) delta.push_back({lc.linear()(r, 0), lc.linear()(r, 1), lc.linear()(r, 2)});
  j["camera"] = {{"enabled", c.camera_enabled}, {"profile", k.name}, {"width", k.width},
                 {"height", k.height}, {"rate_hz", k.rate_hz}, {"hfov_deg", k.hfov_deg},
                 {"vfov_deg", k.vfov_deg}, {"depth_min", k.depth_min}, {"depth_max", k.depth_max},
                 {"depth_noise_coefficient", k.depth_noise_coefficient},
                 {"fx", in.fx}, {"fy", in.fy}, {"cx", in.cx}, {"cy", in.cy},
                 {"lidar_from_camera", {{"delta", delta},
                                        {"epsilon", {lc.translation().x(), lc.translation().y(), lc.translation().z()}}}}};
  json objects = json::array();
  for (const world::Object& o : world.objects) {
    objects.push_back({{"id", o.id}, {"name", o.name}, {"class", world::ToString(o.cls)},
                       {"class_id", static_cast<int>(o.cls)}, {"dynamic", o.dynamic}});
  }
  j["objects"] = objects;
  return j.dump(1);
}

}  // namespace classmate::sim
