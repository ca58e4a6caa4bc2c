// The whole teacher flow of issue 12, done as a new user would, in the
// teacher layout: start the console on the built-in classroom robot, map
// the classroom by driving it round, name three places with the Place tool
// (a click on the map, the name typed into the dialog), draw a no-go box
// round the reading corner with the mouse, send the robot to the craft
// table from the list, stop it with STOP, save the map; then quit, start
// again, open the map to go places on it, and send the robot to the door,
// where it arrives. Its screenshots illustrate docs/user-guide.md
// ("The whole flow").

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QInputDialog>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>
#include <cmath>
#include <cstdio>
#include <optional>

#include "engine/nav/navigator.h"
#include "engine/nav/polygon.h"
#include "engine/world/world.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/navigation_session.h"
#include "gui/safety_banner.h"
#include "gui/scripted_drive.h"
#include "gui/site_document.h"
#include "gui/site_panel.h"
#include "gui/site_toolbar.h"
#include "gui_test_util.h"
#include "net/builtin_robot.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;
using Snapshot = std::shared_ptr<const slam::SlamSnapshot>;

const QString kFlowMap = QStringLiteral(CLASSMATE_BINARY_DIR "/tests/gui/maps/teacher/classroom.cmap");

// One run of the console: what a teacher starts and later quits.
struct Console {
  std::unique_ptr<ConsoleController> controller = std::make_unique<ConsoleController>();
  std::unique_ptr<MainWindow> window;
  Snapshot drawn;
  bool lease = false;

  bool Start(std::uint64_t seed) {
    window = std::make_unique<MainWindow>(controller.get(), kWorlds);
    window->resize(1400, 800);
    window->SetLayout(ConsoleLayout::kTeacher, /*remember=*/false);
    window->show();
    QObject::connect(controller.get(), &ConsoleController::snapshotReady, window.get(),
                     [this](Snapshot s) { drawn = std::move(s); });
    QObject::connect(controller.get(), &ConsoleController::robotStatusChanged, window.get(),
                     [this](const LiveStatus& s) { lease = s.lease_held_by_me; });
    if (!controller->OpenWorld(kWorlds + "/classroom.yaml") || !controller->StartBuiltinRobot(seed)) return false;
    return RunUntil([this] { return lease && drawn; }, 30000);
  }
  void Quit() {
    window.reset();
    controller.reset();
  }
  std::optional<Rigid2> Truth() const { return controller->builtinRobot()->TrueMapFromBaseAt(drawn->stamp); }
  const world::Place& Place(const std::string& name) const {
    for (const world::Place& p : controller->world()->places)
      if (p.name == name) return p;
    throw std::runtime_error("no place " + name);
  }
  // Where a teacher clicks for a place: the world's place, but a door's or a
  // table's own pose is against it, so half a metre back along its heading
  // (the side the robot comes from), as a teacher would name "by the door".
  Eigen::Vector2d ClickFor(const std::string& name) const {
    const Rigid2& p = Place(name).map_from_place;
    return name == "reading corner" ? p.translation() : p * Eigen::Vector2d(-0.5, 0.0);
  }
  QPoint Pixel(const Eigen::Vector2d& p) const { return window->mapView()->MapToWidget(p).toPoint(); }
  QListWidgetItem* Row(const QString& name) const {
    QListWidget* list = window->sitePanel()->list();
    for (int i = 0; i < list->count(); ++i)
      if (list->item(i)->text().endsWith(name)) return list->item(i);
    return nullptr;
  }
  // Chooses a place in the side list and presses its Go to.
  void GoTo(const QString& name) {
    QListWidget* list = window->sitePanel()->list();
    list->clearSelection();
    QListWidgetItem* row = Row(name);
    ASSERT_NE(row, nullptr) << name.toStdString();
    row->setSelected(true);
    list->setCurrentItem(row);
    window->sitePanel()->GoToSelected();
  }
};

// Types `text` into the dialog the next click opens, and presses OK.
void AnswerNextDialog(const QString& text) {
  QTimer::singleShot(300, [text] {
    auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget());
    if (dialog == nullptr) return;
    dialog->setTextValue(text);
    dialog->accept();
  });
}

