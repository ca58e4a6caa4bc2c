#pragma once
// A recorded laser log as plain sensor readings, whatever file format it came
// from (CARMEN text log, ROS1 bag or Classmate session). Readers report
// recoverable trouble (garbled lines, unknown records, a file cut short) as
// warnings and programmer-visible failure (unreadable file, no scans) as
// LogReadError.

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "engine/io/trajectory_io.h"

namespace classmate::io {

/// Thrown when a log cannot be read at all, or (strict mode) on the first
/// malformed record. The message names the file and, where known, the line.
class LogReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReadOptions {
  /// Stop at the first malformed record instead of skipping it.
  bool strict = false;
};

struct LogData {
  std::vector<LaserScan> scans;             ///< sorted by stamp
  std::vector<OdometryReading> odometry;    ///< sorted by stamp
  /// Where the laser sits on the base. Sessions: META's lidar.base_from_laser,
  /// else the scans' ground truth (inverse(map_from_base) * map_from_laser);
  /// bags: /tf_static; CARMEN logs: identity (the format does not say).
  Rigid2 base_from_laser;
  /// The true map_from_base at every ground-truth stamp (a simulated
  /// session's STAT chunks), sorted by stamp; empty for logs without truth.
  std::vector<StampedPose> ground_truth;
  /// The world file a simulated session was made in (META world.file), as
  /// the simulator was given it; empty when the log does not say.
  std::string world_file;
  std::vector<std::string> warnings;        ///< "file:line: what" or "file: byte N: what", one per problem
};

/// Reads a CARMEN log (.clf/.log, gzipped or not), a ROS1 bag (.bag) or a
/// Classmate session (.cms), choosing by the file's first bytes, and
/// canonicalises it (below). Throws LogReadError.
LogData ReadLog(const std::string& path, const ReadOptions& options = {});

/// Sorts scans, odometry and ground truth by stamp (stable: equal stamps keep file order).
void SortByStamp(LogData* data);

/// Rounds every reading to the precision of the CARMEN text format (angles
/// and poses 1e-6, ranges 1 mm), far below sensor noise, so that the text
/// and the bag copy of one recording give identical readings and therefore
/// identical SLAM results. (A bag holds, e.g., angle_increment 0.017550798
/// where its CARMEN copy says 0.017551; such differences flip discrete
/// decisions downstream.)
void Canonicalize(LogData* data);

}  // namespace classmate::io
