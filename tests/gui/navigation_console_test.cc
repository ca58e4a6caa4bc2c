// The console sending the built-in robot somewhere: the goal tool's click
// on the map view plans a path on the SLAM map, the robot drives there
// under the lease (its safety layer applies) and arrives; a goal in a wall
// is refused with the reason before anything moves; a no-go zone drawn with
// the mouse reaches the navigator, the saved sidecar and Nav2's keepout
// mask, and undo removes it. The room is mapped once for the suite.

#include <gtest/gtest.h>

#include <algorithm>

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QListWidget>
#include <QTest>
#include <QVTKOpenGLNativeWidget.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/io/map_reader.h"
#include "engine/nav/map_sidecar.h"
#include "engine/nav/navigator.h"
#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "net/builtin_robot.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_menu.h"
#include "gui/map_view_2d.h"
#include "gui/navigation_session.h"
#include "gui/navigation_toolbar.h"
#include "gui/palette.h"
#include "gui/screenshot.h"
#include "gui/scripted_drive.h"
#include "gui/site_document.h"
#include "gui/site_panel.h"
#include "gui/site_toolbar.h"
#include "gui_test_util.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;
using Snapshot = std::shared_ptr<const slam::SlamSnapshot>;

// Known free in the SLAM map at p, and nothing occupied within `radius`
// (cells not yet seen are allowed around it: the map is young).
bool ClearAround(const OccupancyGrid& map, const Eigen::Vector2d& p, double radius) {
  const Eigen::Array2i c = map.limits.CellOf(p);
  const std::int8_t here = map.at(c);
  if (here < 0 || here > 25) return false;
  const int r = static_cast<int>(std::ceil(radius / map.limits.resolution));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (map.at({c.x() + dx, c.y() + dy}) >= 50) return false;
    }
  }
  return true;
}

class NavigationConsole : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    controller_ = new ConsoleController;
    window_ = new MainWindow(controller_, kWorlds);
    window_->resize(1400, 800);
    window_->show();
    QObject::connect(controller_, &ConsoleController::snapshotReady, window_, [](Snapshot s) { drawn_ = s; });
    if (!controller_->OpenWorld(kWorlds + "/classroom.yaml") || !controller_->StartBuiltinRobot(7)) {
      error_ = controller_->lastError().toStdString();
      return;
    }
    if (!RunUntil([] { return drawn_ != nullptr; }, 30000)) {
      error_ = "no snapshot within 30 s";
      return;
    }
    ScriptedDrive drive(controller_, ScriptedDrive::TurnThenForwardBack(), /*repeat=*/false);
    drive.Start();
    RunUntil([&] { return drive.finished(); }, 90000);
    const std::uint64_t version = drawn_->map_version;
    RunUntil([version] { return drawn_->map_version > version + 1; }, 10000);
  }
  static void TearDownTestSuite() {
    delete window_;
    delete controller_;
    drawn_.reset();
  }
  void SetUp() override {
    ASSERT_TRUE(error_.empty()) << error_;
    ASSERT_NE(controller_->navigation(), nullptr);
    ASSERT_TRUE(drawn_ && drawn_->map);
  }

  // The robot's true pose now (world frame = map frame for the built-in robot).
  static std::optional<Rigid2> Truth() { return controller_->builtinRobot()->TrueMapFromBaseAt(drawn_->stamp); }

  static ConsoleController* controller_;
  static MainWindow* window_;
  static Snapshot drawn_;
  static std::string error_;
};

ConsoleController* NavigationConsole::controller_ = nullptr;
MainWindow* NavigationConsole::window_ = nullptr;
Snapshot NavigationConsole::drawn_;
std::string NavigationConsole::error_;

