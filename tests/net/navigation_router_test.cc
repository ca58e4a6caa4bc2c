// The rules of navigation over the wire, without sockets: what reaches the
// robot's navigator, what is refused and why, and what every console is told.
#include "net/navigation_router.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "test_navigator.h"

namespace classmate::net::testing {
namespace {

class NavigationRouterTest : public ::testing::Test {
 protected:
  NavigationRouterTest() : router_(&navigator_, Hooks()) {}

  NavigationRouter::Hooks Hooks() {
    NavigationRouter::Hooks h;
    h.now = [] { return 12.5; };
    h.post = [this](std::function<void()> fn) { posted_.push_back(std::move(fn)); };
    h.broadcast = [this](v1::RobotMessage& m) { sent_.push_back(m); };
    return h;
  }
  /// Runs what was posted to the io thread.
  void RunPosted() {
    auto posted = std::move(posted_);
    posted_.clear();
    for (auto& fn : posted) fn();
  }
  static v1::ConsoleMessage Goal(std::uint64_t id, double x = 2.0, double y = 1.0) {
    v1::ConsoleMessage m;
    auto* g = m.mutable_goal();
    g->set_goal_id(id);
    g->mutable_map_from_goal()->set_x(x);
    g->mutable_map_from_goal()->set_y(y);
    g->mutable_map_from_goal()->set_theta(0.5);
    g->set_position_tolerance(0.1f);
    g->set_place("reading corner");
    return m;
  }
  static v1::ConsoleMessage Cancel(std::uint64_t id) {
    v1::ConsoleMessage m;
    m.mutable_cancel_goal()->set_goal_id(id);
    return m;
  }
  static v1::ConsoleMessage Zones(std::uint64_t revision) {
    v1::ConsoleMessage m;
    m.mutable_zones()->set_revision(revision);
    auto* no_go = m.mutable_zones()->add_zones();
    no_go->set_kind(v1::Zone::NO_GO);
    no_go->set_name("stairs");
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}) {
      auto* p = no_go->add_points();
      p->set_x(x);
      p->set_y(y);
    }
    auto* wall = m.mutable_zones()->add_zones();
    wall->set_kind(v1::Zone::VIRTUAL_WALL);
    for (double x : {3.0, 4.0}) wall->add_points()->set_x(x);
    auto* slow = m.mutable_zones()->add_zones();
    slow->set_kind(v1::Zone::SPEED_LIMIT);
    slow->set_max_speed(0.2f);
    for (auto [x, y] : {std::pair{5.0, 0.0}, {6.0, 0.0}, {6.0, 1.0}, {5.0, 1.0}}) {
      auto* p = slow->add_points();
      p->set_x(x);
      p->set_y(y);
    }
    return m;
  }

  const NavigationRouter::Context holder_{true, true, false};
  RecordingNavigator navigator_;
  std::vector<std::function<void()>> posted_;
  std::vector<v1::RobotMessage> sent_;
  NavigationRouter router_;
};

TEST_F(NavigationRouterTest, TheHoldersGoalReachesTheNavigatorWithEveryField) {
  EXPECT_FALSE(router_.OnMessage(Goal(7), holder_));
  const auto goals = navigator_.goals();
  ASSERT_EQ(goals.size(), 1u);
  EXPECT_EQ(goals[0].id, 7u);
  EXPECT_DOUBLE_EQ(goals[0].map_from_goal.x, 2.0);
  EXPECT_DOUBLE_EQ(goals[0].map_from_goal.y, 1.0);
  EXPECT_DOUBLE_EQ(goals[0].map_from_goal.theta, 0.5);
  EXPECT_NEAR(goals[0].position_tolerance, 0.1, 1e-6);
  EXPECT_FALSE(goals[0].ignore_heading);
  EXPECT_EQ(goals[0].place, "reading corner");
  RunPosted();
  ASSERT_EQ(sent_.size(), 1u);  // accepted, to every console
  EXPECT_EQ(sent_[0].mission_progress().goal_id(), 7u);
  EXPECT_EQ(sent_[0].mission_progress().state(), v1::MissionProgress::ACCEPTED);
  EXPECT_DOUBLE_EQ(sent_[0].mission_progress().stamp(), 12.5);
  EXPECT_FALSE(sent_[0].mission_progress().has_eta_s());
}

