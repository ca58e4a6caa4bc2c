// The console's map modes and map files, on the built-in robot's classroom.
// The suite maps the room once, then, in order: saves the map through the
// controller (the call the Map menu makes) off the GUI thread and reads
// both files back; localizes on the saved .cmap while the robot turns;
// continues mapping it (the saved map shows at once); opens bad files (the
// banner names them, nothing changes); switches modes on the toolbar; and
// starts a console process on the map from the command line.

#include <gtest/gtest.h>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSettings>
#include <QStatusBar>
#include <cmath>
#include <cstdio>

#include "engine/slam/map_files.h"
#include "engine/slam/slam_runtime.h"
#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_menu.h"
#include "gui/map_view_2d.h"
#include "gui/mode_toolbar.h"
#include "gui/recent_maps.h"
#include "gui/scripted_drive.h"
#include "gui_test_util.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using slam::SlamMode;
using testing::kShots;
using testing::kWorlds;
using testing::RunUntil;
using Snapshot = std::shared_ptr<const slam::SlamSnapshot>;

const QString kMaps = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/maps");
const QString kSaved = kMaps + "/classroom.cmap";

int OccupiedCells(const OccupancyGrid* grid) {
  if (!grid) return 0;
  int n = 0;
  for (const std::int8_t c : grid->cells) n += c >= 65;
  return n;
}
int OccupiedCells(const Snapshot& s) { return s ? OccupiedCells(s->map.get()) : 0; }

// The map view's pixels above its scale bar (whose ink is as dark as a wall).
QRect MapViewRect(MainWindow* window) {
  const QSize size = window->mapView()->size();
  return QRect(window->mapView()->mapTo(window, QPoint(0, 0)), QSize(size.width(), size.height() - 70));
}

int OccupiedPixels(const QImage& shot, MainWindow* window) {
  return testing::CountColour(shot, MapViewRect(window), palette::kOccupied);
}

class MapConsole : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    QDir(kMaps).removeRecursively();
    QDir().mkpath(kMaps);
    QSettings().remove("maps/recent");  // the tests' own settings (gui_test_main.cc)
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
    ScriptedDrive drive(controller_, ScriptedDrive::TurnThenForwardBack(), /*repeat=*/false);
    drive.Start();
    RunUntil([&] { return drive.finished(); }, 90000);
    if (!RunUntil([] { return OccupiedCells(drawn_) >= 300; }, 30000)) {
      error_ = "the map has " + std::to_string(OccupiedCells(drawn_)) + " occupied cells";
    }
  }
  static void TearDownTestSuite() {
    delete window_;
    delete controller_;
    drawn_.reset();
  }
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  /// The engine's snapshots (the opening one, the saved map, has sequence 0).
  static bool EngineSnapshot(const Snapshot& s) { return s && s->sequence > 0; }

  /// The fraction of the drawn scan's points within 1 px of an occupied
  /// pixel of the map view, in a screenshot with the scan layer hidden.
  static double ScanOnWalls(const QString& name) {
    window_->mapView()->SetLayerVisible(MapLayer::kScan, false);
    const QImage shot = testing::Shoot(window_, name);  // no event is processed since drawn_ was drawn
    window_->mapView()->SetLayerVisible(MapLayer::kScan, true);
    std::vector<QPoint> scan;
    for (const Eigen::Vector2d& p : drawn_->scan_in_map) scan.push_back(testing::MapPixel(window_, p));
    const auto on = testing::CountPointsOnColour(shot, scan, palette::kOccupied, 1);
    std::printf("%s: %d of %d scan points on the map's walls\n", qPrintable(name), on.on, on.total);
    return on.fraction();
  }

  static ConsoleController* controller_;
  static MainWindow* window_;
  static Snapshot drawn_;
  static bool lease_;
  static std::string error_;
};

ConsoleController* MapConsole::controller_ = nullptr;
MainWindow* MapConsole::window_ = nullptr;
Snapshot MapConsole::drawn_;
bool MapConsole::lease_ = false;
std::string MapConsole::error_;

