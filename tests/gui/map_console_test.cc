// The console's map modes and map files, on the built-in robot's classroom
// (the fixture maps the room once: map_console_fixture.h). In order: saves
// the map off the GUI thread and reads its files back; fails to save
// into a directory it may not write and half-way through a file (nothing
// partial is left, the old files stay, mapping goes on); localizes on the
// saved .cmap while the robot turns, against the simulator's ground truth,
// by scan matching and by seed 000's fused particle filter on the landmarks
// saved beside it; continues mapping it (the saved map shows at once and
// stays in the map); opens bad files (the banner names them, nothing
// changes); switches modes on the toolbar; localizes globally on the
// map_server map; opens a map whose landmark file is cut (the laser alone);
// and starts console processes on the map from the command line.

#include <sys/resource.h>

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QStatusBar>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <set>

#include "engine/localization/landmark_keyframes.h"
#include "engine/slam/map_files.h"
#include "engine/slam/slam_runtime.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_menu.h"
#include "gui/map_view_2d.h"
#include "gui/mode_toolbar.h"
#include "gui/recent_maps.h"
#include "gui/scripted_drive.h"
#include "gui/screenshot.h"
#include "gui/navigation_session.h"
#include "gui/navigation_toolbar.h"
#include "gui/scene_view_3d.h"
#include "gui/site_document.h"
#include "engine/cloud/cloud_mapper.h"
#include "engine/io/ply_file.h"
#include "engine/nav/navigator.h"
#include "engine/world/world.h"
#include "gui_test_util.h"
#include "map_console_fixture.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using slam::SlamMode;
using testing::FilesIn;
using testing::kMaps;
using testing::kSaved;
using testing::kShots;
using testing::kUnwritable;
using testing::kWorlds;
using testing::MapConsole;
using testing::OccupiedCells;
using testing::OccupiedKept;
using testing::PoseErrors;
using testing::RunUntil;
using testing::Snapshot;

QByteArray ReadAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The map, its map_server copy, and the camera's landmarks for seed 000's fused localizer.
const QStringList kSavedFiles = {"classroom.cmap", "classroom.landmarks", "classroom.pgm", "classroom.yaml"};

TEST_F(MapConsole, SavesTheMapOffTheGuiThreadAsCmapYamlAndPgm) {
  ASSERT_EQ(controller_->mode(), SlamMode::kMapping);
  ASSERT_TRUE(window_->mapMenu()->saveAction()->isEnabled());
  slam::SlamRuntime* runtime = controller_->runtime();
  const Snapshot shown = drawn_;
  QString ros_yaml;
  QObject scope;
  QObject::connect(controller_, &ConsoleController::mapSaved, &scope,
                   [&](const QString&, const QString& y) { ros_yaml = y; });
  ASSERT_EQ(Save(kSaved), kSaved) << window_->bannerText().toStdString();
  EXPECT_EQ(ros_yaml, kMaps + "/classroom.yaml");
  EXPECT_EQ(FilesIn(kMaps), kSavedFiles) << "no temporary file is left";
  EXPECT_EQ(window_->bannerText(), QString());
  EXPECT_EQ(window_->mapStatusText(), "Map: saved to classroom.cmap");
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains(kSaved)) << "where it was saved";
  EXPECT_EQ(controller_->maps().file(), kSaved);
  EXPECT_FALSE(controller_->maps().unsaved());
  EXPECT_EQ(controller_->runtime(), runtime) << "saving replaced the engine";
  EXPECT_EQ(controller_->mode(), SlamMode::kMapping);
  EXPECT_EQ(RecentMaps().value(0), kSaved);

  // Both files hold the map on screen: its walls are the saved map's walls.
  const slam::LoadedMap cmap = slam::LoadMapFile(kSaved.toStdString());
  ASSERT_NE(cmap.archive, nullptr);
  EXPECT_GE(cmap.archive->nodes.size(), shown->global ? shown->global->nodes.size() : 1u);
  const slam::LoadedMap yaml = slam::LoadMapFile(ros_yaml.toStdString());
  EXPECT_EQ(yaml.archive, nullptr);
  for (const slam::LoadedMap* m : {&cmap, &yaml}) {
    EXPECT_GE(OccupiedCells(m->grid.get()), 300);
    const double kept = OccupiedKept(*shown->map, *m->grid, 0.1);
    std::printf("%.1f %% of the occupied cells shown are in the saved map\n", 100.0 * kept);
    EXPECT_GE(kept, 0.9);
  }
  // The landmarks the camera saw while mapping, beside the map.
  const auto landmarks = localization::LoadLandmarkFile((kMaps + "/classroom.landmarks").toStdString());
  ASSERT_NE(landmarks, nullptr);
  std::printf("%zu visual landmarks saved beside the map\n", landmarks->size());
  EXPECT_GE(landmarks->size(), 200u);
  testing::Shoot(window_, "map_saved");
}

