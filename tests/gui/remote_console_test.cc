// The console on a robot of its own process (`classmate-robot --world ...`),
// connected by --robot HOST:PORT: no world file is loaded, and what the map
// view shows is the SLAM map built from that robot's scans.

#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <cstdio>

#include "engine/slam/slam_snapshot.h"
#include "gui/connect_dialog.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/screenshot.h"
#include "gui/scripted_drive.h"
#include "gui_test_util.h"
#include "robot_daemon.h"
#include "screenshot_checks.h"

namespace classmate::gui {
namespace {

using testing::kShots;
using testing::kWorlds;
using testing::RobotDaemon;
using testing::RunUntil;

// The map view's pixels above its scale bar (whose ink is as dark as a wall).
QRect MapViewRect(MainWindow* window) {
  const QSize size = window->mapView()->size();
  return QRect(window->mapView()->mapTo(window, QPoint(0, 0)), QSize(size.width(), size.height() - 70));
}

TEST(RemoteConsole, MapsAnotherRobotWithNoWorldLoaded) {
  RobotDaemon daemon({"--world", kWorlds + "/classroom.yaml", "--seed", "4"});
  ASSERT_NE(daemon.port(), 0) << daemon.output().toStdString();
  ConsoleController controller;
  auto window = std::make_unique<MainWindow>(&controller, kWorlds);
  window->resize(1400, 800);
  window->show();
  net::ClientConfig config;
  config.port = daemon.port();
  config.pairing_key = testing::kDaemonKey.toStdString();
  config.name = "gui test";
  config.acquire_lease = true;
  controller.ConnectToRobot(config);
  ASSERT_EQ(controller.world(), nullptr);
  // Turning in place makes graph nodes (each one more look at the walls).
  ScriptedDrive drive(&controller, {{0.0, 0.6, 40.0, {}}}, /*repeat=*/false);
  drive.Start();
  // Occupied pixels appear in the map view: the engine's walls.
  int occupied = 0;
  QImage shot;
  ASSERT_TRUE(RunUntil([&] {
    if (window->mapView()->redraws() < 3) return false;
    shot = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
    occupied = testing::CountColour(shot, MapViewRect(window.get()), palette::kOccupied);
    return occupied >= 300;
  }, 40000)) << occupied << " occupied pixels; " << controller.snapshotsArrived() << " snapshots";
  drive.Stop();
  testing::Shoot(window.get(), "remote_robot_slam");
  std::printf("remote robot: %d occupied pixels after %llu snapshots\n", occupied,
              static_cast<unsigned long long>(controller.snapshotsArrived()));
  EXPECT_EQ(window->bannerText(), QString()) << window->bannerText().toStdString();
  EXPECT_FALSE(window->groundTruthAction()->isEnabled()) << "no world, no ground truth";
  window.reset();
  controller.Stop();
}

// The connect dialog, as a teacher fills it in: a wrong address is said
// plainly, a robot reached is kept among the recent ones (without its key).
TEST(RemoteConsole, TheConnectDialogConnectsAndRemembersTheRobot) {
  RobotDaemon daemon({"--world", kWorlds + "/classroom.yaml", "--seed", "5"});
  ASSERT_NE(daemon.port(), 0) << daemon.output().toStdString();
  ConsoleController controller;
  auto window = std::make_unique<MainWindow>(&controller, kWorlds);
  window->show();
  ConnectDialog dialog;  // no parent: the window does not own (and delete) it
  dialog.show();
  dialog.addressBox()->setEditText("no port here");
  dialog.keyEdit()->setText(testing::kDaemonKey);
  dialog.TryConnect();
  EXPECT_EQ(dialog.result(), 0) << "accepted an address without a port";
  const QString address = QString("127.0.0.1:%1").arg(daemon.port());
  dialog.addressBox()->setEditText(address);
  dialog.TryConnect();
  ASSERT_EQ(dialog.result(), QDialog::Accepted);
  EXPECT_FALSE(dialog.builtinChosen());
  EXPECT_EQ(ConnectDialog::RecentRobots().value(0), address);
  window->Connect(dialog);
  ASSERT_TRUE(controller.hasSession());
  ASSERT_TRUE(RunUntil([&] { return controller.snapshotsArrived() > 3; }, 30000))
      << "no map from the robot connected by the dialog";
  EXPECT_EQ(controller.world(), nullptr);
  std::string host;
  std::uint16_t port = 0;
  QString error;
  EXPECT_FALSE(ConnectDialog::ParseAddress("robot:70000", &host, &port, &error));
  EXPECT_TRUE(ConnectDialog::ParseAddress(" robot.local:7447 ", &host, &port, &error));
  EXPECT_EQ(host, "robot.local");
  EXPECT_EQ(port, 7447);
  window.reset();
  controller.Stop();
}

TEST(ConsoleCommandLine, RobotOptionStartsWithoutAWorldAndMaps) {
  RobotDaemon daemon({"--world", kWorlds + "/classroom.yaml"});
  ASSERT_NE(daemon.port(), 0) << daemon.output().toStdString();
  QDir().mkpath(kShots);
  const QString out = kShots + "/cli_remote_robot.png";
  QFile::remove(out);
  QProcess console;
  console.start(QStringLiteral(CLASSMATE_CONSOLE_BINARY),
                {"--robot", QString("127.0.0.1:%1").arg(daemon.port()), "--pairing-key", testing::kDaemonKey,
                 "--screenshot", out, "--after", "6", "--size", "1200x700"});
  ASSERT_TRUE(console.waitForFinished(90000));
  const QString err = QString::fromLocal8Bit(console.readAllStandardError());
  EXPECT_EQ(console.exitCode(), 0) << err.toStdString();
  EXPECT_FALSE(err.contains("world")) << err.toStdString();
  const QImage shot(out);
  ASSERT_FALSE(shot.isNull());
  // The robot stands still, so its walls are not yet certain; but the free
  // floor it sees is drawn (nothing else in the map view is that colour).
  const int free = testing::CountColour(shot, QRect(0, 0, shot.width() / 2, shot.height()), palette::kFree);
  EXPECT_GE(free, 5000) << "no SLAM map in the left half";
}

}  // namespace
}  // namespace classmate::gui
