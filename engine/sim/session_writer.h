#pragma once
// Writes a session file (docs/sessions.md) atomically: everything goes to
// "<path>.tmp-<pid>", which Finish() renames to <path>. A writer destroyed
// without Finish() removes its temporary file, so a failed run never leaves
// a half-written session under the final name.

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>

#include "engine/sim/session_codec.h"
#include "engine/sim/session_format.h"
#include "engine/sim/simulator.h"

namespace classmate::sim {

class SessionWriter : public SensorSink {
 public:
  /// `meta_json` is the META chunk (see SessionMetaJson). `compression`:
  /// zlib level 0 (store) .. 9 for the SCAN and RGBD chunks.
  /// @throws SessionError when the temporary file cannot be created.
  SessionWriter(std::string path, const std::string& meta_json, int compression = 1);
  ~SessionWriter() override;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  void OnState(const WorldState& state) override;
  void OnOdometry(const OdometryReading& odom) override;
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override;
  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override;
  /// Live data without ground truth (console recording).
  void WriteScan(const LaserScan& scan);
  void WriteRgbd(const RgbdFrame& frame);
  void WriteCommand(const VelocityCommand& command);

  /// Writes the END chunk, flushes and renames into place.
  /// @throws SessionError on any I/O failure (the temporary file is removed).
  void Finish();

  std::uint64_t bytes_written() const { return bytes_; }
  const std::map<std::string, std::uint64_t>& counts() const { return counts_; }

 private:
  void WriteChunk(ChunkType type, ByteWriter& payload, bool compress);
  void Fail(const std::string& what);
  std::string path_, tmp_path_;
  std::FILE* file_ = nullptr;
  int compression_;
  std::uint64_t bytes_ = 0;
  double last_stamp_ = 0.0;
  std::map<std::string, std::uint64_t> counts_;
  ByteWriter scratch_;
};

/// The META JSON of a simulated session: format, world, seed, configuration
/// and object table (id, name, class). Deterministic for equal inputs.
std::string SessionMetaJson(const world::World& world, const SimConfig& config,
                            const std::string& source = "simulator");

}  // namespace classmate::sim