// The camera's 3D map grows while the robot maps, is drawn in the 3D view,
// and exports as a PLY file; an export that cannot be written says so and
// leaves no file.
TEST_F(MapConsole, TheCameraBuildsA3DMapThatTheViewShowsAndExportsAsPly) {
  ASSERT_EQ(controller_->mode(), SlamMode::kMapping);
  ASSERT_TRUE(RunUntil([] { return controller_->latestCloud() && controller_->latestCloud()->stats.keyframes >= 5; },
                       30000));
  const auto cloud = controller_->latestCloud();
  std::printf("3D map: %zu points, %d keyframes (%llu frames offered, %llu too close, %llu with nothing new)\n",
              cloud->points->size(), cloud->stats.keyframes,
              static_cast<unsigned long long>(cloud->stats.frames_offered),
              static_cast<unsigned long long>(cloud->stats.frames_too_close),
              static_cast<unsigned long long>(cloud->stats.frames_nothing_new));
  EXPECT_GE(cloud->points->size(), 20000u);
  EXPECT_EQ(window_->sceneView()->cloudPoints(), cloud->points->size());
  // The points lie in the room: inside the world's walls, from the floor to 2.5 m.
  const Eigen::AlignedBox2d room = controller_->world()->Bounds();
  int inside = 0;
  for (const ColouredPoint& p : *cloud->points) {
    inside += room.exteriorDistance(p.xyz.head<2>().cast<double>()) < 0.1 && p.xyz.z() > -0.1f && p.xyz.z() < 2.6f;
  }
  EXPECT_GE(inside, static_cast<int>(0.98 * static_cast<double>(cloud->points->size())));
  // The 3D view draws them: coloured pixels that the view without the cloud lacks.
  const QImage with = testing::Shoot(window_, "cloud_3d_view");
  window_->sceneView()->SetCloudVisible(false);
  const QImage without = GrabWindow(window_);
  window_->sceneView()->SetCloudVisible(true);
  const QRect view(window_->sceneView()->mapTo(window_, QPoint(0, 0)), window_->sceneView()->size());
  int changed = 0;
  for (int y = view.top(); y <= view.bottom(); y += 2)
    for (int x = view.left(); x <= view.right(); x += 2) changed += with.pixel(x, y) != without.pixel(x, y);
  std::printf("%d sampled pixels of the 3D view are the cloud's\n", changed);
  EXPECT_GE(changed, 2000);

  const QString ply = kMaps + "/room.ply";
  ASSERT_TRUE(controller_->ExportCloud(ply)) << controller_->lastError().toStdString();
  const std::vector<ColouredPoint> read = io::ReadPly(ply.toStdString());
  EXPECT_EQ(read.size(), controller_->latestCloud()->points->size());
  EXPECT_FALSE(controller_->ExportCloud(kMaps + "/no/such/folder/room.ply"));
  EXPECT_TRUE(controller_->lastError().startsWith("Could not export the 3D map")) << controller_->lastError().toStdString();
  EXPECT_FALSE(QFileInfo::exists(kMaps + "/no/such/folder/room.ply"));
  QFile::remove(ply);
}

TEST_F(MapConsole, SaveIntoAnUnwritableDirectoryLeavesNoFileAndMappingGoesOn) {
  ASSERT_TRUE(QDir().mkpath(kUnwritable));
  ASSERT_TRUE(testing::SetWritable(kUnwritable, false));
  if (testing::CanCreateFileIn(kUnwritable)) GTEST_SKIP() << "cannot make a directory unwritable here";
  slam::SlamRuntime* runtime = controller_->runtime();
  const QString target = kUnwritable + "/classroom.cmap";
  EXPECT_EQ(Save(target), QString());
  const QString banner = window_->bannerText();
  std::printf("banner: %s\n", qPrintable(banner));
  EXPECT_TRUE(banner.startsWith("Could not save the map: " + target)) << banner.toStdString();
  EXPECT_EQ(FilesIn(kUnwritable), QStringList()) << "a partial file was left";
  EXPECT_EQ(controller_->runtime(), runtime);
  EXPECT_EQ(controller_->mode(), SlamMode::kMapping);
  EXPECT_EQ(controller_->maps().file(), kSaved) << "a failed save moved the map's file";
  EXPECT_TRUE(EngineGoesOn()) << "mapping stopped after the failed save";
  testing::Shoot(window_, "map_save_error");
  EXPECT_TRUE(testing::SetWritable(kUnwritable, true));
  EXPECT_TRUE(QDir().rmdir(kUnwritable));
}

