// The console mapping the built-in robot's classroom with the SLAM engine:
// what the map view shows is the engine's map, the scan lies on its walls,
// the ground truth is an overlay, the status line speaks the engine's
// figures, and the view keeps up while the robot drives. The robot is driven
// once for the suite, through the client's normal command path (the
// robot's safety layer applies).

#include <gtest/gtest.h>

#include <QAction>
#include <QElapsedTimer>
#include <QRegularExpression>
#include <cmath>
#include <cstdio>

#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/scene_view_3d.h"
#include "gui/scripted_drive.h"
#include "gui_test_util.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::MapPixel;
using testing::RunUntil;
using Snapshot = std::shared_ptr<const slam::SlamSnapshot>;

int OccupiedCells(const Snapshot& s) {
  if (!s || !s->map) return 0;
  int n = 0;
  for (const std::int8_t c : s->map->cells) n += c >= 65;
  return n;
}

class SlamConsole : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    controller_ = new ConsoleController;
    window_ = new MainWindow(controller_, kWorlds);
    window_->resize(1400, 800);
    window_->show();
    // The snapshot the views drew last (the window draws first: it connected first).
    QObject::connect(controller_, &ConsoleController::snapshotReady, window_, [](Snapshot s) { drawn_ = s; });
    QObject::connect(controller_, &ConsoleController::robotStatusChanged, window_,
                     [](const LiveStatus& s) { lease_ = s.lease_held_by_me; });
    if (!controller_->OpenWorld(kWorlds + "/classroom.yaml") || !controller_->StartBuiltinRobot(5)) {
      error_ = controller_->lastError().toStdString();
      return;
    }
    if (!RunUntil([] { return lease_ && drawn_; }, 30000)) {
      error_ = "no lease or no snapshot within 30 s";
      return;
    }
    // Turn in place, a metre forward, turn again and back, until the map has a few hundred walls.
    ScriptedDrive drive(controller_, ScriptedDrive::TurnThenForwardBack(), /*repeat=*/false);
    drive.Start();
    RunUntil([&] { return drive.finished(); }, 90000);
    if (!RunUntil([] { return OccupiedCells(drawn_) >= 300; }, 30000)) {
      error_ = "the map has " + std::to_string(OccupiedCells(drawn_)) + " occupied cells";
      return;
    }
    // A map composed after the robot stopped (or give up waiting: not asserted).
    const std::uint64_t version = drawn_->map_version;
    RunUntil([version] { return drawn_->map_version > version; }, 10000);
    std::printf("mapped: %d occupied cells, %d scans, %d nodes, map version %llu\n", OccupiedCells(drawn_),
                drawn_->stats.scans, drawn_->stats.nodes, static_cast<unsigned long long>(drawn_->map_version));
  }
  static void TearDownTestSuite() {
    delete window_;
    delete controller_;
    drawn_.reset();
  }
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  // How many of the drawn snapshot's scan points, moved by `shift`, fall
  // within 1 px of an occupied-coloured pixel in a screenshot of the map view
  // with the scan layer hidden (and the camera's obstacles, drawn over the
  // walls they stand by; and the map too, if asked): all of them, and
  // those that hit the room's static structure (within 0.1 m of a solid of
  // the world file). The children move: the map does not keep them, and a
  // child next to the robot hides a fifth of the room.
  struct OnWalls {
    testing::PointsOnColour all, structure;
  };
  static OnWalls ScanOnWalls(const QString& name, const Eigen::Vector2d& shift, bool hide_map) {
    MapView2D* view = window_->mapView();
    view->SetLayerVisible(MapLayer::kScan, false);
    view->SetLayerVisible(MapLayer::kCamera, false);
    view->SetLayerVisible(MapLayer::kDetections, false);
    if (hide_map) view->SetLayerVisible(MapLayer::kMap, false);
    const QImage shot = testing::Shoot(window_, name);  // no event is processed since drawn_ was drawn
    view->SetLayerVisible(MapLayer::kScan, true);
    view->SetLayerVisible(MapLayer::kCamera, true);
    view->SetLayerVisible(MapLayer::kDetections, true);
    view->SetLayerVisible(MapLayer::kMap, true);
    std::vector<QPoint> all, structure;
    for (const Eigen::Vector2d& p : drawn_->scan_in_map) {
      all.push_back(MapPixel(window_, p + shift));
      if (testing::DistanceToStaticSolid(*controller_->world(), p) <= 0.1) structure.push_back(all.back());
    }
    return {testing::CountPointsOnColour(shot, all, palette::kOccupied, 1),
            testing::CountPointsOnColour(shot, structure, palette::kOccupied, 1)};
  }

  static ConsoleController* controller_;
  static MainWindow* window_;
  static Snapshot drawn_;
  static bool lease_;
  static std::string error_;
};