TEST_F(NavigationConsole, AGoalInAWallIsRefusedWithTheReasonAndNothingMoves) {
  // A wall cell of the SLAM map, well mapped (occupied with its neighbours).
  const OccupancyGrid& map = *drawn_->map;
  Eigen::Vector2d wall(0, 0);
  bool found = false;
  for (int y = 1; y + 1 < map.limits.height && !found; ++y) {
    for (int x = 1; x + 1 < map.limits.width && !found; ++x) {
      if (map.at({x, y}) >= 90 && map.at({x + 1, y}) >= 65 && map.at({x - 1, y}) >= 65) {
        wall = map.limits.CenterOf({x, y});
        found = true;
      }
    }
  }
  ASSERT_TRUE(found);
  const nav::MissionStatus s = window_->navigationToolbar()->GoTo(wall.x(), wall.y(), 0.0);
  EXPECT_EQ(s.outcome, nav::Outcome::kUnreachable);
  EXPECT_NE(s.reason.find("wall"), std::string::npos) << s.reason;
  EXPECT_TRUE(window_->navigationToolbar()->statusText().startsWith("Cannot go there")) 
      << window_->navigationToolbar()->statusText().toStdString();
  EXPECT_FALSE(controller_->navigation()->status().active());
}

TEST_F(NavigationConsole, AGoalClickPlansAPathAndTheRobotArrives) {
  const std::optional<Rigid2> start = Truth();
  ASSERT_TRUE(start);
  // Goals 1-2 m away on floor the map shows free, with no wall within
  // 0.45 m (the map may need a few more seconds to show one).
  std::vector<Eigen::Vector2d> candidates;
  const auto pick = [&] {
    candidates.clear();
    for (double r = 2.0; r >= 1.0; r -= 0.25) {
      for (int k = 0; k < 36; ++k) {
        const double a = start->theta + 2 * M_PI * k / 36;
        const Eigen::Vector2d g = start->translation() + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (ClearAround(*drawn_->map, g, 0.45)) candidates.push_back(g);
      }
    }
    return !candidates.empty();
  };
  ASSERT_TRUE(RunUntil(pick, 20000)) << "no clear floor 1-2 m from the robot in the SLAM map";
  // The goal tool, and a click where the map view draws the goal. A child
  // standing there makes the navigator refuse it (the obstacle layer): the
  // next candidate then, as a teacher would click elsewhere — at least 1 m
  // from every goal tried, so that one child cannot stand by them all.
  MapView2D* view = window_->mapView();
  QWidget* target = view->vtkWidget();
  Eigen::Vector2d goal;
  bool accepted = false;
  std::vector<Eigen::Vector2d> tried;
  for (std::size_t i = 0; i < candidates.size() && tried.size() < 8 && !accepted; ++i) {
    if (std::any_of(tried.begin(), tried.end(),
                    [&](const Eigen::Vector2d& t) { return (t - candidates[i]).norm() < 1.0; })) {
      continue;
    }
    goal = candidates[i];
    tried.push_back(goal);
    window_->navigationToolbar()->goalAction()->setChecked(true);
    const QPoint pixel = view->MapToWidget(goal).toPoint();
    ASSERT_LT((view->WidgetToMap(pixel) - goal).norm(), 0.05);  // the two conversions agree
    QTest::mousePress(target, Qt::LeftButton, Qt::NoModifier, pixel);
    QTest::mouseRelease(target, Qt::LeftButton, Qt::NoModifier, pixel);
    ASSERT_TRUE(RunUntil([] { return controller_->navigation()->status().outcome != nav::Outcome::kIdle; }, 3000))
        << "the click did not start a trip";
    const nav::MissionStatus s = controller_->navigation()->status();
    accepted = s.outcome != nav::Outcome::kUnreachable;
    if (!accepted) std::printf("goal (%.2f, %.2f) refused: %s\n", goal.x(), goal.y(), s.reason.c_str());
  }
  ASSERT_TRUE(accepted) << "every candidate goal was refused";
  nav::MissionStatus started = controller_->navigation()->status();
  ASSERT_TRUE(started.active() || started.outcome == nav::Outcome::kReached) << started.reason;
  // A path within a few replanning cycles (a robot that starts next to a
  // child or a chair first backs out of the inflated cells).
  RunUntil([&] {
    started = controller_->navigation()->status();
    return !started.path.empty() || !started.active();
  }, 3000);
  EXPECT_TRUE(!started.path.empty() || started.outcome == nav::Outcome::kReached) << "no path planned";
  EXPECT_FALSE(window_->navigationToolbar()->goalAction()->isChecked());  // one goal per click
  testing::Settle(800);
  testing::Shoot(window_, "navigation_goal");

  ASSERT_TRUE(RunUntil([] { return !controller_->navigation()->status().active(); }, 90000))
      << "still driving after 90 s: " << window_->navigationToolbar()->statusText().toStdString();
  // Children walk about: one standing in the way for longer than the
  // navigator's recoveries makes it give up, and a teacher sends it again.
  for (int again = 0; again < 2; ++again) {
    const nav::MissionStatus s = controller_->navigation()->status();
    if (s.outcome != nav::Outcome::kBlocked || s.reason.find("person") == std::string::npos) break;
    std::printf("blocked (%s): sent again\n", s.reason.c_str());
    window_->navigationToolbar()->GoTo(goal.x(), goal.y(), std::atan2(goal.y() - start->y, goal.x() - start->x));
    ASSERT_TRUE(RunUntil([] { return !controller_->navigation()->status().active(); }, 90000));
  }
  const nav::MissionStatus end = controller_->navigation()->status();
  EXPECT_EQ(end.outcome, nav::Outcome::kReached) << end.reason;
  testing::Settle(500);  // the status reaches the toolbar through the event loop
  EXPECT_EQ(window_->navigationToolbar()->statusText().toStdString(), "Arrived");
  const std::optional<Rigid2> truth = Truth();
  ASSERT_TRUE(truth);
  // Within the goal tolerance plus the SLAM map's own error.
  EXPECT_LT((truth->translation() - goal).norm(), 0.20);
  std::printf("goal (%.2f, %.2f), arrived at (%.2f, %.2f) true, %d replans\n", goal.x(), goal.y(), truth->x, truth->y,
              end.replans);
  testing::Shoot(window_, "navigation_arrived");
}