// A write that fails part-way (a file size limit, as a full disk would): the
// files saved before are as they were, and nothing partial is beside them.
TEST_F(MapConsole, SaveThatFailsHalfWayKeepsTheSavedFiles) {
  const QByteArray cmap = ReadAll(kSaved), pgm = ReadAll(kMaps + "/classroom.pgm"),
                   landmarks = ReadAll(kMaps + "/classroom.landmarks");
  ASSERT_GT(cmap.size(), 8192);
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  void (*old_handler)(int) = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const QString saved = Save(kSaved);
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(saved, QString());
  EXPECT_TRUE(window_->bannerText().startsWith("Could not save the map: " + kSaved))
      << window_->bannerText().toStdString();
  EXPECT_EQ(ReadAll(kSaved), cmap) << "the saved map was damaged";
  EXPECT_EQ(ReadAll(kMaps + "/classroom.pgm"), pgm);
  EXPECT_EQ(ReadAll(kMaps + "/classroom.landmarks"), landmarks);
  EXPECT_EQ(FilesIn(kMaps), kSavedFiles) << "a partial file was left";
  EXPECT_EQ(controller_->mode(), SlamMode::kMapping);
  EXPECT_TRUE(EngineGoesOn());
}

TEST_F(MapConsole, LocalizesOnTheSavedMapAndTracksTheTruePose) {
  const Opened opened = Open(kSaved, SlamMode::kLocalization);
  ASSERT_TRUE(opened.ok) << window_->bannerText().toStdString();
  int other_modes = 0, engine_snapshots = 0;
  QObject scope;
  QObject::connect(controller_, &ConsoleController::snapshotReady, &scope, [&](const Snapshot& s) {
    engine_snapshots += EngineSnapshot(s);
    other_modes += s->mode != SlamMode::kLocalization;
  });
  PoseErrors errors;
  WatchTruth(&scope, SlamMode::kLocalization, &errors);
  EXPECT_EQ(controller_->mode(), SlamMode::kLocalization);
  EXPECT_EQ(controller_->runtime()->mode(), SlamMode::kLocalization);
  EXPECT_EQ(window_->bannerText(), QString());
  EXPECT_EQ(window_->mapStatusText(), "Map: classroom.cmap");
  // The frozen map is drawn at once, before the localizer's first snapshot.
  ASSERT_FALSE(EngineSnapshot(opened.at_once));
  EXPECT_GE(OccupiedCells(opened.at_once->map.get()), 300);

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
  ExpectOnTheTruth(errors, 10);
  const QString status = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(status));
  EXPECT_TRUE(status.startsWith("Localizing on classroom.cmap — tracking")) << status.toStdString();
  EXPECT_GE(ScanOnWalls("localization_no_scan"), 0.6);
  testing::Shoot(window_, "localization_tracking");
}

// Seed 000's fused model in the console: the particle filter weighs each
// particle by the laser (U) and by the camera's matches with the landmarks
// saved beside the map (V), and tracks the true pose.
TEST_F(MapConsole, ParticleFilterLocalizesWithTheLaserAndTheSavedLandmarks) {
  controller_->SetParticleLocalizer(true);
  const Opened opened = Open(kSaved, SlamMode::kLocalization);
  ASSERT_TRUE(opened.ok) << window_->bannerText().toStdString();
  EXPECT_EQ(window_->bannerText(), QString());
  ASSERT_NE(controller_->maps().landmarks(), nullptr);
  PoseErrors errors;
  QObject scope;
  WatchTruth(&scope, SlamMode::kLocalization, &errors);
  int most_matches = 0;
  QObject::connect(controller_, &ConsoleController::snapshotReady, &scope, [&](const Snapshot& s) {
    if (EngineSnapshot(s)) most_matches = std::max(most_matches, s->stats.visual_matches);
  });
  ScriptedDrive turn(controller_, {{0.0, 0.6, 30.0, {}}}, /*repeat=*/false);
  turn.Start();
  ASSERT_TRUE(RunUntil([&] { return errors.n >= 30 && EngineSnapshot(drawn_) && drawn_->stats.camera_frames >= 20; },
                       60000))
      << "tracking: " << (drawn_ ? slam::TrackingName(drawn_->tracking) : "no snapshot");
  turn.Stop();
  const slam::SnapshotStats& st = drawn_->stats;
  std::printf("fused: %d landmarks, %d frames weighed, up to %d matches a frame\n", st.landmarks, st.camera_frames,
              most_matches);
  EXPECT_EQ(st.landmarks, static_cast<int>(controller_->maps().landmarks()->size()));
  // The landmarks are made by a live mapping run, so they differ run to run:
  // the best frame matched 19-32 of them over five runs (one under CI's load).
  EXPECT_GE(most_matches, 12) << "the camera matched too little of what it saw while mapping";
  ExpectOnTheTruth(errors, 30);
  const QString status = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(status));
  EXPECT_TRUE(status.startsWith("Localizing on classroom.cmap — tracking")) << status.toStdString();
  EXPECT_TRUE(status.contains("laser + camera:")) << status.toStdString();
  testing::Shoot(window_, "localization_fused");

  controller_->SetParticleLocalizer(false);
}