ConsoleController* SlamConsole::controller_ = nullptr;
MainWindow* SlamConsole::window_ = nullptr;
Snapshot SlamConsole::drawn_;
bool SlamConsole::lease_ = false;
std::string SlamConsole::error_;

TEST_F(SlamConsole, ScanLiesOnTheWallsOfTheSlamMap) {
  ASSERT_FALSE(window_->mapView()->groundTruthVisible());
  const OnWalls r = ScanOnWalls("slam_map_classroom", Eigen::Vector2d::Zero(), false);
  std::printf("scan on walls: %d of %d points (%.1f %%); of the %d on the room's structure %.1f %%\n", r.all.on,
              r.all.total, 100.0 * r.all.fraction(), r.structure.total, 100.0 * r.structure.fraction());
  ASSERT_GE(r.all.total, 100);
  ASSERT_GE(r.structure.total, r.all.total / 2) << "children hid half the room?";
  EXPECT_GE(r.structure.fraction(), 0.90);
}

TEST_F(SlamConsole, TheWallCheckFailsWithTheMapHiddenOrTheScanShifted) {
  // Diagonally, so that points on walls along x and along y both move off them.
  const Eigen::Vector2d half_metre = Eigen::Vector2d(0.5, 0.5) / std::sqrt(2.0);
  const OnWalls hidden = ScanOnWalls("slam_map_hidden", Eigen::Vector2d::Zero(), true);
  const OnWalls shifted = ScanOnWalls("slam_map_shifted", half_metre, false);
  std::printf("control: %.1f %% with the map hidden, %.1f %% with the scan 0.5 m off\n",
              100.0 * hidden.structure.fraction(), 100.0 * shifted.structure.fraction());
  EXPECT_LT(hidden.structure.fraction(), 0.10);
  EXPECT_LT(shifted.structure.fraction(), 0.50);
}

TEST_F(SlamConsole, GroundTruthOverlayIsOffByDefaultAndDrawsWhenSwitchedOn) {
  ASSERT_FALSE(window_->groundTruthAction()->isChecked());
  ASSERT_TRUE(window_->groundTruthAction()->isEnabled());
  const world::World& w = *controller_->world();
  // Where the overlay draws: the named places' dots and the tables (the
  // LiDAR sees only their legs, so the SLAM map has no table top). Where it
  // draws nothing: floor clear of every object, child and label.
  std::vector<QPoint> drawn, walls, clear;
  for (const auto& place : w.places) drawn.push_back(MapPixel(window_, place.map_from_place.translation()));
  for (const world::Solid& s : w.solids) {
    if (w.objects[s.object_id].cls == world::ObjectClass::kTable && s.shape == world::Solid::Shape::kBox) {
      drawn.push_back(MapPixel(window_, s.box.center));
    }
  }
  testing::SamplePoints(window_, &walls, &clear);
  ASSERT_GE(drawn.size(), 6u);
  ASSERT_GE(clear.size(), 20u);
  // No event is processed between the three screenshots, so only the
  // overlay changes what is drawn. The robot, its trajectory and the scan
  // are hidden: the robot starts at the charging dock, and drawn over its
  // dot it would hide the overlay there; so are the camera's obstacles,
  // drawn over the table tops.
  for (MapLayer layer : {MapLayer::kTrajectory, MapLayer::kScan, MapLayer::kRobot, MapLayer::kCamera}) {
    window_->mapView()->SetLayerVisible(layer, false);
  }
  const QImage off = testing::Shoot(window_, "overlay_off");
  window_->SetGroundTruthVisible(true);
  EXPECT_TRUE(window_->mapView()->groundTruthVisible());
  const QImage on = testing::Shoot(window_, "overlay_on");
  window_->SetGroundTruthVisible(false);
  const QImage off_again = window_->grab().toImage().convertToFormat(QImage::Format_RGB32);
  for (MapLayer layer : {MapLayer::kTrajectory, MapLayer::kScan, MapLayer::kRobot, MapLayer::kCamera}) {
    window_->mapView()->SetLayerVisible(layer, true);
  }
  auto differ = [](const QImage& a, const QImage& b, const std::vector<QPoint>& at) {
    int n = 0;
    for (const QPoint& p : at) n += a.pixel(p) != b.pixel(p);
    return n;
  };
  EXPECT_EQ(differ(off, on, drawn), static_cast<int>(drawn.size())) << "a place or a table is not drawn";
  EXPECT_EQ(differ(off, on, clear), 0) << "the overlay covers free floor";
  EXPECT_EQ(differ(off, off_again, drawn), 0) << "the overlay did not go away";
}

