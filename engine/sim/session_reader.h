#pragma once
// Reads a session file chunk by chunk. Problems are reported as SessionError
// with the file name, the byte offset and what is wrong: not a session,
// unsupported version, truncated (a chunk runs past the end of the file or
// the END chunk is missing), corrupt (checksum or payload mismatch). Every
// chunk before the problem is still delivered, so a recording cut short by a
// crash can be replayed up to its last complete chunk.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "engine/sim/session_codec.h"
#include "engine/sim/session_format.h"
#include "engine/world/world.h"

namespace classmate::sim {

/// One chunk, decoded. Only the member matching `type` is filled.
struct SessionRecord {
  ChunkType type = ChunkType::kEnd;
  std::uint64_t offset = 0;  ///< byte offset of the chunk in the file
  WorldState state;
  OdometryReading odometry;
  LaserScan scan;
  ScanTruth scan_truth;
  RgbdFrame frame;
  FrameTruth frame_truth;
  bool has_truth = false;  ///< scan/frame carry ground truth
  VelocityCommand command;
};

class SessionReader {
 public:
  /// Opens the file and reads the header and the META chunk.
  /// @throws SessionError
  explicit SessionReader(const std::string& path);

  /// The next chunk after META; false after the END chunk.
  /// @throws SessionError on a truncated or corrupt chunk, or a missing END.
  bool Next(SessionRecord* record);

  const std::string& meta_json() const { return meta_json_; }
  /// The object table of the META chunk (id, name, class, dynamic).
  const std::vector<world::Object>& objects() const { return objects_; }
  std::uint32_t version() const { return version_; }

 private:
  [[noreturn]] void Fail(std::uint64_t offset, const std::string& problem) const;
  /// Reads the next chunk's type and raw payload; false at a clean end of file.
  bool ReadChunk(std::uint32_t* type, std::vector<std::uint8_t>* payload, std::uint64_t* offset);

  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  std::uint32_t version_ = 0;
  bool ended_ = false;
  std::string meta_json_;
  std::vector<world::Object> objects_;
  std::vector<std::uint8_t> stored_, raw_;
};

}  // namespace classmate::sim
