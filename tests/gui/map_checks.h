#pragma once
// What the map console tests measure: occupancy maps against each other,
// estimated poses against the simulator's ground truth, and the files a
// save leaves in a directory (and a directory nobody may write into).

#include <QString>
#include <QStringList>
#include <string>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"

namespace classmate::gui::testing {

/// Cells at or above map_server's occupied threshold (65).
int OccupiedCells(const OccupancyGrid* grid);

/// The fraction of `from`'s occupied cells that have an occupied cell of
/// `in` within `radius` metres (the maps may have different limits).
double OccupiedKept(const OccupancyGrid& from, const OccupancyGrid& in, double radius);

/// Estimated poses against the truth: the largest and mean errors.
struct PoseErrors {
  int n = 0;
  double max_position = 0.0, max_heading = 0.0, sum_position = 0.0;
  void Add(const Rigid2& estimate, const Rigid2& truth);
  double mean_position() const { return n > 0 ? sum_position / n : 0.0; }
  std::string Describe() const;
};

/// The names in `dir` (no . or ..), sorted.
QStringList FilesIn(const QString& dir);

/// Makes `dir` read-only (0555), and immutable too when the tests run as
/// root (root ignores permissions); `writable` undoes it. False when the
/// flags cannot be set.
bool SetWritable(const QString& dir, bool writable);
/// A file can be created in `dir`.
bool CanCreateFileIn(const QString& dir);

}  // namespace classmate::gui::testing