TEST_F(SlamConsole, StatusLineShowsModeTrackingAndLoopClosures) {
  ASSERT_TRUE(RunUntil([] { return window_->slamStatusText().startsWith("Mapping — "); }, 10000))
      << window_->slamStatusText().toStdString();
  const QString text = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(text));
  const auto closures = QRegularExpression("(\\d+) loop closures?").match(text);
  ASSERT_TRUE(closures.hasMatch()) << text.toStdString();
  EXPECT_EQ(closures.captured(1).toInt(), drawn_->stats.loop_closures + drawn_->stats.global_closures);
  // Mapping says so only when it is lost (the scans match nothing).
  EXPECT_EQ(text.contains("lost"), drawn_->tracking == slam::TrackingState::kLost) << text.toStdString();
  EXPECT_TRUE(text.contains(QRegularExpression("\\d+ nodes?"))) << text.toStdString();
  // The camera's keyframes, registered while the set-up drive turned and drove, are in the
  // console's pose graph (OnlineSlam's slam-visual thread).
  const auto links = QRegularExpression("(\\d+) camera links?").match(text);
  ASSERT_TRUE(links.hasMatch()) << text.toStdString();
  EXPECT_EQ(links.captured(1).toInt(), drawn_->stats.visual_constraints);
  EXPECT_GT(drawn_->stats.visual_constraints, 5) << drawn_->stats.camera_keyframes << " keyframes, "
                                                 << drawn_->stats.camera_failures << " failed";
  EXPECT_TRUE(text.contains(QRegularExpression("[0-9.]+ scans/s"))) << text.toStdString();
  EXPECT_TRUE(text.contains(QRegularExpression("latency [0-9.]+ ms \\(p99 [0-9.]+ ms\\)"))) << text.toStdString();
}

TEST_F(SlamConsole, MapViewKeepsRedrawingWhileTheRobotDrivesWithinTheThrottle) {
  ScriptedDrive drive(controller_, {{0.0, 0.8, 30.0, {}}}, /*repeat=*/false);
  drive.Start();
  // Measured over the polled window: from the first redraw after starting to
  // 40 redraws later (or 30 s).
  const std::uint64_t first = window_->mapView()->redraws();
  ASSERT_TRUE(RunUntil([&] { return window_->mapView()->redraws() > first; }, 5000));
  const std::uint64_t start = window_->mapView()->redraws();
  const std::uint64_t uploads = window_->mapView()->mapUploads();
  const std::uint64_t scene_start = window_->sceneView()->redraws();
  QElapsedTimer t;
  t.start();
  // The rate itself (>= 5 Hz) is a figure of the mapping benchmark
  // (docs/benchmarks.md, "The console while mapping"), measured alone on the
  // machine; here the view must keep redrawing, and never beyond the throttle.
  ASSERT_TRUE(RunUntil([&] { return window_->mapView()->redraws() >= start + 40; }, 60000))
      << "the map view stopped redrawing while the robot drives";
  const double seconds = t.elapsed() / 1000.0;
  const double redraws = static_cast<double>(window_->mapView()->redraws() - start);
  drive.Stop();
  std::printf("map view: %.0f redraws in %.2f s = %.1f Hz, %llu map uploads\n", redraws, seconds,
              redraws / seconds, static_cast<unsigned long long>(window_->mapView()->mapUploads() - uploads));
  EXPECT_LE(redraws / seconds, 16.0) << "the throttle lets more than 15 redraws a second through";
  // The map image is rebuilt at most 5 times a second: most redraws reuse it.
  EXPECT_LT(window_->mapView()->mapUploads() - uploads, static_cast<std::uint64_t>(redraws));
  // The 3D view follows too, at most SceneView3D::kMaxHz times a second.
  const double scene = static_cast<double>(window_->sceneView()->redraws() - scene_start);
  std::printf("3D view: %.0f redraws = %.1f Hz\n", scene, scene / seconds);
  EXPECT_GE(scene, std::min(redraws, 0.5 * SceneView3D::kMaxHz * seconds)) << "the 3D view does not redraw with the map";
  EXPECT_LE(scene / seconds, SceneView3D::kMaxHz + 0.5) << "the 3D view redraws beyond its cap";
}

}  // namespace
}  // namespace classmate::gui
