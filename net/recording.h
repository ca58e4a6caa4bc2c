#pragma once
// Recording files of the robot link (docs/protocol.md §9): everything a
// console received, as the decrypted RobotMessage bytes with their receive
// time. Layout, all integers big-endian:
//   header: "CMTLINK\0" | u32 format version (1) | u32 protocol version | u64 start unix time (us)
//   record: u64 receive time since start (ns) | u32 length | length bytes (serialized RobotMessage)
// The writer writes FILE.partial and renames it to FILE on Close(), so FILE
// is always complete; a crash leaves only the .partial (readable up to its last
// whole record).

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

namespace classmate::net {

constexpr std::uint32_t kRecordingFormatVersion = 1;
constexpr std::size_t kMaxRecordBytes = 16 * 1024 * 1024;

struct RecordedMessage {
  std::uint64_t time_ns = 0;  ///< since the start of the recording
  std::string payload;        ///< serialized classmate.v1.RobotMessage
};

class RecordingWriter {
 public:
  /// Opens `path`.partial; ok() tells whether that worked.
  RecordingWriter(const std::string& path, std::uint32_t protocol_version, std::uint64_t start_unix_us);
  ~RecordingWriter();  ///< Close()s
  bool ok() const { return ok_; }
  bool Write(std::uint64_t time_ns, const std::string& payload);
  /// Flushes, closes and renames to the final name. Returns false on any I/O error.
  bool Close();

 private:
  std::string path_;
  std::ofstream out_;
  bool ok_ = false, closed_ = false;
};

class RecordingReader {
 public:
  explicit RecordingReader(const std::string& path);
  /// Empty when the header was read; otherwise why not.
  const std::string& error() const { return error_; }
  std::uint32_t protocol_version() const { return protocol_version_; }
  std::uint64_t start_unix_us() const { return start_unix_us_; }
  /// The next record, or nullopt at the end. A file that ends inside a record
  /// (a crash's .partial) just ends: truncated() then tells. A record whose
  /// length is above kMaxRecordBytes means the file is damaged: error() then
  /// names the record and its byte offset; the records before it were returned.
  std::optional<RecordedMessage> Next();
  bool truncated() const { return truncated_; }
  /// Records returned so far.
  std::uint64_t records() const { return records_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::string error_;
  std::uint32_t protocol_version_ = 0;
  std::uint64_t start_unix_us_ = 0;
  std::uint64_t records_ = 0, offset_ = 0;
  bool truncated_ = false;
};

/// Walks every record header of `path` (seeking over the payloads): empty if the
/// file can be served whole (a truncated last record is allowed), else the
/// error RecordingReader would give on reaching the damage.
std::string CheckRecording(const std::string& path);

}  // namespace classmate::net