TEST_F(MapConsole, ContinuesMappingTheSavedMapWhichShowsAtOnceAndStays) {
  const slam::LoadedMap saved = slam::LoadMapFile(kSaved.toStdString());
  const Opened opened = Open(kSaved, SlamMode::kContinueMapping, "continue_at_once");
  ASSERT_TRUE(opened.ok) << window_->bannerText().toStdString();
  EXPECT_EQ(controller_->mode(), SlamMode::kContinueMapping);
  EXPECT_EQ(controller_->runtime()->mode(), SlamMode::kContinueMapping);
  // On screen as the mode starts: the saved map, before the engine inserted a scan.
  ASSERT_FALSE(EngineSnapshot(opened.at_once));
  EXPECT_EQ(opened.at_once->mode, SlamMode::kContinueMapping);
  const int occupied = OccupiedPixels(opened.shot);
  std::printf("continue mapping: %d occupied pixels before the first scan\n", occupied);
  EXPECT_GE(occupied, 500);

  // The robot turns; the engine maps on, and its own map holds the saved one.
  PoseErrors errors;
  QObject scope;
  WatchTruth(&scope, SlamMode::kContinueMapping, &errors);
  ScriptedDrive turn(controller_, {{0.0, -0.5, 20.0, {}}}, /*repeat=*/false);
  turn.Start();
  ASSERT_TRUE(RunUntil(
      [&] {
        return EngineSnapshot(drawn_) && drawn_->stats.nodes >= 5 && errors.n >= 10 &&
               drawn_->map != opened.at_once->map;
      },
      40000));
  turn.Stop();
  EXPECT_EQ(drawn_->mode, SlamMode::kContinueMapping);
  ASSERT_NE(drawn_->global, nullptr);
  std::set<int> graph;
  for (const auto& submap : drawn_->global->submaps) graph.insert(submap.first);
  for (const ArchivedSubmap& s : saved.archive->submaps) EXPECT_EQ(graph.count(s.id), 1u) << "saved submap " << s.id;
  const double kept = OccupiedKept(*saved.grid, *drawn_->map, 0.1);
  std::printf("%.1f %% of the saved map's occupied cells are in the continued map\n", 100.0 * kept);
  EXPECT_GE(kept, 0.9);
  ExpectOnTheTruth(errors, 10);  // reopened, the map in use keeps the robot where it is
  EXPECT_GE(ScanOnWalls("continue_mapping_no_scan"), 0.6);
  const QString status = window_->slamStatusText();
  std::printf("status line: %s\n", qPrintable(status));
  EXPECT_TRUE(status.startsWith("Continuing classroom.cmap — ")) << status.toStdString();
  EXPECT_EQ(window_->mapStatusText(), "Map: classroom.cmap, unsaved changes");

  // Saved, the continued map holds the old graph and the new nodes.
  const QString continued = kMaps + "/continued.cmap";
  ASSERT_EQ(Save(continued), continued) << window_->bannerText().toStdString();
  const MapArchive& again = *slam::LoadMapFile(continued.toStdString()).archive;
  EXPECT_GT(again.nodes.size(), saved.archive->nodes.size());
  EXPECT_GE(again.submaps.size(), saved.archive->submaps.size());
}