TEST_F(NavigationConsole, ANoGoZoneDrawnWithTheMouseIsKeptOutSavedMaskedAndUndone) {
  const std::optional<Rigid2> robot = Truth();
  ASSERT_TRUE(robot);
  // A patch of mapped free floor 1.2-2 m from the robot for the zone.
  Eigen::Vector2d centre;
  const auto pick = [&] {
    for (double r = 2.0; r >= 1.2; r -= 0.2) {
      for (int k = 0; k < 36; ++k) {
        const double a = 2 * M_PI * k / 36;
        centre = robot->translation() + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (ClearAround(*drawn_->map, centre, 0.45)) return true;
      }
    }
    return false;
  };
  ASSERT_TRUE(RunUntil(pick, 20000)) << "no clear floor for a zone";
  SiteToolbar* tools = window_->siteToolbar();
  tools->action(SiteToolKind::kNoGo)->setChecked(true);
  MapView2D* view = window_->mapView();
  EXPECT_FALSE(window_->navigationToolbar()->goalAction()->isChecked());
  QWidget* target = view->vtkWidget();
  // Four corners 0.6 m apart, then a click on the first corner closes it.
  const double h = 0.3;
  const std::vector<Eigen::Vector2d> corners{centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, -h),
                                             centre + Eigen::Vector2d(h, h), centre + Eigen::Vector2d(-h, h),
                                             centre + Eigen::Vector2d(-h, -h)};
  for (const Eigen::Vector2d& c : corners) {
    const QPoint pixel = view->MapToWidget(c).toPoint();
    QTest::mousePress(target, Qt::LeftButton, Qt::NoModifier, pixel);
    QTest::mouseRelease(target, Qt::LeftButton, Qt::NoModifier, pixel);
  }
  SiteDocument* site = controller_->site();
  ASSERT_EQ(site->site().zones.no_go.size(), 1u) << "the clicks did not close a zone";
  const nav::Polygon2& drawn = site->site().zones.no_go[0].polygon;
  ASSERT_EQ(drawn.size(), 4u);
  EXPECT_NEAR(nav::Area(drawn), 4 * h * h, 0.05);  // pixels quantize the corners
  EXPECT_TRUE(nav::Contains(drawn, centre));
  tools->action(SiteToolKind::kNoGo)->setChecked(false);
  testing::Settle(500);
  testing::Shoot(window_, "site_no_go_zone");

  // The navigator has it: a goal inside is refused before anything moves.
  const nav::MissionStatus refused = window_->navigationToolbar()->GoTo(centre.x(), centre.y(), 0.0);
  EXPECT_EQ(refused.outcome, nav::Outcome::kUnreachable);
  EXPECT_NE(refused.reason.find("zone"), std::string::npos) << refused.reason;

  // Saved with the map: in the sidecar, black in the keepout mask.
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString map_path = dir.filePath("classroom.cmap");
  const auto save = [&] {
    QSignalSpy saved(controller_, &ConsoleController::mapSaved);
    if (!controller_->SaveMap(map_path)) return false;
    return RunUntil([&] { return saved.count() > 0; }, 60000);
  };
  ASSERT_TRUE(save()) << controller_->lastError().toStdString();
  EXPECT_FALSE(site->unsaved());
  const std::string sidecar = dir.filePath("classroom.site.yaml").toStdString();
  ASSERT_EQ(nav::ReadSidecar(sidecar).zones.no_go.size(), 1u);
  const auto masked = [&] {
    const OccupancyGrid mask = io::ReadRosMap(dir.filePath("classroom_keepout.yaml").toStdString());
    return mask.at(mask.limits.CellOf(centre));
  };
  EXPECT_EQ(masked(), 100);
  // Map > Export masks writes the same masks, without a save, where asked.
  ASSERT_TRUE(window_->mapMenu()->exportMasksAction()->isEnabled());
  const QString stem = dir.filePath("exported/room");
  EXPECT_FALSE(controller_->ExportMasks(stem)) << "into a folder that does not exist";
  EXPECT_TRUE(controller_->lastError().contains("masks")) << controller_->lastError().toStdString();
  ASSERT_TRUE(QDir().mkpath(dir.filePath("exported")));
  ASSERT_TRUE(controller_->ExportMasks(stem)) << controller_->lastError().toStdString();
  for (const char* f : {"room_keepout.yaml", "room_keepout.pgm", "room_speed.yaml", "room_filter_info.yaml"})
    EXPECT_TRUE(QFileInfo::exists(dir.filePath(QString("exported/") + f))) << f;
  const OccupancyGrid exported = io::ReadRosMap((stem + "_keepout.yaml").toStdString());
  EXPECT_EQ(exported.at(exported.limits.CellOf(centre)), 100);
  // A wall drawn into the map is in the map_server copy (the .pgm) too.
  nav::MapEdit wall;
  wall.paint = nav::MapEdit::Paint::kWall;
  wall.line = true;
  wall.radius = 0.03;
  wall.points = {centre + Eigen::Vector2d(-0.2, 0.0), centre + Eigen::Vector2d(0.2, 0.0)};
  ASSERT_EQ(site->AddEdit(wall), "");
  ASSERT_TRUE(save()) << controller_->lastError().toStdString();
  const OccupancyGrid ros = io::ReadRosMap(dir.filePath("classroom.yaml").toStdString());
  EXPECT_EQ(ros.at(ros.limits.CellOf(centre)), 100);
  tools->undoAction()->trigger();  // the wall

  // Undo (the toolbar's action, Ctrl+Z) removes it everywhere.
  tools->undoAction()->trigger();
  EXPECT_TRUE(site->site().zones.empty());
  EXPECT_TRUE(site->unsaved());
  ASSERT_TRUE(save()) << controller_->lastError().toStdString();
  EXPECT_TRUE(nav::ReadSidecar(sidecar).zones.empty());
  EXPECT_EQ(masked(), 0);
  const nav::MissionStatus allowed = window_->navigationToolbar()->GoTo(centre.x(), centre.y(), 0.0);
  EXPECT_EQ(allowed.reason.find("zone"), std::string::npos) << allowed.reason;
  controller_->navigation()->Cancel();
  testing::Settle(500);
  testing::Shoot(window_, "site_zone_undone");
}

