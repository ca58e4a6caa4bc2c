// Navigation over the wire on the daemon (docs/protocol.md §8, "Navigation"):
// goals from the lease holder reach the robot's navigator, its reports reach
// every console, the e-stop and a lost holder stop it, and a daemon without a
// navigator answers NOT_SUPPORTED and goes on serving.
#include <gtest/gtest.h>

#include "raw_console.h"
#include "test_backend.h"
#include "test_navigator.h"

namespace classmate::net::testing {
namespace {

v1::ConsoleMessage Goal(std::uint64_t id) {
  v1::ConsoleMessage m;
  m.mutable_goal()->set_goal_id(id);
  m.mutable_goal()->mutable_map_from_goal()->set_x(3.0);
  m.mutable_goal()->mutable_map_from_goal()->set_y(-1.0);
  m.mutable_goal()->set_ignore_heading(true);
  m.mutable_goal()->set_place("cloakroom");
  return m;
}

bool AcquireLease(RawConsole& raw) {
  v1::ConsoleMessage m;
  m.mutable_lease()->set_acquire(true);
  return raw.Send(m) && raw.ReceiveWithin(2.0, [](const v1::RobotMessage& r) {
    return r.has_lease() && r.lease().held_by_you();
  });
}

std::optional<v1::RobotMessage> NextError(RawConsole& raw) {
  return raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_error(); });
}

std::optional<v1::RobotMessage> NextOutcome(RawConsole& raw) {
  return raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_mission_outcome(); });
}

TEST(NavigationLink, TheHoldersGoalIsRoutedAndEveryConsoleHearsHowItGoes) {
  KinematicBackend backend;
  RecordingNavigator navigator;
  TestRobot robot(backend, 0, [&](ServerConfig& c) { c.navigator = &navigator; });
  RawConsole teacher(robot.port()), watcher(robot.port());
  ASSERT_TRUE(teacher.Handshake(kTestKey, "teacher"));
  ASSERT_TRUE(watcher.Handshake(kTestKey, "watcher"));
  ASSERT_TRUE(AcquireLease(teacher));
  ASSERT_TRUE(teacher.Send(Goal(11)));
  ASSERT_TRUE(WaitFor([&] { return navigator.goals().size() == 1; }, 2.0));
  EXPECT_EQ(navigator.goals()[0].place, "cloakroom");
  EXPECT_TRUE(navigator.goals()[0].ignore_heading);
  auto accepted = watcher.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_mission_progress(); });
  ASSERT_TRUE(accepted);
  EXPECT_EQ(accepted->mission_progress().goal_id(), 11u);
  EXPECT_EQ(accepted->mission_progress().state(), v1::MissionProgress::ACCEPTED);

  navigator.ReportOutcome(11, MissionResult::kUnreachable, Rigid2(0.5, 0.0, 0.0), "the door is closed");
  for (RawConsole* raw : {&teacher, &watcher}) {
    auto outcome = NextOutcome(*raw);
    ASSERT_TRUE(outcome);
    EXPECT_EQ(outcome->mission_outcome().result(), v1::MissionOutcome::UNREACHABLE);
    EXPECT_EQ(outcome->mission_outcome().reason(), "the door is closed");
  }
}

TEST(NavigationLink, AWatchersGoalIsRefusedAndNeverReachesTheNavigator) {
  KinematicBackend backend;
  RecordingNavigator navigator;
  TestRobot robot(backend, 0, [&](ServerConfig& c) { c.navigator = &navigator; });
  RawConsole teacher(robot.port()), watcher(robot.port());
  ASSERT_TRUE(teacher.Handshake(kTestKey, "teacher"));
  ASSERT_TRUE(watcher.Handshake(kTestKey, "watcher"));
  ASSERT_TRUE(AcquireLease(teacher));
  ASSERT_TRUE(watcher.Send(Goal(5)));
  auto error = NextError(watcher);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::NOT_LEASE_HOLDER);
  EXPECT_EQ(error->error().ref_seq(), 5u);
  EXPECT_EQ(error->error().ref_message(), 30u);
  EXPECT_FALSE(error->error().fatal());
  EXPECT_TRUE(navigator.goals().empty());
  EXPECT_TRUE(robot.LogContains("refused goal 5 from 'watcher'"));
}