TEST_F(NavigationRouterTest, ProgressAndEachOutcomeGoToEveryConsoleOnce) {
  ASSERT_FALSE(router_.OnMessage(Goal(1), holder_));
  navigator_.ReportProgress(1, MissionState::kDriving, 3.5, 9.0);
  navigator_.ReportOutcome(1, MissionResult::kBlocked, Rigid2(1.0, 2.0, 0.3), "a child sits in the doorway");
  navigator_.ReportOutcome(1, MissionResult::kReached, Rigid2(), "");  // a second outcome: dropped
  navigator_.ReportProgress(1, MissionState::kDriving, 1.0, 2.0);        // after the outcome: dropped
  navigator_.ReportProgress(99, MissionState::kDriving, 1.0, 2.0);       // never a goal: dropped
  RunPosted();
  ASSERT_EQ(sent_.size(), 3u);
  EXPECT_EQ(sent_[1].mission_progress().state(), v1::MissionProgress::DRIVING);
  EXPECT_FLOAT_EQ(sent_[1].mission_progress().distance_remaining(), 3.5f);
  EXPECT_FLOAT_EQ(sent_[1].mission_progress().eta_s(), 9.0f);
  const auto& outcome = sent_[2].mission_outcome();
  EXPECT_EQ(outcome.goal_id(), 1u);
  EXPECT_EQ(outcome.result(), v1::MissionOutcome::BLOCKED);
  EXPECT_DOUBLE_EQ(outcome.where().x(), 1.0);
  EXPECT_DOUBLE_EQ(outcome.where().y(), 2.0);
  EXPECT_EQ(outcome.reason(), "a child sits in the doorway");
  EXPECT_TRUE(router_.open_goals().empty());
}

TEST_F(NavigationRouterTest, OnlyTheLeaseHolderSendsGoalsCancelsAndZones) {
  const NavigationRouter::Context watcher{false, true, false};
  for (const auto& m : {Goal(1), Cancel(0), Zones(1)}) {
    const auto refusal = router_.OnMessage(m, watcher);
    ASSERT_TRUE(refusal);
    EXPECT_EQ(refusal->code, v1::NOT_LEASE_HOLDER);
  }
  EXPECT_EQ(router_.OnMessage(Goal(4), watcher)->goal_id, 4u);
  EXPECT_TRUE(navigator_.goals().empty());
  EXPECT_TRUE(navigator_.cancels().empty());
  EXPECT_TRUE(navigator_.zone_sets().empty());
}

TEST_F(NavigationRouterTest, WithoutANavigatorEverythingIsNotSupported) {
  NavigationRouter none(nullptr, Hooks());
  for (const auto& m : {Goal(1), Cancel(1), Zones(1)}) {
    const auto refusal = none.OnMessage(m, holder_);
    ASSERT_TRUE(refusal);
    EXPECT_EQ(refusal->code, v1::NOT_SUPPORTED);
  }
  none.Stop("e-stop");
  EXPECT_FALSE(none.ZonesMessage());
}

TEST_F(NavigationRouterTest, BadGoalsAreRefusedAndNeverReachTheNavigator) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<v1::ConsoleMessage> bad = {Goal(0), Goal(2, nan, 0.0), Goal(3, 0.0, 1e9)};
  bad.push_back(Goal(4));
  bad.back().mutable_goal()->set_position_tolerance(-1.0f);
  bad.push_back(Goal(5));
  bad.back().mutable_goal()->set_heading_tolerance(std::numeric_limits<float>::infinity());
  bad.push_back(Goal(6));
  bad.back().mutable_goal()->set_place(std::string(65, 'p'));
  bad.push_back(Goal(7));
  bad.back().mutable_goal()->mutable_map_from_goal()->set_theta(nan);
  for (const auto& m : bad) {
    const auto refusal = router_.OnMessage(m, holder_);
    ASSERT_TRUE(refusal) << m.ShortDebugString();
    EXPECT_EQ(refusal->code, v1::COMMAND_INVALID);
    EXPECT_EQ(refusal->goal_id, m.goal().goal_id());
  }
  EXPECT_TRUE(navigator_.goals().empty());
  ASSERT_FALSE(router_.OnMessage(Goal(8), holder_));
  const auto again = router_.OnMessage(Goal(8), holder_);  // still open
  ASSERT_TRUE(again);
  EXPECT_NE(again->why.find("still open"), std::string::npos);
}

TEST_F(NavigationRouterTest, NoGoalWhileTheEstopIsLatchedOrOnAReplay) {
  EXPECT_EQ(router_.OnMessage(Goal(1), {true, true, true})->code, v1::ESTOP_LATCHED);
  EXPECT_EQ(router_.OnMessage(Goal(2), {true, false, false})->code, v1::NOT_SUPPORTED);
  EXPECT_TRUE(navigator_.goals().empty());
}

TEST_F(NavigationRouterTest, ANewGoalReplacesTheOpenOneWhichEndsCancelled) {
  ASSERT_FALSE(router_.OnMessage(Goal(1), holder_));
  ASSERT_FALSE(router_.OnMessage(Goal(2), holder_));
  RunPosted();
  ASSERT_EQ(sent_.size(), 3u);  // accepted 1, cancelled 1, accepted 2
  EXPECT_EQ(sent_[1].mission_outcome().goal_id(), 1u);
  EXPECT_EQ(sent_[1].mission_outcome().result(), v1::MissionOutcome::CANCELLED);
  EXPECT_EQ(sent_[2].mission_progress().goal_id(), 2u);
  EXPECT_EQ(router_.open_goals(), std::set<std::uint64_t>{2});
}