TEST_F(MapConsole, SavesTheMapOffTheGuiThreadAndBothFilesRead) {
  ASSERT_EQ(controller_->mode(), SlamMode::kMapping);
  ASSERT_TRUE(window_->mapMenu()->saveAction()->isEnabled());
  slam::SlamRuntime* runtime = controller_->runtime();
  const int nodes = drawn_->stats.nodes;
  QObject scope;
  QString native, ros_yaml;
  QObject::connect(controller_, &ConsoleController::mapSaved, &scope, [&](const QString& n, const QString& y) {
    native = n;
    ros_yaml = y;
  });
  ASSERT_TRUE(controller_->SaveMap(kSaved)) << controller_->lastError().toStdString();
  // SaveMap returned with the job still running: the export and the files
  // are written off the GUI thread, which goes on drawing meanwhile.
  EXPECT_TRUE(controller_->mapBusy());
  EXPECT_EQ(window_->mapStatusText(), "Map: saving…");
  EXPECT_FALSE(window_->mapMenu()->saveAction()->isEnabled()) << "a second save while one runs";
  const std::uint64_t redraws = window_->mapView()->redraws();
  ASSERT_TRUE(RunUntil([&] { return !controller_->mapBusy(); }, 60000));
  std::printf("saved with %d nodes; %llu redraws while saving\n", nodes,
              static_cast<unsigned long long>(window_->mapView()->redraws() - redraws));
  ASSERT_EQ(native, kSaved) << window_->bannerText().toStdString();
  EXPECT_EQ(ros_yaml, kMaps + "/classroom.yaml");
  EXPECT_TRUE(QFileInfo::exists(kMaps + "/classroom.pgm"));
  EXPECT_EQ(window_->bannerText(), QString());
  EXPECT_EQ(window_->mapStatusText(), "Map: saved to classroom.cmap");
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains(kSaved)) << "where it was saved";
  EXPECT_EQ(controller_->maps().file(), kSaved);
  EXPECT_EQ(controller_->runtime(), runtime) << "saving replaced the engine";
  EXPECT_EQ(controller_->mode(), SlamMode::kMapping);
  EXPECT_EQ(RecentMaps().value(0), kSaved);

  const slam::LoadedMap cmap = slam::LoadMapFile(kSaved.toStdString());
  ASSERT_NE(cmap.archive, nullptr);
  EXPECT_GE(static_cast<int>(cmap.archive->nodes.size()), nodes);
  EXPECT_GE(OccupiedCells(cmap.grid.get()), 300);
  const slam::LoadedMap yaml = slam::LoadMapFile(ros_yaml.toStdString());
  EXPECT_EQ(yaml.archive, nullptr);
  EXPECT_GE(OccupiedCells(yaml.grid.get()), 300);
  EXPECT_NEAR(yaml.grid->limits.width, cmap.grid->limits.width, 2);
  EXPECT_NEAR(yaml.grid->limits.height, cmap.grid->limits.height, 2);
  testing::Shoot(window_, "map_saved");
}

TEST_F(MapConsole, SaveErrorGoesToTheBannerAndLosesNothing) {
  slam::SlamRuntime* runtime = controller_->runtime();
  const QString bad = "/nonexistent-dir/classroom.cmap";
  ASSERT_TRUE(controller_->SaveMap(bad));
  ASSERT_TRUE(RunUntil([&] { return !controller_->mapBusy(); }, 60000));
  EXPECT_TRUE(window_->bannerText().contains("/nonexistent-dir/classroom")) << window_->bannerText().toStdString();
  EXPECT_EQ(controller_->runtime(), runtime);
  EXPECT_EQ(controller_->mode(), SlamMode::kMapping);
  EXPECT_EQ(controller_->maps().file(), kSaved) << "a failed save moved the map's file";
  const std::uint64_t arrived = controller_->snapshotsArrived();
  EXPECT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() > arrived + 5; }, 20000))
      << "mapping stopped after the failed save";
  testing::Shoot(window_, "map_save_error");
}

