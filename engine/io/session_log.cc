#include "engine/io/session_log.h"

#include <optional>
#include <utility>

#include "engine/io/session_reader.h"

namespace classmate::io {

LogData ReadSessionLog(const std::string& path, const ReadOptions& options) {
  std::optional<SessionReader> reader;
  try {
    reader.emplace(path);
  } catch (const SessionError& e) {
    throw LogReadError(e.what());
  }
  LogData data;
  data.world_file = reader->meta().world_file;
  std::optional<Rigid2> base_from_laser = reader->meta().base_from_laser;
  SessionRecord r;
  try {
    while (reader->Next(&r)) {
      switch (r.type) {
        case SessionChunk::kState: data.ground_truth.push_back({r.state.stamp, r.state.map_from_base}); break;
        case SessionChunk::kOdom: data.odometry.push_back(r.odometry); break;
        case SessionChunk::kScan:
          // A session without the mount in META (a live recording of a
          // simulated robot, say) still has it in the scans' ground truth.
          if (r.has_truth && !base_from_laser) {
            base_from_laser = r.scan_truth.map_from_base.inverse() * r.scan_truth.map_from_laser;
          }
          data.scans.push_back(std::move(r.scan));
          break;
        default: break;  // RGB-D frames and commands are not part of a laser log
      }
    }
  } catch (const SessionError& e) {
    if (options.strict) throw LogReadError(e.what());
    data.warnings.push_back(e.what());
  }
  data.base_from_laser = base_from_laser.value_or(Rigid2());
  SortByStamp(&data);
  if (data.scans.empty()) throw LogReadError(path + ": no laser scans (SCAN chunks) in session");
  return data;
}

}  // namespace classmate::io
