#include "net/recording.h"

#include <cstdio>

namespace classmate::net {
namespace {

constexpr char kMagic[8] = {'C', 'M', 'T', 'L', 'I', 'N', 'K', '\0'};

void PutBig(std::string* out, std::uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::uint64_t GetBig(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

// A record length above the limit: the file is damaged from there on.
std::string Damaged(const std::string& path, std::uint64_t whole_records, std::uint64_t offset,
                    std::uint64_t length) {
  return path + " is damaged: record " + std::to_string(whole_records + 1) + " at byte " + std::to_string(offset) +
         " announces " + std::to_string(length) + " bytes, above the limit of " + std::to_string(kMaxRecordBytes) +
         " (the " + std::to_string(whole_records) + " records before it are whole)";
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& path, std::uint32_t protocol_version,
                                 std::uint64_t start_unix_us)
    : path_(path), out_(path + ".partial", std::ios::binary | std::ios::trunc) {
  std::string header(kMagic, sizeof(kMagic));
  PutBig(&header, kRecordingFormatVersion, 4);
  PutBig(&header, protocol_version, 4);
  PutBig(&header, start_unix_us, 8);
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  ok_ = static_cast<bool>(out_);
}

RecordingWriter::~RecordingWriter() { Close(); }

bool RecordingWriter::Write(std::uint64_t time_ns, const std::string& payload) {
  if (!ok_ || closed_ || payload.size() > kMaxRecordBytes) return false;
  std::string head;
  PutBig(&head, time_ns, 8);
  PutBig(&head, payload.size(), 4);
  out_.write(head.data(), static_cast<std::streamsize>(head.size()));
  out_.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  ok_ = static_cast<bool>(out_);
  return ok_;
}

bool RecordingWriter::Close() {
  if (closed_) return ok_;
  closed_ = true;
  out_.flush();
  ok_ = ok_ && static_cast<bool>(out_);
  out_.close();
  if (!ok_) return false;
  ok_ = std::rename((path_ + ".partial").c_str(), path_.c_str()) == 0;
  return ok_;
}

RecordingReader::RecordingReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  char header[24];
  if (!in_) {
    error_ = "cannot open " + path;
    return;
  }
  if (!in_.read(header, sizeof(header)) || std::string(header, 8) != std::string(kMagic, 8)) {
    error_ = path + " is not a classmate link recording";
    return;
  }
  const auto format = GetBig(header + 8, 4);
  if (format != kRecordingFormatVersion) {
    error_ = path + ": recording format " + std::to_string(format) + " is not supported (expected " +
             std::to_string(kRecordingFormatVersion) + ")";
    return;
  }
  protocol_version_ = static_cast<std::uint32_t>(GetBig(header + 12, 4));
  start_unix_us_ = GetBig(header + 16, 8);
  offset_ = sizeof(header);
}

std::optional<RecordedMessage> RecordingReader::Next() {
  if (!error_.empty() || truncated_) return std::nullopt;
  char head[12];
  if (!in_.read(head, sizeof(head))) {
    truncated_ = in_.gcount() != 0;
    return std::nullopt;
  }
  RecordedMessage m;
  m.time_ns = GetBig(head, 8);
  const auto length = GetBig(head + 8, 4);
  if (length > kMaxRecordBytes) {
    error_ = Damaged(path_, records_, offset_, length);
    return std::nullopt;
  }
  m.payload.resize(length);
  if (!in_.read(m.payload.data(), static_cast<std::streamsize>(length))) {
    truncated_ = true;
    return std::nullopt;
  }
  ++records_;
  offset_ += sizeof(head) + length;
  return m;
}

std::string CheckRecording(const std::string& path) {
  RecordingReader header(path);
  if (!header.error().empty()) return header.error();
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  std::uint64_t offset = 24, records = 0;
  char head[12];
  while (offset + sizeof(head) <= size) {
    in.seekg(static_cast<std::streamoff>(offset));
    if (!in.read(head, sizeof(head))) return path + ": cannot read at byte " + std::to_string(offset);
    const auto length = GetBig(head + 8, 4);
    if (length > kMaxRecordBytes) {
      return Damaged(path, records, offset, length);
    }
    offset += sizeof(head) + length;
    ++records;
  }
  return {};
}

}  // namespace classmate::net