TEST_F(MapConsole, BadMapFilesShowTheBannerAndTheModeAndMapStay) {
  const SlamMode mode = controller_->mode();
  slam::SlamRuntime* runtime = controller_->runtime();
  const QString file = controller_->maps().file();
  const std::shared_ptr<const OccupancyGrid> map = drawn_->map;
  ASSERT_NE(map, nullptr);
  const QString truncated = kMaps + "/truncated.cmap", foreign = kMaps + "/foreign.cmap";
  ASSERT_TRUE(QFile::copy(kSaved, truncated));
  ASSERT_TRUE(QFile(truncated).resize(QFileInfo(kSaved).size() / 2));
  ASSERT_TRUE(QFile::copy(kShots + "/map_saved.png", foreign));  // an image named like a map
  struct Case {
    QString path;
    SlamMode mode;
    QString says;
  };
  const Case cases[] = {
      {truncated, SlamMode::kLocalization, truncated + ": byte "},
      {truncated, SlamMode::kContinueMapping, truncated + ": byte "},
      {foreign, SlamMode::kLocalization, foreign + ": not a Classmate map"},
      {kWorlds + "/classroom.yaml", SlamMode::kLocalization, "classroom.yaml"},  // a world, not a map
      {kMaps + "/classroom.yaml", SlamMode::kContinueMapping, ".cmap"},          // map_server: localize only
      {kMaps + "/missing.cmap", SlamMode::kLocalization, "missing.cmap"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.path.toStdString());
    EXPECT_FALSE(Open(c.path, c.mode).ok);
    const QString banner = window_->bannerText();
    std::printf("banner: %s\n", qPrintable(banner));
    EXPECT_TRUE(banner.contains(c.says)) << banner.toStdString();
    EXPECT_EQ(controller_->mode(), mode);
    EXPECT_EQ(controller_->runtime(), runtime);
    EXPECT_EQ(controller_->maps().file(), file);
  }
  EXPECT_FALSE(controller_->OpenMap(kSaved, SlamMode::kMapping)) << "mapping is New map, not a file";
  // The map on screen stays, and the engine goes on.
  EXPECT_TRUE(EngineGoesOn());
  EXPECT_GE(OccupiedKept(*map, *drawn_->map, 0.1), 0.9);
  EXPECT_GE(OccupiedPixels(testing::Shoot(window_, "map_open_error")), 500);
}

TEST_F(MapConsole, ModeToolbarSwitchesAndDisablesWhatMakesNoSense) {
  ModeToolbar* bar = window_->modeToolbar();
  ASSERT_EQ(controller_->mode(), SlamMode::kContinueMapping);
  ASSERT_TRUE(RunUntil([] { return controller_->maps().hasNodes(); }, 20000));
  slam::SlamRuntime* runtime = controller_->runtime();
  bar->action(SlamMode::kContinueMapping)->trigger();  // the mode in use: nothing happens
  EXPECT_EQ(controller_->runtime(), runtime);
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
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->tracking == slam::TrackingState::kTracking; },
                       30000));
  EXPECT_TRUE(window_->slamStatusText().startsWith("Localizing on continued.cmap — tracking"));
  EXPECT_EQ(window_->mapStatusText(), controller_->maps().unsaved() ? "Map: continued.cmap, unsaved changes"
                                                                     : "Map: saved to continued.cmap");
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

// A point between 0.5 and 1.5 m from `from` whose surroundings (0.35 m) the
// map has seen and holds more likely free than not (a map of a few scans
// from one place is unsure: 41 %), nearest first; NaN when there is none.
Eigen::Vector2d FreeFloorNear(const OccupancyGrid& map, const Eigen::Vector2d& from) {
  auto free_around = [&map](const Eigen::Vector2d& p) {
    for (double dy = -0.35; dy <= 0.35; dy += 0.05)
      for (double dx = -0.35; dx <= 0.35; dx += 0.05) {
        const std::int8_t c = map.at(map.limits.CellOf(p + Eigen::Vector2d(dx, dy)));
        if (c < 0 || c >= 50) return false;
      }
    return true;
  };
  for (double r = 0.5; r <= 1.5; r += 0.1)
    for (int k = 0; k < 24; ++k) {
      const Eigen::Vector2d p = from + r * Eigen::Vector2d(std::cos(k * M_PI / 12), std::sin(k * M_PI / 12));
      if (free_around(p)) return p;
    }
  return Eigen::Vector2d(NAN, NAN);
}