TEST_F(MapConsole, LocalizesOnTheSavedMapAndTracksWhileTheRobotTurns) {
  ASSERT_TRUE(QFileInfo::exists(kSaved));
  int other_modes = 0, engine_snapshots = 0;
  QObject scope;
  QObject::connect(controller_, &ConsoleController::snapshotReady, &scope, [&](const Snapshot& s) {
    engine_snapshots += EngineSnapshot(s);
    other_modes += s->mode != SlamMode::kLocalization;
  });
  ASSERT_TRUE(controller_->OpenMap(kSaved, SlamMode::kLocalization)) << controller_->lastError().toStdString();
  EXPECT_EQ(controller_->mode(), SlamMode::kLocalization);
  ASSERT_NE(controller_->runtime(), nullptr);
  EXPECT_EQ(controller_->runtime()->mode(), SlamMode::kLocalization);
  EXPECT_EQ(window_->bannerText(), QString());
  // The frozen map is drawn at once, before the localizer's first snapshot.
  ASSERT_FALSE(EngineSnapshot(drawn_));
  EXPECT_GE(OccupiedCells(drawn_), 300);

  ScriptedDrive turn(controller_, {{0.0, 0.6, 40.0, {}}}, /*repeat=*/false);
  turn.Start();
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->tracking == slam::TrackingState::kTracking; },
                       60000))
      << "tracking: " << (drawn_ ? slam::TrackingName(drawn_->tracking) : "no snapshot");
  // It keeps tracking while the robot turns on: a quarter turn further on.
  const double heading = drawn_->map_from_base.theta;
  ASSERT_TRUE(RunUntil([&] { return std::abs(std::remainder(drawn_->map_from_base.theta - heading, 2 * M_PI)) > 1.5; },
                       30000));
  EXPECT_FALSE(turn.finished()) << "the robot had stopped turning";
  EXPECT_EQ(drawn_->tracking, slam::TrackingState::kTracking);
  turn.Stop();
  EXPECT_GE(engine_snapshots, 10);
  EXPECT_EQ(other_modes, 0);
  const QString status = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(status));
  EXPECT_TRUE(status.startsWith("Localizing on classroom.cmap — tracking")) << status.toStdString();
  // The scan lies on the frozen map's walls.
  EXPECT_GE(ScanOnWalls("localization_no_scan"), 0.6);
  testing::Shoot(window_, "localization_tracking");
}

TEST_F(MapConsole, ContinuesMappingOnTheSavedMapWhichShowsAtOnce) {
  ASSERT_TRUE(QFileInfo::exists(kSaved));
  const std::size_t saved_nodes = slam::LoadMapFile(kSaved.toStdString()).archive->nodes.size();
  ASSERT_TRUE(controller_->OpenMap(kSaved, SlamMode::kContinueMapping)) << controller_->lastError().toStdString();
  EXPECT_EQ(controller_->mode(), SlamMode::kContinueMapping);
  EXPECT_EQ(controller_->runtime()->mode(), SlamMode::kContinueMapping);
  // No event was processed since: on screen is the saved map, before the
  // engine has inserted any scan.
  ASSERT_FALSE(EngineSnapshot(drawn_));
  EXPECT_EQ(drawn_->mode, SlamMode::kContinueMapping);
  EXPECT_EQ(drawn_->stats.scans, 0);
  EXPECT_EQ(window_->slamStatusText(), "Continuing classroom.cmap — waiting for the first scan");
  const QImage at_once = testing::Shoot(window_, "continue_at_once");
  const int occupied = OccupiedPixels(at_once, window_);
  std::printf("continue mapping: %d occupied pixels before the first scan\n", occupied);
  EXPECT_GE(occupied, 500);

  // The engine's snapshots: the saved graph in them, the map still drawn.
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->stats.scans >= 5; }, 30000));
  EXPECT_EQ(drawn_->mode, SlamMode::kContinueMapping);
  ASSERT_NE(drawn_->global, nullptr);
  EXPECT_GE(drawn_->global->nodes.size(), saved_nodes);
  EXPECT_GE(OccupiedPixels(testing::Shoot(window_, "continue_mapping"), window_), 500);
  // Reopened, the map in use keeps the robot where it is: the scan lies on the saved walls.
  EXPECT_GE(ScanOnWalls("continue_mapping_no_scan"), 0.6);
  const QString status = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(status));
  EXPECT_TRUE(status.startsWith("Continuing classroom.cmap — ")) << status.toStdString();
}

