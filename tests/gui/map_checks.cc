#include "map_checks.h"

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace classmate::gui::testing {

int OccupiedCells(const OccupancyGrid* grid) {
  if (!grid) return 0;
  int n = 0;
  for (const std::int8_t c : grid->cells) n += c >= 65;
  return n;
}

double OccupiedKept(const OccupancyGrid& from, const OccupancyGrid& in, double radius) {
  const int r = static_cast<int>(std::ceil(radius / in.limits.resolution));
  int occupied = 0, kept = 0;
  for (int y = 0; y < from.limits.height; ++y) {
    for (int x = 0; x < from.limits.width; ++x) {
      if (from.at({x, y}) < 65) continue;
      ++occupied;
      const Eigen::Array2i c = in.limits.CellOf(from.limits.CenterOf({x, y}));
      bool found = false;
      for (int dy = -r; dy <= r && !found; ++dy) {
        for (int dx = -r; dx <= r && !found; ++dx) found = in.at(c + Eigen::Array2i(dx, dy)) >= 65;
      }
      kept += found;
    }
  }
  return occupied > 0 ? static_cast<double>(kept) / occupied : 0.0;
}

void PoseErrors::Add(const Rigid2& estimate, const Rigid2& truth) {
  const double position = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
  const double heading = std::abs(std::remainder(estimate.theta - truth.theta, 2.0 * M_PI));
  ++n;
  sum_position += position;
  max_position = std::max(max_position, position);
  max_heading = std::max(max_heading, heading);
}

std::string PoseErrors::Describe() const {
  char text[160];
  std::snprintf(text, sizeof(text), "%d poses: position error mean %.3f m, max %.3f m; heading error max %.2f deg", n,
                mean_position(), max_position, max_heading * 180.0 / M_PI);
  return text;
}

QStringList FilesIn(const QString& dir) {
  return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot, QDir::Name);
}

namespace {

bool SetImmutable(const QString& dir, bool immutable) {
  const int fd = ::open(QFile::encodeName(dir).constData(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return false;
  int flags = 0;
  bool ok = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
  if (ok) {
    flags = immutable ? (flags | FS_IMMUTABLE_FL) : (flags & ~FS_IMMUTABLE_FL);
    ok = ::ioctl(fd, FS_IOC_SETFLAGS, &flags) == 0;
  }
  ::close(fd);
  return ok;
}

}  // namespace

bool SetWritable(const QString& dir, bool writable) {
  if (writable && ::geteuid() == 0) SetImmutable(dir, false);
  const QFile::Permissions read = QFile::ReadOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup |
                                  QFile::ReadOther | QFile::ExeOther;
  if (!QFile::setPermissions(dir, writable ? read | QFile::WriteOwner : read)) return false;
  return writable || ::geteuid() != 0 || SetImmutable(dir, true);
}

bool CanCreateFileIn(const QString& dir) {
  QFile probe(dir + "/.probe");
  if (!probe.open(QIODevice::WriteOnly)) return false;
  probe.close();
  probe.remove();
  return true;
}

}  // namespace classmate::gui::testing