// Navigation mode: localization on the map being built (exported), with
// trips allowed once the robot has found its place; Localization mode only
// finds it and refuses trips, and switching between the two keeps the localizer.
TEST_F(MapConsole, NavigationModeSendsTheRobotOnceLocalizedAndLocalizationModeDoesNot) {
  ModeToolbar* bar = window_->modeToolbar();
  ASSERT_EQ(controller_->mode(), SlamMode::kMapping);
  ASSERT_TRUE(RunUntil([] { return controller_->CanSwitchToNavigation(); }, 20000));
  ASSERT_TRUE(bar->navigationAction()->isEnabled());
  // Turning in place, the robot maps the room around it and then finds its place on that map.
  ScriptedDrive turn(controller_, {{0.0, 0.6, 30.0, {}}}, /*repeat=*/false);
  turn.Start();
  ASSERT_TRUE(RunUntil([] { return drawn_ && drawn_->stats.nodes >= 8; }, 30000));
  bar->navigationAction()->trigger();
  ASSERT_TRUE(RunUntil([] { return controller_->navigating() && !controller_->mapBusy(); }, 60000))
      << window_->bannerText().toStdString();
  EXPECT_EQ(controller_->mode(), SlamMode::kLocalization);
  EXPECT_TRUE(bar->navigationAction()->isChecked());
  EXPECT_FALSE(bar->action(SlamMode::kLocalization)->isChecked());
  EXPECT_TRUE(bar->action(SlamMode::kLocalization)->isEnabled());
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->tracking == slam::TrackingState::kTracking; },
                       30000));
  turn.Stop();
  testing::Settle(500);
  const Rigid2 at = drawn_->map_from_base;
  const Eigen::Vector2d goal = FreeFloorNear(*drawn_->map, at.translation());
  ASSERT_TRUE(std::isfinite(goal.x())) << "no free floor near the robot";
  const nav::MissionStatus sent = window_->navigationToolbar()->GoTo(goal.x(), goal.y(), at.theta);
  EXPECT_NE(sent.outcome, nav::Outcome::kUnreachable) << sent.reason;
  // A localizer that loses the robot stops the trip (here at once: no grace).
  NavigationSession* nav = controller_->navigation();
  if (nav->status().active()) {
    const double grace = nav->lost_grace;
    nav->lost_grace = 0.0;
    nav->OnTracking(slam::TrackingState::kLost);
    nav->lost_grace = grace;
    EXPECT_EQ(nav->status().outcome, nav::Outcome::kStopped);
    EXPECT_NE(nav->status().reason.find("lost its place"), std::string::npos) << nav->status().reason;
  }
  nav->Cancel();

  // Localization: the same localizer goes on; trips are refused with the reason.
  slam::SlamRuntime* localizer = controller_->runtime();
  bar->action(SlamMode::kLocalization)->trigger();
  EXPECT_FALSE(controller_->navigating());
  EXPECT_EQ(controller_->runtime(), localizer) << "the localizer was restarted";
  EXPECT_TRUE(bar->action(SlamMode::kLocalization)->isChecked());
  const nav::MissionStatus refused = window_->navigationToolbar()->GoTo(goal.x(), goal.y(), at.theta);
  EXPECT_EQ(refused.outcome, nav::Outcome::kUnreachable);
  EXPECT_NE(refused.reason.find("Navigation"), std::string::npos) << refused.reason;
  bar->navigationAction()->trigger();
  EXPECT_TRUE(controller_->navigating());
  EXPECT_EQ(controller_->runtime(), localizer);
  testing::Shoot(window_, "mode_navigation");
}

// The teacher's map edits are painted into the map the localizer matches
// against, not only into what the views draw and the navigator plans on.
TEST_F(MapConsole, MapEditsReachTheLocalizersMap) {
  ASSERT_EQ(controller_->mode(), SlamMode::kLocalization);
  ASSERT_TRUE(EngineSnapshot(drawn_) && drawn_->map);
  // A short wall painted on free floor about a metre from the robot.
  const Rigid2 at = drawn_->map_from_base;
  const OccupancyGrid& before = *controller_->runtime()->LatestSnapshot()->map;
  const Eigen::Vector2d centre = FreeFloorNear(before, at.translation());
  ASSERT_TRUE(std::isfinite(centre.x())) << "no free floor near the robot";
  slam::SlamRuntime* old = controller_->runtime();
  nav::MapEdit wall;
  wall.paint = nav::MapEdit::Paint::kWall;
  wall.line = true;
  wall.radius = 0.03;
  wall.points = {centre + Eigen::Vector2d(-0.2, 0.0), centre + Eigen::Vector2d(0.2, 0.0)};
  ASSERT_EQ(controller_->site()->AddEdit(wall), "");
  // Once the edits rest, localization starts again on the edited map, from where the robot is.
  ASSERT_TRUE(RunUntil([&] { return controller_->runtime() != old && controller_->runtime()->LatestSnapshot(); },
                       20000));
  const OccupancyGrid& after = *controller_->runtime()->LatestSnapshot()->map;
  EXPECT_EQ(after.at(after.limits.CellOf(centre)), 100);
  EXPECT_EQ(controller_->mode(), SlamMode::kLocalization);
  EXPECT_TRUE(controller_->navigating()) << "navigation mode stays";
  ASSERT_TRUE(RunUntil([] { return EngineSnapshot(drawn_) && drawn_->tracking == slam::TrackingState::kTracking; },
                       30000));
  // Undone: the localizer's map loses it again.
  old = controller_->runtime();
  controller_->site()->undoStack()->undo();
  ASSERT_TRUE(RunUntil([&] { return controller_->runtime() != old && controller_->runtime()->LatestSnapshot(); },
                       20000));
  const OccupancyGrid& undone = *controller_->runtime()->LatestSnapshot()->map;
  EXPECT_EQ(undone.at(undone.limits.CellOf(centre)), before.at(before.limits.CellOf(centre)));
}