TEST(NavigationLink, TheEstopAndALostHolderStopTheMission) {
  KinematicBackend backend;
  RecordingNavigator navigator;
  TestRobot robot(backend, 0, [&](ServerConfig& c) { c.navigator = &navigator; });
  RawConsole watcher(robot.port());
  ASSERT_TRUE(watcher.Handshake(kTestKey, "watcher"));
  {
    RawConsole teacher(robot.port());
    ASSERT_TRUE(teacher.Handshake(kTestKey, "teacher"));
    ASSERT_TRUE(AcquireLease(teacher));
    ASSERT_TRUE(teacher.Send(Goal(1)));
    ASSERT_TRUE(WaitFor([&] { return navigator.open().count(1) == 1; }, 2.0));
    // Any console may engage the e-stop; it ends the mission.
    v1::ConsoleMessage estop;
    estop.mutable_estop()->set_reason("child in the way");
    ASSERT_TRUE(watcher.Send(estop));
    auto stopped = NextOutcome(watcher);
    ASSERT_TRUE(stopped);
    EXPECT_EQ(stopped->mission_outcome().result(), v1::MissionOutcome::STOPPED);
    EXPECT_NE(stopped->mission_outcome().reason().find("child in the way"), std::string::npos);
    // While latched, no new goal.
    ASSERT_TRUE(teacher.Send(Goal(2)));
    auto error = NextError(teacher);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->error().code(), v1::ESTOP_LATCHED);
    v1::ConsoleMessage release;
    release.mutable_release_estop();
    ASSERT_TRUE(teacher.Send(release));
    ASSERT_TRUE(WaitFor([&] { return !robot.Snapshot().estop_latched; }, 2.0));
    ASSERT_TRUE(teacher.Send(Goal(3)));
    ASSERT_TRUE(WaitFor([&] { return navigator.open().count(3) == 1; }, 2.0));
  }  // the teacher's console goes away
  auto stopped = NextOutcome(watcher);
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->mission_outcome().goal_id(), 3u);
  EXPECT_EQ(stopped->mission_outcome().result(), v1::MissionOutcome::STOPPED);
  EXPECT_NE(stopped->mission_outcome().reason().find("disconnected"), std::string::npos);
}

TEST(NavigationLink, ZonesReachTheNavigatorAndEveryConsoleIncludingLaterOnes) {
  KinematicBackend backend;
  RecordingNavigator navigator;
  TestRobot robot(backend, 0, [&](ServerConfig& c) { c.navigator = &navigator; });
  RawConsole teacher(robot.port());
  ASSERT_TRUE(teacher.Handshake(kTestKey, "teacher"));
  ASSERT_TRUE(AcquireLease(teacher));
  v1::ConsoleMessage zones;
  zones.mutable_zones()->set_revision(4);
  auto* wall = zones.mutable_zones()->add_zones();
  wall->set_kind(v1::Zone::VIRTUAL_WALL);
  wall->set_name("kitchen door");
  wall->add_points()->set_x(1.0);
  wall->add_points()->set_y(1.0);
  ASSERT_TRUE(teacher.Send(zones));
  auto echo = teacher.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_zones(); });
  ASSERT_TRUE(echo);
  EXPECT_EQ(echo->zones().revision(), 4u);
  ASSERT_EQ(navigator.zone_sets().size(), 1u);
  EXPECT_EQ(navigator.zone_sets()[0][0].name, "kitchen door");

  RawConsole later(robot.port());
  ASSERT_TRUE(later.Handshake(kTestKey, "later"));
  auto in_force = later.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_zones(); });
  ASSERT_TRUE(in_force);
  EXPECT_EQ(in_force->zones().zones(0).name(), "kitchen door");

  wall->clear_points();  // a wall of no points: refused, the zones in force stay
  ASSERT_TRUE(teacher.Send(zones));
  auto error = NextError(teacher);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::COMMAND_INVALID);
  EXPECT_EQ(error->error().ref_message(), 32u);
  EXPECT_EQ(navigator.zone_sets().size(), 1u);
}

TEST(NavigationLink, WithoutANavigatorGoalsAreNotSupportedAndTheLinkGoesOn) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole teacher(robot.port());
  ASSERT_TRUE(teacher.Handshake(kTestKey, "teacher"));
  ASSERT_TRUE(AcquireLease(teacher));
  ASSERT_TRUE(teacher.Send(Goal(1)));
  auto error = NextError(teacher);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::NOT_SUPPORTED);
  EXPECT_FALSE(error->error().fatal());
  v1::ConsoleMessage cancel;
  cancel.mutable_cancel_goal()->set_goal_id(1);
  ASSERT_TRUE(teacher.Send(cancel));
  error = NextError(teacher);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::NOT_SUPPORTED);
  // Still driving as before.
  v1::ConsoleMessage drive;
  drive.mutable_velocity()->set_seq(1);
  drive.mutable_velocity()->set_linear(0.2);
  ASSERT_TRUE(teacher.Send(drive));
  EXPECT_TRUE(WaitFor([&] { return backend.EverMoved(); }, 2.0));
  EXPECT_EQ(robot.Snapshot().sessions, 1);
}

}  // namespace
}  // namespace classmate::net::testing
