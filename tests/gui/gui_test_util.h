#pragma once
// What the console's GUI tests share: paths, waiting on the event loop for a
// condition (never a bare sleep), screenshots, and map-to-window pixels.

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QPoint>
#include <QString>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace classmate::gui {
class MainWindow;
}
namespace classmate::world {
struct World;
}

namespace classmate::gui::testing {

inline const QString kWorlds = QStringLiteral(CLASSMATE_RESOURCES_DIR "/worlds");
inline const QString kShots = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/screenshots");

/// Runs the event loop until `done` holds or `ms` pass; returns `done()`.
inline bool RunUntil(const std::function<bool()>& done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done() && t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

/// Runs the event loop for `ms` (lets queued redraws happen; not a wait for a condition).
inline void Settle(int ms = 400) {
  RunUntil([] { return false; }, ms);
}

/// Grabs the window as the user sees it and saves it as kShots/NAME.png.
QImage Shoot(MainWindow* window, const QString& name);

/// The window pixel where the map view draws a map point.
QPoint MapPixel(MainWindow* window, const Eigen::Vector2d& map_point);

/// Window pixels of the controller's world: `walls` along the middle of every
/// opaque wall, `free` on floor that is clear for 0.3 m around and away from
/// the children's start, the places and their names, and the robot's start.
void SamplePoints(MainWindow* window, std::vector<QPoint>* walls, std::vector<QPoint>* free);

/// Distance from a map point to the nearest static solid of the world
/// (walls, furniture: what a SLAM map keeps; children are not solids).
double DistanceToStaticSolid(const world::World& world, const Eigen::Vector2d& p);

}  // namespace classmate::gui::testing