// A map_server map has no saved pose: the localizer searches the whole map.
TEST_F(MapConsole, LocalizesGloballyOnTheMapServerMap) {
  ASSERT_TRUE(Open(kMaps + "/classroom.yaml", SlamMode::kLocalization).ok) << window_->bannerText().toStdString();
  PoseErrors errors;
  QObject scope;
  WatchTruth(&scope, SlamMode::kLocalization, &errors);
  QString first_status;  // what the status line said on the localizer's first snapshot
  QObject::connect(controller_, &ConsoleController::snapshotReady, &scope, [&](const Snapshot& s) {
    if (first_status.isEmpty() && EngineSnapshot(s)) first_status = window_->slamStatusText();
  });
  EXPECT_FALSE(window_->mapMenu()->saveAction()->isEnabled()) << "a map_server map has nothing to save";
  EXPECT_FALSE(window_->modeToolbar()->action(SlamMode::kContinueMapping)->isEnabled());
  ScriptedDrive turn(controller_, {{0.0, 0.4, 30.0, {}}}, /*repeat=*/false);
  turn.Start();
  ASSERT_TRUE(RunUntil([&] { return errors.n >= 20; }, 60000))
      << "tracking: " << (drawn_ ? slam::TrackingName(drawn_->tracking) : "no snapshot");
  turn.Stop();
  std::printf("first: %s\n", qPrintable(first_status));
  EXPECT_TRUE(first_status.startsWith("Localizing on classroom.yaml — initializing: looking for the robot"))
      << first_status.toStdString();
  ExpectOnTheTruth(errors, 20);
  EXPECT_TRUE(window_->slamStatusText().startsWith("Localizing on classroom.yaml — tracking"))
      << window_->slamStatusText().toStdString();
}

