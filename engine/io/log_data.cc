#include "engine/io/log_data.h"

#include <cstring>
#include <fstream>

#include "engine/io/carmen_reader.h"
#include "engine/io/rosbag_reader.h"

namespace classmate::io {

LogData ReadLog(const std::string& path, const ReadOptions& options) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw LogReadError(path + ": cannot open file");
  char head[13] = {};
  file.read(head, sizeof(head));
  if (file.gcount() == 0) throw LogReadError(path + ": empty log");
  if (file.gcount() == sizeof(head) && std::memcmp(head, "#ROSBAG V2.0\n", sizeof(head)) == 0) {
    return ReadRosBag(path, options);
  }
  return ReadCarmenLog(path, options);
}

}  // namespace classmate::io