TEST_F(MapConsole, BadMapFilesShowTheBannerAndTheModeAndMapStay) {
  ASSERT_TRUE(QFileInfo::exists(kSaved));
  const SlamMode mode = controller_->mode();
  slam::SlamRuntime* runtime = controller_->runtime();
  const QString file = controller_->maps().file();
  const QString truncated = kMaps + "/truncated.cmap";
  QFile::remove(truncated);
  ASSERT_TRUE(QFile::copy(kSaved, truncated));
  QFile cut(truncated);
  ASSERT_TRUE(cut.resize(QFileInfo(kSaved).size() / 2));
  struct Case {
    QString path;
    SlamMode mode;
    QString says;
  };
  const Case cases[] = {
      {truncated, SlamMode::kLocalization, "truncated.cmap"},
      {truncated, SlamMode::kContinueMapping, "truncated.cmap"},
      {kWorlds + "/classroom.yaml", SlamMode::kLocalization, "classroom.yaml"},  // a world, not a map
      {kMaps + "/classroom.yaml", SlamMode::kContinueMapping, ".cmap"},          // map_server: localize only
      {kMaps + "/missing.cmap", SlamMode::kLocalization, "missing.cmap"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path.toStdString());
    EXPECT_FALSE(controller_->OpenMap(c.path, c.mode));
    const QString banner = window_->bannerText();
    std::printf("banner: %s\n", qPrintable(banner));
    EXPECT_TRUE(banner.contains(c.says)) << banner.toStdString();
    EXPECT_EQ(controller_->mode(), mode);
    EXPECT_EQ(controller_->runtime(), runtime);
    EXPECT_EQ(controller_->maps().file(), file);
  }
  // The map on screen stays, and the engine goes on.
  const std::uint64_t arrived = controller_->snapshotsArrived();
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() > arrived + 3; }, 20000));
  const QImage shot = testing::Shoot(window_, "map_open_error");
  EXPECT_GE(OccupiedPixels(shot, window_), 500);
}

TEST_F(MapConsole, ModeToolbarSwitchesAndDisablesWhatMakesNoSense) {
  ModeToolbar* bar = window_->modeToolbar();
  ASSERT_EQ(controller_->mode(), SlamMode::kContinueMapping);
  ASSERT_TRUE(RunUntil([] { return controller_->maps().hasNodes(); }, 20000));
  EXPECT_TRUE(bar->action(SlamMode::kContinueMapping)->isChecked());
  EXPECT_TRUE(bar->action(SlamMode::kMapping)->isEnabled());
  EXPECT_TRUE(bar->action(SlamMode::kLocalization)->isEnabled());
  // Localization on the map being built: exported on the spot, off the GUI thread.
  bar->action(SlamMode::kLocalization)->trigger();
  EXPECT_TRUE(controller_->mapBusy());
  EXPECT_FALSE(bar->action(SlamMode::kMapping)->isEnabled()) << "switchable while exporting";
  ASSERT_TRUE(RunUntil([] { return controller_->mode() == SlamMode::kLocalization; }, 60000))
      << window_->bannerText().toStdString();
  EXPECT_TRUE(bar->action(SlamMode::kLocalization)->isChecked());
  EXPECT_TRUE(bar->action(SlamMode::kContinueMapping)->isEnabled());
  EXPECT_TRUE(controller_->maps().unsaved()) << "the continued map was never saved";
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->tracking == slam::TrackingState::kTracking; },
                       30000));
  EXPECT_TRUE(window_->slamStatusText().startsWith("Localizing on classroom.cmap — tracking"));
  EXPECT_EQ(window_->mapStatusText(), "Map: classroom.cmap, unsaved changes");
  testing::Shoot(window_, "mode_localization_exported");

  // A new map: nothing to continue, and nothing to localize on until a node is mapped.
  ASSERT_TRUE(controller_->NewMap());
  EXPECT_TRUE(bar->action(SlamMode::kMapping)->isChecked());
  EXPECT_FALSE(bar->action(SlamMode::kContinueMapping)->isEnabled());
  EXPECT_FALSE(bar->action(SlamMode::kLocalization)->isEnabled());
  EXPECT_FALSE(controller_->maps().unsaved());
  EXPECT_EQ(controller_->maps().file(), QString());
  EXPECT_TRUE(RunUntil([&] { return bar->action(SlamMode::kLocalization)->isEnabled(); }, 20000));
  EXPECT_TRUE(RunUntil([] { return window_->slamStatusText().startsWith("Mapping — "); }, 20000))
      << window_->slamStatusText().toStdString();
}