TEST(TeacherFlow, MapNamePlacesZoneGoStopSaveRestartLoadAndGoToTheDoor) {
  QDir(QFileInfo(kFlowMap).path()).removeRecursively();
  ASSERT_TRUE(QDir().mkpath(QFileInfo(kFlowMap).path()));
  auto console = std::make_unique<Console>();
  ASSERT_TRUE(console->Start(11)) << console->controller->lastError().toStdString();
  testing::Shoot(console->window.get(), "flow_1_start");

  // Map the classroom: once round the room (driving commands through the normal path).
  {
    ScriptedDrive drive(console->controller.get(), ScriptedDrive::ClassroomLoop(), /*repeat=*/false);
    drive.Start();
    ASSERT_TRUE(RunUntil([&] { return drive.finished(); }, 240000));
  }
  ASSERT_TRUE(RunUntil([&] { return console->drawn->stats.nodes > 20; }, 10000));
  testing::Settle(1000);
  testing::Shoot(console->window.get(), "flow_2_mapped");

  // Three places, each a click of the Place tool where the room has it, and its name.
  SiteToolbar* tools = console->window->siteToolbar();
  QWidget* map = console->window->mapView()->vtkWidget();
  tools->action(SiteToolKind::kPlace)->setChecked(true);
  for (const char* name : {"craft table", "door", "reading corner"}) {
    AnswerNextDialog(name);
    const QPoint at = console->Pixel(console->ClickFor(name));
    QTest::mousePress(map, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseRelease(map, Qt::LeftButton, Qt::NoModifier, at);
  }
  tools->action(SiteToolKind::kPlace)->setChecked(false);
  const nav::MapSidecar& site = console->controller->site()->site();
  ASSERT_EQ(site.places.size(), 3u);
  for (const char* name : {"craft table", "door", "reading corner"}) {
    const nav::Place* p = site.FindPlace(name);
    ASSERT_NE(p, nullptr) << name;
    // Where it was clicked, to a pixel (about 2 cm here).
    EXPECT_LT((p->pose.translation() - console->ClickFor(name)).norm(), 0.05) << name;
    EXPECT_NE(console->Row(name), nullptr) << name << " is not in the list";
  }
  testing::Shoot(console->window.get(), "flow_3_places");

  // A no-go box round the reading corner: a drag from one corner to the other.
  const Eigen::Vector2d corner = console->Place("reading corner").map_from_place.translation();
  tools->action(SiteToolKind::kNoGoRectangle)->setChecked(true);
  const QPoint from = console->Pixel(corner + Eigen::Vector2d(-1.0, -0.8));
  const QPoint to = console->Pixel(corner + Eigen::Vector2d(1.0, 0.8));
  QTest::mousePress(map, Qt::LeftButton, Qt::NoModifier, from);
  QTest::mouseMove(map, (from + to) / 2);
  QTest::mouseMove(map, to);
  QTest::mouseRelease(map, Qt::LeftButton, Qt::NoModifier, to);
  tools->action(SiteToolKind::kNoGoRectangle)->setChecked(false);
  ASSERT_EQ(site.zones.no_go.size(), 1u) << console->window->bannerText().toStdString();
  EXPECT_TRUE(nav::Contains(site.zones.no_go[0].polygon, corner));
  // The robot is not sent into it.
  const nav::MissionStatus refused = console->controller->navigation()->GoTo(Rigid2(corner.x(), corner.y(), 0.0));
  EXPECT_NE(refused.reason.find("zone"), std::string::npos) << refused.reason;
  testing::Shoot(console->window.get(), "flow_4_zone");

  // To the craft table from the list; STOP once it is on its way.
  const std::optional<Rigid2> start = console->Truth();
  ASSERT_TRUE(start);
  console->GoTo("craft table");
  ASSERT_TRUE(RunUntil(
      [&] {
        const std::optional<Rigid2> now = console->Truth();
        return now && (now->translation() - start->translation()).norm() > 0.5;
      },
      60000))
      << "the robot did not set off: " << console->controller->navigation()->status().reason;
  testing::Shoot(console->window.get(), "flow_5_to_craft_table");
  console->window->stopButton()->click();
  ASSERT_TRUE(RunUntil([&] { return console->controller->navigation()->status().outcome == nav::Outcome::kStopped; },
                       5000));
  testing::Settle(1500);  // it brakes
  const std::optional<Rigid2> stopped = console->Truth();
  testing::Settle(1000);
  const std::optional<Rigid2> still = console->Truth();
  ASSERT_TRUE(stopped && still);
  EXPECT_LT((still->translation() - stopped->translation()).norm(), 0.02) << "the robot drove on after STOP";
  EXPECT_TRUE(console->window->safetyBanner()->isVisible()) << "the stop is not shown";
  std::printf("banner: %s\n", qPrintable(console->window->safetyBanner()->text()));
  testing::Shoot(console->window.get(), "flow_6_stopped");

  // Save (Map > Save map as…, the file chosen).
  QSignalSpy saved(console->controller.get(), &ConsoleController::mapSaved);
  ASSERT_TRUE(console->controller->SaveMap(kFlowMap)) << console->controller->lastError().toStdString();
  ASSERT_TRUE(RunUntil([&] { return saved.count() > 0; }, 60000)) << console->controller->lastError().toStdString();
  EXPECT_FALSE(console->controller->unsavedChanges());
  console->Quit();

  // Start again, open the map to go places on it (the Open box's first choice).
  console = std::make_unique<Console>();
  ASSERT_TRUE(console->Start(12)) << console->controller->lastError().toStdString();
  QSignalSpy opened(console->controller.get(), &ConsoleController::mapOpened);
  ASSERT_TRUE(console->controller->OpenMap(kFlowMap, slam::SlamMode::kLocalization, /*navigate=*/true));
  ASSERT_TRUE(RunUntil([&] { return opened.count() > 0; }, 60000)) << console->window->bannerText().toStdString();
  EXPECT_TRUE(console->controller->navigating());
  EXPECT_EQ(console->controller->site()->site().places.size(), 3u);
  EXPECT_EQ(console->controller->site()->site().zones.no_go.size(), 1u);
  ASSERT_TRUE(RunUntil(
      [&] {
        return console->drawn && console->drawn->sequence > 0 &&
               console->drawn->tracking == slam::TrackingState::kTracking;
      },
      60000))
      << "the robot did not find its place on the map";
  testing::Shoot(console->window.get(), "flow_7_opened");

  // To the door; it arrives.
  console->GoTo("door");
  ASSERT_TRUE(RunUntil([&] { return !console->controller->navigation()->status().active(); }, 180000));
  ASSERT_EQ(console->controller->navigation()->status().outcome, nav::Outcome::kReached)
      << nav::ToString(console->controller->navigation()->status().outcome) << " "
      << console->controller->navigation()->status().reason;
  const std::optional<Rigid2> at = console->Truth();
  ASSERT_TRUE(at);
  const Eigen::Vector2d door = console->ClickFor("door");
  std::printf("at the door: %.3f m from the place\n", (at->translation() - door).norm());
  EXPECT_LT((at->translation() - door).norm(), 0.3);
  testing::Shoot(console->window.get(), "flow_8_at_the_door");
  console->Quit();
}

}  // namespace
}  // namespace classmate::gui