// What only the camera sees (the navigator's depth layer: table tops, toys
// on the floor) is drawn in the map in its own colour, and the layer hides.
TEST_F(NavigationConsole, CameraObstaclesAreDrawnInTheirOwnColour) {
  ASSERT_TRUE(RunUntil([] { return controller_->navigation()->cameraObstacles().size() >= 10; }, 30000))
      << controller_->navigation()->cameraObstacles().size() << " camera obstacle cells";
  const auto orange_pixels = [](const QImage& shot) {
    const QRect view(window_->mapView()->mapTo(window_, QPoint(0, 0)), window_->mapView()->size());
    int n = 0;
    for (int y = view.top(); y <= view.bottom(); ++y)
      for (int x = view.left(); x <= view.right(); ++x) {
        const QColor c = shot.pixelColor(x, y);
        n += std::abs(c.red() - palette::kCameraObstacle.r) < 12 && std::abs(c.green() - palette::kCameraObstacle.g) < 12 &&
             std::abs(c.blue() - palette::kCameraObstacle.b) < 12;
      }
    return n;
  };
  testing::Settle(1500);  // the layer is refreshed twice a second, drawn with the next snapshot
  const int shown = orange_pixels(testing::Shoot(window_, "camera_obstacles"));
  std::printf("%zu camera obstacle cells, %d pixels in their colour\n", controller_->navigation()->cameraObstacles().size(),
              shown);
  EXPECT_GE(shown, 40);
  window_->mapView()->SetLayerVisible(MapLayer::kCamera, false);
  testing::Settle(500);
  EXPECT_LE(orange_pixels(GrabWindow(window_)), shown / 10);
  window_->mapView()->SetLayerVisible(MapLayer::kCamera, true);
}