TEST_F(MapConsole, RecentMapsKeepsTheFiveNewestFirst) {
  EXPECT_EQ(RecentMaps().value(0), kSaved) << "the map opened and saved last";
  for (int i = 0; i < 7; ++i) RememberMap(kMaps + QString("/recent%1.cmap").arg(i));
  RememberMap(kMaps + "/recent3.cmap");  // again: to the front, not twice
  const QStringList recent = RecentMaps();
  ASSERT_EQ(recent.size(), kMaxRecentMaps);
  EXPECT_EQ(recent[0], kMaps + "/recent3.cmap");
  EXPECT_EQ(recent[1], kMaps + "/recent6.cmap");
  EXPECT_EQ(recent[4], kMaps + "/recent2.cmap");
  EXPECT_EQ(recent.count(kMaps + "/recent3.cmap"), 1);
}

// A console process of its own; the suite's robot stops first (two consoles
// mapping at once would starve each other on two cores).
QProcess* RunConsole(const QStringList& args) {
  auto* console = new QProcess;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", kMaps + "/config");  // not the user's recent maps
  console->setProcessEnvironment(env);
  console->start(QStringLiteral(CLASSMATE_CONSOLE_BINARY), args);
  console->waitForFinished(120000);
  return console;
}

TEST_F(MapConsole, CommandLineStartsLocalizedOnTheMap) {
  ASSERT_TRUE(QFileInfo::exists(kSaved));
  controller_->Stop();
  const QString out = kShots + "/cli_localization.png";
  QFile::remove(out);
  std::unique_ptr<QProcess> console(RunConsole(
      {"--map", kSaved, "--mode", "localization", "--screenshot", out, "--after", "8", "--size", "1200x700"}));
  const QString stdout_text = QString::fromLocal8Bit(console->readAllStandardOutput());
  EXPECT_EQ(console->exitCode(), 0) << console->readAllStandardError().toStdString();
  std::printf("%s", qPrintable(stdout_text));
  EXPECT_TRUE(stdout_text.contains("status: Localizing on classroom.cmap — ")) << stdout_text.toStdString();
  const QImage shot(out);
  ASSERT_FALSE(shot.isNull());
  const int occupied = testing::CountColour(shot, QRect(0, 0, shot.width() / 2, shot.height() - 100),
                                            palette::kOccupied);
  EXPECT_GE(occupied, 500) << "the saved map is not drawn";
  EXPECT_TRUE(QFileInfo::exists(kMaps + "/config/Classmate/classmate-console.conf")) << "recent maps not kept";
}

TEST_F(MapConsole, CommandLineBadMapExitsOneWithTheMessage) {
  ASSERT_TRUE(QFileInfo::exists(kMaps + "/truncated.cmap"));
  std::unique_ptr<QProcess> cut(RunConsole({"--map", kMaps + "/truncated.cmap", "--screenshot", kShots + "/x.png"}));
  EXPECT_EQ(cut->exitCode(), 1);
  const QString cut_error = QString::fromLocal8Bit(cut->readAllStandardError());
  EXPECT_TRUE(cut_error.contains("truncated.cmap")) << cut_error.toStdString();
  std::unique_ptr<QProcess> ros(RunConsole({"--map", kMaps + "/classroom.yaml", "--mode", "continue"}));
  EXPECT_EQ(ros->exitCode(), 1);
  EXPECT_TRUE(QString::fromLocal8Bit(ros->readAllStandardError()).contains(".cmap"));
  std::unique_ptr<QProcess> mode(RunConsole({"--map", kSaved, "--mode", "sideways"}));
  EXPECT_EQ(mode->exitCode(), 2);
  EXPECT_TRUE(QString::fromLocal8Bit(mode->readAllStandardError()).contains("--mode"));
}

}  // namespace
}  // namespace classmate::gui
