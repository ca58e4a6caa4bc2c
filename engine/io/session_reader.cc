#include "engine/io/session_reader.h"

#include <nlohmann/json.hpp>

#include "engine/io/session_codec.h"

namespace classmate::io {

SessionReader::SessionReader(const std::string& path) : file_(path, kSessionFile) {
  if (!file_.Next(&chunk_)) file_.Fail(file_.position(), "truncated: no META chunk");
  if (chunk_.type != static_cast<std::uint32_t>(SessionChunk::kMeta)) {
    file_.Fail(chunk_.offset, "the first chunk is not META");
  }
  meta_json_.assign(chunk_.payload.begin(), chunk_.payload.end());
  ParseMeta(chunk_.offset);
}

std::optional<Eigen::Isometry3d> BaseFromCamera(const SessionMeta& meta) {
  if (!meta.laser_from_camera) return std::nullopt;
  return Lift(meta.base_from_laser.value_or(Rigid2()), meta.lidar_height.value_or(0.0)) * *meta.laser_from_camera;
}

void SessionReader::ParseMeta(std::uint64_t offset) {
  using nlohmann::json;
  // contains() and at() rather than find() and value(): GCC's
  // -Wnull-dereference sees through nlohmann's iterators and warns where
  // nothing can be null.
  try {
    const json j = json::parse(meta_json_);
    if (!j.contains("format") || j.at("format") != kSessionFormatName) {
      file_.Fail(offset, "META is not a classmate-session");
    }
    if (j.contains("source")) meta_.source = j.at("source").get<std::string>();
    if (j.contains("world") && j.at("world").contains("file")) {
      meta_.world_file = j.at("world").at("file").get<std::string>();
    }
    if (j.contains("lidar")) {
      const json& lidar = j.at("lidar");
      if (lidar.contains("base_from_laser")) {
        const json& m = lidar.at("base_from_laser");
        if (!m.is_array() || m.size() != 3) {
          file_.Fail(offset, "corrupt META chunk: lidar.base_from_laser is not [x, y, yaw]");
        }
        meta_.base_from_laser = Rigid2(m.at(0).get<double>(), m.at(1).get<double>(), m.at(2).get<double>());
      }
      if (lidar.contains("height")) meta_.lidar_height = lidar.at("height").get<double>();
    }
    if (j.contains("camera") && j.at("camera").contains("lidar_from_camera")) {
      const json& m = j.at("camera").at("lidar_from_camera");
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) t.linear()(r, c) = m.at("delta").at(r).at(c).get<double>();
        t.translation()(r) = m.at("epsilon").at(r).get<double>();
      }
      meta_.laser_from_camera = t;
    }
    // A live recording may have no object table.
    if (j.contains("objects")) {
      for (const json& o : j.at("objects")) {
        SessionObject obj;
        obj.id = o.at("id").get<int>();
        obj.name = o.at("name").get<std::string>();
        const int cls = o.at("class_id").get<int>();
        // The chunks carry classes as u8; what a class means is world::ObjectClass's business.
        if (cls < 0 || cls > 255) file_.Fail(offset, "corrupt META chunk: object class " + std::to_string(cls));
        obj.class_id = static_cast<std::uint8_t>(cls);
        obj.dynamic = o.at("dynamic").get<bool>();
        meta_.objects.push_back(obj);
      }
    }
  } catch (const json::exception& e) {
    file_.Fail(offset, std::string("corrupt META chunk: ") + e.what());
  }
}

bool SessionReader::Next(SessionRecord* rec) {
  if (ended_) return false;
  while (true) {
    if (!file_.Next(&chunk_)) file_.Fail(chunk_.offset, "truncated: the END chunk is missing");
    rec->offset = chunk_.offset;
    ByteReader r(chunk_.payload.data(), chunk_.payload.size());
    bool ok = true;
    switch (static_cast<SessionChunk>(chunk_.type)) {
      case SessionChunk::kState: ok = DecodeState(&r, &rec->state); break;
      case SessionChunk::kOdom: ok = DecodeOdometry(&r, &rec->odometry); break;
      case SessionChunk::kScan: ok = DecodeScan(&r, &rec->scan, &rec->scan_truth, &rec->has_truth); break;
      case SessionChunk::kRgbd: ok = DecodeRgbd(&r, &rec->frame, &rec->frame_truth, &rec->has_truth); break;
      case SessionChunk::kCommand: ok = DecodeCommand(&r, &rec->command); break;
      case SessionChunk::kEnd:
        ended_ = true;
        if (file_.position() != file_.size()) {
          file_.Fail(file_.position(),
                     std::to_string(file_.size() - file_.position()) + " unexpected bytes after the END chunk");
        }
        return false;
      case SessionChunk::kMeta: file_.Fail(chunk_.offset, "a second META chunk");
      default: continue;  // unknown chunk types are skipped (forward compatibility)
    }
    if (!ok) file_.Fail(chunk_.offset, "corrupt chunk '" + FourCcName(chunk_.type) + "': malformed payload");
    rec->type = static_cast<SessionChunk>(chunk_.type);
    return true;
  }
}

}  // namespace classmate::io
