#pragma once
// Reads a session file chunk by chunk through a ChunkReader. Problems are a
// SessionError with the file name, the byte offset and what is wrong: not a
// session, unsupported version, truncated (a chunk runs past the end of the
// file or the END chunk is missing), corrupt (checksum or payload mismatch).
// Every chunk before the problem is still delivered, so a recording cut
// short by a crash can be replayed up to its last complete chunk.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/io/chunk_file.h"
#include "engine/io/session_format.h"

namespace classmate::io {

/// One row of the META object table.
struct SessionObject {
  int id = 0;
  std::string name;
  std::uint8_t class_id = 0;  ///< world::ObjectClass, as in the chunks' `classes`
  bool dynamic = false;
};

/// What the META chunk says that readers use; the whole JSON is meta_json().
/// A live recording may leave out everything but "format" and "source".
struct SessionMeta {
  std::string source;                     ///< "simulator" or "robot"
  std::string world_file;                 ///< world.file; empty if not given
  std::optional<Rigid2> base_from_laser;  ///< lidar.base_from_laser [x, y, yaw]
  std::optional<double> lidar_height;     ///< lidar.height, m above the floor
  /// camera.lidar_from_camera (seed 001's delta, epsilon), if the session says it.
  std::optional<Eigen::Isometry3d> laser_from_camera;
  std::vector<SessionObject> objects;     ///< empty without an object table
};

/// The camera's optical frame on the base (z up from the floor): the laser's
/// mounting lifted to its height, times laser_from_camera; none when the
/// META does not give the camera's mount.
std::optional<Eigen::Isometry3d> BaseFromCamera(const SessionMeta& meta);

/// One chunk, decoded. Only the member matching `type` is filled.
struct SessionRecord {
  SessionChunk type = SessionChunk::kEnd;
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
  const SessionMeta& meta() const { return meta_; }
  std::uint32_t version() const { return file_.version(); }

 private:
  void ParseMeta(std::uint64_t offset);

  ChunkReader file_;
  bool ended_ = false;
  std::string meta_json_;
  SessionMeta meta_;
  Chunk chunk_;
};

}  // namespace classmate::io