TEST_F(NavigationRouterTest, CancelReachesTheNavigatorOnlyForAnOpenGoal) {
  ASSERT_FALSE(router_.OnMessage(Goal(5), holder_));
  EXPECT_FALSE(router_.OnMessage(Cancel(6), holder_));  // not open: ignored, no error
  EXPECT_TRUE(navigator_.cancels().empty());
  EXPECT_FALSE(router_.OnMessage(Cancel(5), holder_));
  RunPosted();
  EXPECT_EQ(navigator_.cancels(), std::vector<std::uint64_t>{5});
  ASSERT_FALSE(sent_.empty());
  EXPECT_EQ(sent_.back().mission_outcome().result(), v1::MissionOutcome::CANCELLED);
  EXPECT_FALSE(router_.OnMessage(Cancel(0), holder_));  // nothing open any more
  EXPECT_EQ(navigator_.cancels().size(), 1u);
}

TEST_F(NavigationRouterTest, StopEndsOpenGoalsAsStopped) {
  router_.Stop("e-stop by 'teacher'");  // nothing open: the navigator is not bothered
  EXPECT_TRUE(navigator_.stops().empty());
  ASSERT_FALSE(router_.OnMessage(Goal(3), holder_));
  router_.Stop("e-stop by 'teacher'");
  RunPosted();
  EXPECT_EQ(navigator_.stops(), std::vector<std::string>{"e-stop by 'teacher'"});
  EXPECT_EQ(sent_.back().mission_outcome().result(), v1::MissionOutcome::STOPPED);
  EXPECT_EQ(sent_.back().mission_outcome().reason(), "e-stop by 'teacher'");
}

TEST_F(NavigationRouterTest, ZonesAreCheckedHandedOnAndEchoedToEveryConsole) {
  ASSERT_FALSE(router_.OnMessage(Zones(3), holder_));
  const auto sets = navigator_.zone_sets();
  ASSERT_EQ(sets.size(), 1u);
  ASSERT_EQ(sets[0].size(), 3u);
  EXPECT_EQ(sets[0][0].kind, ZoneKind::kNoGo);
  EXPECT_EQ(sets[0][0].name, "stairs");
  EXPECT_EQ(sets[0][0].points.size(), 3u);
  EXPECT_EQ(sets[0][1].kind, ZoneKind::kVirtualWall);
  EXPECT_EQ(sets[0][2].kind, ZoneKind::kSpeedLimit);
  EXPECT_NEAR(sets[0][2].max_speed, 0.2, 1e-6);
  ASSERT_EQ(sent_.size(), 1u);
  EXPECT_EQ(sent_[0].zones().revision(), 3u);
  ASSERT_TRUE(router_.ZonesMessage());
  EXPECT_EQ(router_.ZonesMessage()->zones().zones_size(), 3);
}

TEST_F(NavigationRouterTest, BadZonesChangeNothing) {
  ASSERT_FALSE(router_.OnMessage(Zones(1), holder_));
  std::vector<v1::ConsoleMessage> bad(5, Zones(2));
  bad[0].mutable_zones()->mutable_zones(0)->mutable_points()->RemoveLast();  // a polygon of 2 points
  bad[1].mutable_zones()->mutable_zones(1)->mutable_points(0)->set_x(std::nan(""));
  bad[2].mutable_zones()->mutable_zones(2)->set_max_speed(0.0f);
  bad[3].mutable_zones()->mutable_zones(0)->set_kind(v1::Zone::KIND_UNSPECIFIED);
  for (int i = 0; i < 300; ++i) *bad[4].mutable_zones()->add_zones() = bad[4].zones().zones(0);
  for (const auto& m : bad) {
    const auto refusal = router_.OnMessage(m, holder_);
    ASSERT_TRUE(refusal);
    EXPECT_EQ(refusal->code, v1::COMMAND_INVALID);
    EXPECT_NE(refusal->why.find("the zones in force stay"), std::string::npos) << refusal->why;
  }
  navigator_.RefuseZones("a zone lies outside the map");
  const auto refused = router_.OnMessage(Zones(2), holder_);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->why.find("outside the map"), std::string::npos);
  EXPECT_EQ(navigator_.zone_sets().size(), 1u);
  EXPECT_EQ(router_.ZonesMessage()->zones().revision(), 1u);
  EXPECT_EQ(sent_.size(), 1u);
}

}  // namespace
}  // namespace classmate::net::testing
