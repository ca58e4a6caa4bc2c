#include "engine/sim/session_reader.h"

#include <zlib.h>

#include <cstring>
#include <nlohmann/json.hpp>

namespace classmate::sim {

void SessionReader::Fail(std::uint64_t offset, const std::string& problem) const {
  throw SessionError(path_ + ": byte " + std::to_string(offset) + ": " + problem);
}

SessionReader::SessionReader(const std::string& path) : path_(path) {
  in_.open(path, std::ios::binary);
  if (!in_) throw SessionError(path + ": cannot open the session file");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  char header[kFileHeaderSize];
  if (size_ < kFileHeaderSize || !in_.read(header, kFileHeaderSize)) {
    Fail(0, "truncated: shorter than the 16-byte session header");
  }
  if (std::memcmp(header, kSessionMagic, sizeof(kSessionMagic)) != 0) {
    Fail(0, "not a Classmate session file (bad magic)");
  }
  std::memcpy(&version_, header + 8, 4);
  if (version_ != kSessionVersion) {
    Fail(8, "unsupported session format version " + std::to_string(version_) + " (this build reads " +
                std::to_string(kSessionVersion) + ")");
  }
  pos_ = kFileHeaderSize;
  std::uint32_t type = 0;
  std::uint64_t offset = 0;
  if (!ReadChunk(&type, &raw_, &offset)) Fail(pos_, "truncated: no META chunk");
  if (type != static_cast<std::uint32_t>(ChunkType::kMeta)) Fail(offset, "the first chunk is not META");
  meta_json_.assign(raw_.begin(), raw_.end());
  try {
    const auto j = nlohmann::json::parse(meta_json_);
    const auto format = j.find("format");
    if (format == j.end() || *format != "classmate-session") Fail(offset, "META is not a classmate-session");
    // A live recording may have no object table.
    const auto table = j.find("objects");
    const auto n = table == j.end() ? 0 : table->size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& o = (*table)[i];
      world::Object obj;
      obj.id = o.at("id").get<int>();
      obj.name = o.at("name").get<std::string>();
      const int cls = o.at("class_id").get<int>();
      if (cls < 0 || cls > static_cast<int>(world::ObjectClass::kOther)) {
        Fail(offset, "corrupt META chunk: object class " + std::to_string(cls));
      }
      obj.cls = static_cast<world::ObjectClass>(cls);
      obj.dynamic = o.at("dynamic").get<bool>();
      objects_.push_back(obj);
    }
  } catch (const nlohmann::json::exception& e) {
    Fail(offset, std::string("corrupt META chunk: ") + e.what());
  }
}

bool SessionReader::ReadChunk(std::uint32_t* type, std::vector<std::uint8_t>* payload,
                              std::uint64_t* offset) {
  *offset = pos_;
  if (pos_ == size_) return false;
  if (size_ - pos_ < kChunkHeaderSize) {
    Fail(pos_, "truncated: " + std::to_string(size_ - pos_) + " bytes left, a chunk header needs " +
                   std::to_string(kChunkHeaderSize));
  }
  std::uint8_t h[kChunkHeaderSize];
  in_.read(reinterpret_cast<char*>(h), kChunkHeaderSize);
  if (!in_) Fail(pos_, "read error");
  std::uint32_t flags = 0, crc = 0;
  std::uint64_t stored = 0, raw = 0;
  std::memcpy(type, h, 4);
  std::memcpy(&flags, h + 4, 4);
  std::memcpy(&stored, h + 8, 8);
  std::memcpy(&raw, h + 16, 8);
  std::memcpy(&crc, h + 24, 4);
  const std::string name = ChunkName(*type);
  pos_ += kChunkHeaderSize;
  if (stored > size_ - pos_) {
    Fail(*offset, "truncated: chunk '" + name + "' declares " + std::to_string(stored) +
                      " bytes, only " + std::to_string(size_ - pos_) + " remain");
  }
  if (raw > (1ull << 31) || (!(flags & kChunkCompressed) && raw != stored) || (flags & ~kChunkCompressed)) {
    Fail(*offset, "corrupt chunk header ('" + name + "')");
  }
  stored_.resize(stored);
  if (stored > 0 && !in_.read(reinterpret_cast<char*>(stored_.data()), static_cast<std::streamsize>(stored))) {
    Fail(pos_, "read error");
  }
  pos_ += stored;
  if (crc32(0L, stored_.data(), static_cast<uInt>(stored_.size())) != crc) {
    Fail(*offset, "corrupt chunk '" + name + "': checksum mismatch");
  }
  if (flags & kChunkCompressed) {
    payload->resize(raw);
    uLongf out = static_cast<uLongf>(raw);
    if (uncompress(payload->data(), &out, stored_.data(), static_cast<uLong>(stored)) != Z_OK || out != raw) {
      Fail(*offset, "corrupt chunk '" + name + "': cannot inflate");
    }
  } else {
    payload->swap(stored_);
  }
  return true;
}

bool SessionReader::Next(SessionRecord* rec) {
  if (ended_) return false;
  std::uint32_t type = 0;
  std::uint64_t offset = 0;
  while (true) {
    if (!ReadChunk(&type, &raw_, &offset)) Fail(offset, "truncated: the END chunk is missing");
    rec->offset = offset;
    ByteReader r(raw_.data(), raw_.size());
    bool ok = true;
    switch (static_cast<ChunkType>(type)) {
      case ChunkType::kState: ok = DecodeState(&r, &rec->state); break;
      case ChunkType::kOdom: ok = DecodeOdometry(&r, &rec->odometry); break;
      case ChunkType::kScan: ok = DecodeScan(&r, &rec->scan, &rec->scan_truth, &rec->has_truth); break;
      case ChunkType::kRgbd: ok = DecodeRgbd(&r, &rec->frame, &rec->frame_truth, &rec->has_truth); break;
      case ChunkType::kCommand: ok = DecodeCommand(&r, &rec->command); break;
      case ChunkType::kEnd:
        ended_ = true;
        if (pos_ != size_) Fail(pos_, std::to_string(size_ - pos_) + " unexpected bytes after the END chunk");
        return false;
      case ChunkType::kMeta: Fail(offset, "a second META chunk");
      default: continue;  // unknown chunk types are skipped (forward compatibility)
    }
    if (!ok) Fail(offset, "corrupt chunk '" + ChunkName(type) + "': malformed payload");
    rec->type = static_cast<ChunkType>(type);
    return true;
  }
}

}  // namespace classmate::sim
