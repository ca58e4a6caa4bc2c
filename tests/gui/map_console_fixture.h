#pragma once
// The map console suite's fixture (map_console_test.cc): one console with
// the built-in robot in the classroom, which maps the room once for the
// whole suite; the tests then save, open, localize and continue in order.
// Map files are read and written off the GUI thread: OpenMap and SaveMap
// return at once, and Open and Save here wait for the result.

#include <gtest/gtest.h>

#include <QImage>
#include <QObject>
#include <QString>
#include <memory>
#include <string>

#include "engine/slam/slam_snapshot.h"
#include "map_checks.h"

namespace classmate::gui {

class ConsoleController;
class MainWindow;

namespace testing {

extern const QString kMaps;       // the suite's map files
extern const QString kSaved;      // kMaps/classroom.cmap, saved by the first test
extern const QString kUnwritable; // a directory nobody may write into

// How close the localized pose must be to the simulator's truth: the map is
// the SLAM map of the room (its own error included), at 5 cm cells.
constexpr double kMaxPositionError = 0.10;               // m
constexpr double kMaxHeadingError = 3.0 * M_PI / 180.0;  // rad

using Snapshot = std::shared_ptr<const slam::SlamSnapshot>;

class MapConsole : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  /// The engine's snapshots (the opening one, the saved map, has sequence 0).
  static bool EngineSnapshot(const Snapshot& s) { return s && s->sequence > 0; }

  struct Opened {
    bool ok = false;
    Snapshot at_once;  ///< what the views drew as the new mode started
    QImage shot;       ///< the window then
  };
  /// Opens a map as the Map menu does, and waits for it to be read (off the
  /// GUI thread) and switched to (ok) or refused.
  static Opened Open(const QString& path, slam::SlamMode mode, const QString& shot = {});
  /// Saves as the Map menu does and waits: the .cmap written, or empty.
  static QString Save(const QString& path);

  /// Compares every engine snapshot in `mode` drawn while `scope` lives,
  /// once it tracks, with the simulator's true pose at its scan.
  static void WatchTruth(QObject* scope, slam::SlamMode mode, PoseErrors* errors);
  static void ExpectOnTheTruth(const PoseErrors& errors, int at_least);
  /// The engine goes on: snapshots keep coming with scans it took in.
  static bool EngineGoesOn();

  /// The fraction of the drawn scan's points within 1 px of an occupied
  /// pixel of the map view, in a screenshot with the scan layer hidden.
  static double ScanOnWalls(const QString& name);
  /// Occupied pixels in the map view (above its scale bar).
  static int OccupiedPixels(const QImage& shot);

  static ConsoleController* controller_;
  static MainWindow* window_;
  static Snapshot drawn_;  ///< the snapshot the views drew last
  static bool lease_;
  static std::string error_;
};

}  // namespace testing
}  // namespace classmate::gui
