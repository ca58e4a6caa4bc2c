#pragma once
// Writes a session file (docs/sessions.md) through a ChunkWriter, so
// atomically: nothing appears under the final name before Finish().

#include <cstdint>
#include <map>
#include <string>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/io/byte_buffer.h"
#include "engine/io/chunk_file.h"
#include "engine/io/session_format.h"

namespace classmate::io {

class SessionWriter {
 public:
  /// Writes the header and the META chunk. `meta_json` is the META object
  /// (it must hold "format": "classmate-session"; the simulator's is
  /// sim::SessionMetaJson). `compression`: zlib level 0 (store) .. 9 for the
  /// SCAN and RGBD chunks.
  /// @throws SessionError when the temporary file cannot be created.
  SessionWriter(std::string path, const std::string& meta_json, int compression = 1);

  void WriteState(const WorldState& state);
  void WriteOdometry(const OdometryReading& odom);
  /// `truth` null: live data without ground truth.
  void WriteScan(const LaserScan& scan, const ScanTruth* truth = nullptr);
  void WriteRgbd(const RgbdFrame& frame, const FrameTruth* truth = nullptr);
  void WriteCommand(const VelocityCommand& command);

  /// Writes the END chunk, fsyncs and renames into place.
  /// @throws SessionError on any I/O failure (the temporary file is removed).
  void Finish();

  std::uint64_t bytes_written() const { return file_.bytes_written(); }
  /// Chunks written so far by type name ("SCAN"), META included.
  const std::map<std::string, std::uint64_t>& counts() const { return counts_; }

 private:
  void Write(SessionChunk type, bool compress);

  ChunkWriter file_;
  int compression_;
  double last_stamp_ = 0.0;
  std::map<std::string, std::uint64_t> counts_;
  ByteWriter scratch_;
};

}  // namespace classmate::io
