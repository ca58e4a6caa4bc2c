#include "engine/io/trajectory_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace classmate::io {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  // Per process, like the chunk files' (chunk_file.cc): two writers never share one.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) throw std::runtime_error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
  // A write that fails half-way (disk full, a file size limit) leaves nothing behind.
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    if (file) std::fclose(file);
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": " + what + ": " + reason);
  };
  if (std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) fail("write failed");
  if (std::fflush(file) != 0 || ::fsync(::fileno(file)) != 0) fail("cannot flush");
  const int closed = std::fclose(file);
  file = nullptr;
  if (closed != 0) fail("cannot close");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename the temporary file into place");
}

void WriteTrajectory(const std::string& path, const std::vector<StampedPose>& poses) {
  std::string text;
  text.reserve(poses.size() * 56);
  char line[128];
  for (const StampedPose& p : poses) {
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f\n", p.stamp, p.pose.x, p.pose.y, p.pose.theta);
    text += line;
  }
  WriteFileAtomically(path, text);
}

std::vector<StampedPose> ReadTrajectory(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open trajectory");
  std::vector<StampedPose> poses;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    StampedPose p;
    if (!(fields >> p.stamp >> p.pose.x >> p.pose.y >> p.pose.theta)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'timestamp x y theta'");
    }
    poses.push_back(p);
  }
  return poses;
}

}  // namespace classmate::io