TEST_F(NavigationConsole, PlacesChosenInTheListInOrderMakeAPatrol) {
  const std::optional<Rigid2> robot = Truth();
  ASSERT_TRUE(robot);
  // Two places on clear floor 1-2 m away, named in the list.
  std::vector<Eigen::Vector2d> spots;
  ASSERT_TRUE(RunUntil([&] {
    spots.clear();
    for (double r = 2.0; r >= 1.0 && spots.size() < 2; r -= 0.25) {
      for (int k = 0; k < 12 && spots.size() < 2; ++k) {
        const double a = 2 * M_PI * k / 12;
        const Eigen::Vector2d g = robot->translation() + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (ClearAround(*drawn_->map, g, 0.45) && (spots.empty() || (spots[0] - g).norm() > 0.8)) spots.push_back(g);
      }
    }
    return spots.size() == 2;
  }, 20000));
  SiteDocument* site = controller_->site();
  ASSERT_EQ(site->AddPlace("sand box", Rigid2(spots[0].x(), spots[0].y(), 0.0)), "");
  ASSERT_EQ(site->AddPlace("book shelf", Rigid2(spots[1].x(), spots[1].y(), 0.0)), "");
  SitePanel* panel = window_->sitePanel();
  QListWidget* list = panel->list();
  // Select the shelf first, then the sand box: the patrol goes in that order.
  const auto row_of = [&](const QString& name) {
    for (int i = 0; i < list->count(); ++i) {
      if (list->item(i)->text().endsWith(name)) return list->item(i);
    }
    return static_cast<QListWidgetItem*>(nullptr);
  };
  ASSERT_NE(row_of("book shelf"), nullptr);
  row_of("book shelf")->setSelected(true);
  row_of("sand box")->setSelected(true);
  ASSERT_EQ(panel->selectedPlaces().size(), 2u);
  ASSERT_TRUE(panel->StartTour(/*patrol=*/true));
  // The navigator got a patrol of the two places, the shelf first.
  const nav::Mission& asked = controller_->navigation()->lastMission();
  EXPECT_EQ(asked.kind, nav::Mission::Kind::kPatrol);
  ASSERT_EQ(asked.goals.size(), 2u);
  EXPECT_EQ(asked.goals[0].name, "book shelf");
  EXPECT_EQ(asked.goals[1].name, "sand box");
  RunUntil([] { return controller_->navigation()->status().active(); }, 3000);
  const nav::MissionStatus s = controller_->navigation()->status();
  std::printf("patrol: %s %s\n", nav::ToString(s.outcome), s.reason.c_str());
  if (s.active() && !s.path.empty()) {
    EXPECT_EQ(s.goal_index, 0);
    EXPECT_LT((s.path.back() - spots[1]).norm(), 0.2);  // the first leg heads for the shelf
  }
  controller_->navigation()->Cancel();
  site->undoStack()->undo();
  site->undoStack()->undo();
}

}  // namespace
}  // namespace classmate::gui
