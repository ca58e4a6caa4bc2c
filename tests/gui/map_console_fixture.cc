#include "map_console_fixture.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <cstdio>
#include <optional>

#include "net/builtin_robot.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_menu.h"
#include "gui/map_view_2d.h"
#include "gui/scripted_drive.h"
#include "gui_test_util.h"
#include "screenshot_checks.h"

namespace classmate::gui::testing {

const QString kMaps = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/maps");
const QString kSaved = kMaps + "/classroom.cmap";
const QString kUnwritable = kMaps + "/unwritable";

ConsoleController* MapConsole::controller_ = nullptr;
MainWindow* MapConsole::window_ = nullptr;
Snapshot MapConsole::drawn_;
bool MapConsole::lease_ = false;
std::string MapConsole::error_;

void MapConsole::SetUpTestSuite() {
  if (QFileInfo::exists(kUnwritable)) SetWritable(kUnwritable, true);  // a run that stopped half-way
  QDir(kMaps).removeRecursively();
  QDir().mkpath(kMaps);
  QSettings().remove("maps/recent");  // the tests' own settings (gui_test_main.cc)
  controller_ = new ConsoleController;
  window_ = new MainWindow(controller_, kWorlds);
  window_->resize(1400, 800);
  window_->show();
  // The window draws first: it connected first.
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
  if (!RunUntil([] { return drawn_ && OccupiedCells(drawn_->map.get()) >= 300; }, 30000)) {
    error_ = "the map has " + std::to_string(drawn_ ? OccupiedCells(drawn_->map.get()) : 0) + " occupied cells";
  }
}

void MapConsole::TearDownTestSuite() {
  delete window_;
  delete controller_;
  drawn_.reset();
}

MapConsole::Opened MapConsole::Open(const QString& path, slam::SlamMode mode, const QString& shot) {
  Opened o;
  QObject scope;
  QObject::connect(controller_, &ConsoleController::mapOpened, &scope, [&] {
    o.ok = true;
    o.at_once = drawn_;
    if (!shot.isEmpty()) o.shot = Shoot(window_, shot);
  });
  if (!controller_->OpenMap(path, mode)) return o;
  EXPECT_TRUE(controller_->mapBusy()) << "read on the GUI thread";
  EXPECT_EQ(window_->mapStatusText(), "Map: opening…");
  EXPECT_TRUE(RunUntil([] { return !controller_->mapBusy(); }, 30000));
  return o;
}

QString MapConsole::Save(const QString& path) {
  QString native;
  QObject scope;
  QObject::connect(controller_, &ConsoleController::mapSaved, &scope, [&](const QString& n) { native = n; });
  if (!controller_->SaveMap(path)) return {};
  // The export and the files are written off the GUI thread, which goes on meanwhile.
  EXPECT_TRUE(controller_->mapBusy()) << "saved on the GUI thread";
  EXPECT_EQ(window_->mapStatusText(), "Map: saving…");
  EXPECT_FALSE(window_->mapMenu()->saveAction()->isEnabled()) << "a second save while one runs";
  EXPECT_TRUE(RunUntil([] { return !controller_->mapBusy(); }, 60000));
  return native;
}

void MapConsole::WatchTruth(QObject* scope, slam::SlamMode mode, PoseErrors* errors) {
  QObject::connect(controller_, &ConsoleController::snapshotReady, scope, [mode, errors](const Snapshot& s) {
    if (!EngineSnapshot(s) || s->mode != mode || s->tracking != slam::TrackingState::kTracking) return;
    const std::optional<Rigid2> truth = controller_->builtinRobot()->TrueMapFromBaseAt(s->stamp);
    ASSERT_TRUE(truth) << "no ground truth at the scan of " << s->stamp;
    errors->Add(s->map_from_base, *truth);
  });
}

void MapConsole::ExpectOnTheTruth(const PoseErrors& errors, int at_least) {
  std::printf("pose against the ground truth: %s\n", errors.Describe().c_str());
  EXPECT_GE(errors.n, at_least);
  EXPECT_LE(errors.max_position, kMaxPositionError) << errors.Describe();
  EXPECT_LE(errors.max_heading, kMaxHeadingError) << errors.Describe();
}

bool MapConsole::EngineGoesOn() {
  const Snapshot now = controller_->runtime() ? controller_->runtime()->LatestSnapshot() : nullptr;
  const int scans = now ? now->stats.scans : 0;
  return RunUntil([&] { return EngineSnapshot(drawn_) && drawn_->stats.scans > scans + 5; }, 20000);
}

double MapConsole::ScanOnWalls(const QString& name) {
  window_->mapView()->SetLayerVisible(MapLayer::kScan, false);
  window_->mapView()->SetLayerVisible(MapLayer::kCamera, false);  // drawn over the walls they stand by
  const QImage shot = Shoot(window_, name);  // no event is processed since drawn_ was drawn
  window_->mapView()->SetLayerVisible(MapLayer::kScan, true);
  window_->mapView()->SetLayerVisible(MapLayer::kCamera, true);
  std::vector<QPoint> scan;
  for (const Eigen::Vector2d& p : drawn_->scan_in_map) scan.push_back(MapPixel(window_, p));
  const auto on = CountPointsOnColour(shot, scan, palette::kOccupied, 1);
  std::printf("%s: %d of %d scan points on the map's walls\n", qPrintable(name), on.on, on.total);
  return on.fraction();
}

int MapConsole::OccupiedPixels(const QImage& shot) {
  const QSize size = window_->mapView()->size();
  // Above the scale bar, whose ink is as dark as a wall.
  const QRect view(window_->mapView()->mapTo(window_, QPoint(0, 0)), QSize(size.width(), size.height() - 70));
  return CountColour(shot, view, palette::kOccupied);
}

}  // namespace classmate::gui::testing