TEST_F(MapConsole, RecentMapsKeepsTheFiveNewestFirst) {
  EXPECT_EQ(RecentMaps().mid(0, 3),
            QStringList({kMaps + "/classroom.yaml", kMaps + "/continued.cmap", kSaved}));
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
std::unique_ptr<QProcess> RunConsole(const QStringList& args) {
  auto console = std::make_unique<QProcess>();
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert("XDG_CONFIG_HOME", kMaps + "/config");  // not the user's recent maps
  console->setProcessEnvironment(env);
  console->start(QStringLiteral(CLASSMATE_CONSOLE_BINARY), args);
  console->waitForFinished(120000);
  return console;
}

// A landmark file cut short: the map still opens, the banner says so, and
// the particle filter goes on with the laser alone.
TEST_F(MapConsole, ACutLandmarkFileLeavesTheMapToTheLaserAlone) {
  controller_->SetParticleLocalizer(true);
  const QString copy = kMaps + "/cutlandmarks.cmap";
  QFile::remove(copy);
  ASSERT_TRUE(QFile::copy(kSaved, copy));
  {
    const QByteArray text = ReadAll(kMaps + "/classroom.landmarks");
    QFile cut(kMaps + "/cutlandmarks.landmarks");
    ASSERT_TRUE(cut.open(QIODevice::WriteOnly | QIODevice::Truncate));
    cut.write(text.left(text.size() / 2));
  }
  ASSERT_TRUE(Open(copy, SlamMode::kLocalization).ok) << window_->bannerText().toStdString();
  const QString banner = window_->bannerText();
  std::printf("banner: %s\n", qPrintable(banner));
  EXPECT_TRUE(banner.contains("cutlandmarks.landmarks")) << banner.toStdString();
  EXPECT_TRUE(banner.contains("laser alone")) << banner.toStdString();
  EXPECT_EQ(controller_->maps().landmarks(), nullptr);
  EXPECT_EQ(controller_->mode(), SlamMode::kLocalization);
  ASSERT_TRUE(EngineGoesOn());
  EXPECT_EQ(drawn_->stats.landmarks, -1) << "the laser alone";
  EXPECT_FALSE(window_->slamStatusText().contains("camera")) << window_->slamStatusText().toStdString();
  controller_->SetParticleLocalizer(false);
  for (const char* f : {"/cutlandmarks.cmap", "/cutlandmarks.landmarks"}) QFile::remove(kMaps + f);
}

TEST_F(MapConsole, CommandLineStartsLocalizedOnTheMap) {
  controller_->Stop();
  const QString out = kShots + "/cli_localization.png";
  QFile::remove(out);
  const auto console =
      RunConsole({"--map", kSaved, "--mode", "localization", "--screenshot", out, "--after", "8", "--size", "1200x700"});
  const QString stdout_text = QString::fromLocal8Bit(console->readAllStandardOutput());
  EXPECT_EQ(console->exitCode(), 0) << console->readAllStandardError().toStdString();
  std::printf("%s", qPrintable(stdout_text));
  EXPECT_TRUE(stdout_text.contains("status: Localizing on classroom.cmap — tracking")) << stdout_text.toStdString();
  EXPECT_TRUE(stdout_text.contains("map: Map: classroom.cmap")) << stdout_text.toStdString();
  const QImage shot(out);
  ASSERT_FALSE(shot.isNull());
  const int occupied = testing::CountColour(shot, QRect(0, 0, shot.width() / 2, shot.height() - 100),
                                            palette::kOccupied);
  EXPECT_GE(occupied, 500) << "the saved map is not drawn";
  EXPECT_TRUE(QFileInfo::exists(kMaps + "/config/Classmate/classmate-console.conf")) << "recent maps not kept";
}

TEST_F(MapConsole, CommandLineLocalizesWithTheParticleFilter) {
  controller_->Stop();
  const QString out = kShots + "/cli_localization_particles.png";
  QFile::remove(out);
  const auto console = RunConsole({"--map", kSaved, "--localizer", "particles", "--screenshot", out, "--after", "8",
                                   "--size", "1200x700"});
  const QString stdout_text = QString::fromLocal8Bit(console->readAllStandardOutput());
  EXPECT_EQ(console->exitCode(), 0) << console->readAllStandardError().toStdString();
  std::printf("%s", qPrintable(stdout_text));
  // Seed 000's filter started at the map's last pose: converged, so tracking,
  // with the laser and the landmarks saved beside the map.
  EXPECT_TRUE(stdout_text.contains("status: Localizing on classroom.cmap — tracking")) << stdout_text.toStdString();
  EXPECT_TRUE(stdout_text.contains("laser + camera:")) << stdout_text.toStdString();
  const QImage shot(out);
  ASSERT_FALSE(shot.isNull());
  const QRect map_view(0, 0, shot.width() / 2, shot.height() - 100);
  EXPECT_GE(testing::CountColour(shot, map_view, palette::kOccupied), 500);
  // Drawn at the filter's pose, the scan lies on the map's walls (most of it:
  // children and furniture the map does not hold take some returns).
  std::vector<QPoint> scan;
  for (int y = map_view.top(); y <= map_view.bottom(); ++y) {
    for (int x = map_view.left(); x <= map_view.right(); ++x) {
      if (testing::IsColour(shot.pixel(x, y), palette::kScan)) scan.emplace_back(x, y);
    }
  }
  ASSERT_GE(scan.size(), 100u);
  EXPECT_GE(testing::CountPointsOnColour(shot, scan, palette::kOccupied, 3).fraction(), 0.6);
  const auto bad = RunConsole({"--map", kSaved, "--localizer", "sonar"});
  EXPECT_EQ(bad->exitCode(), 2);
  EXPECT_TRUE(QString::fromLocal8Bit(bad->readAllStandardError()).contains("--localizer"));
}

TEST_F(MapConsole, CommandLineBadMapExitsOneWithTheMessage) {
  QFile::remove(kShots + "/x.png");
  const auto cut = RunConsole({"--map", kMaps + "/truncated.cmap", "--screenshot", kShots + "/x.png"});
  EXPECT_EQ(cut->exitCode(), 1);
  const QString cut_error = QString::fromLocal8Bit(cut->readAllStandardError());
  EXPECT_TRUE(cut_error.contains("truncated.cmap: byte ")) << cut_error.toStdString();
  EXPECT_FALSE(QFileInfo::exists(kShots + "/x.png"));
  const auto ros = RunConsole({"--map", kMaps + "/classroom.yaml", "--mode", "continue"});
  EXPECT_EQ(ros->exitCode(), 1);
  EXPECT_TRUE(QString::fromLocal8Bit(ros->readAllStandardError()).contains(".cmap"));
  const auto mode = RunConsole({"--map", kSaved, "--mode", "sideways"});
  EXPECT_EQ(mode->exitCode(), 2);
  EXPECT_TRUE(QString::fromLocal8Bit(mode->readAllStandardError()).contains("--mode"));
}

}  // namespace
}  // namespace classmate::gui
