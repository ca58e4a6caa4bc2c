#include "engine/io/trajectory_io.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace classmate::io {

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename temporary file");
  }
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
