#pragma once
// A recorded laser log as plain sensor readings, whatever file format it came
// from (CARMEN text log or ROS1 bag). Readers report recoverable trouble
// (garbled lines, unknown records) as warnings and programmer-visible failure
// (unreadable file, no scans) as LogReadError.

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/sensor_data.h"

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
  std::vector<std::string> warnings;        ///< "file:line: what", one per skipped record
};

/// Reads a CARMEN log (.clf/.log, gzipped or not) or a ROS1 bag (.bag),
/// choosing by the file's first bytes, and canonicalises it (below). Throws
/// LogReadError.
LogData ReadLog(const std::string& path, const ReadOptions& options = {});

/// Sorts scans and odometry by stamp (stable: equal stamps keep file order).
void SortByStamp(LogData* data);

/// Rounds every reading to the precision of the CARMEN text format (angles
/// and poses 1e-6, ranges 1 mm), far below sensor noise, so that the text
/// and the bag copy of one recording give identical readings and therefore
/// identical SLAM results. (A bag holds, e.g., angle_increment 0.017550798
/// where its CARMEN copy says 0.017551; such differences flip discrete
/// decisions downstream.)
void Canonicalize(LogData* data);

}  // namespace classmate::io
