// Perception as the console runs it: fed the simulator's odometry, scans and
// frames from another thread and a SLAM snapshot, it places them in the map,
// recognises a walking child and a chair with the shipped detector, and
// says so; without a usable model it runs on the geometry and says why.

#include "engine/perception/live_perception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"

namespace classmate::perception {
namespace {

// 6 m x 5 m; the robot at (1, 2.5) looks along +x at a chair and a child
// walking across its view 2 m ahead.
const char* kRoom = R"(
version: 1
name: perception test room
floor: [[0, 0], [6, 0], [6, 5], [0, 5]]
walls:
  - {name: outer, points: [[0, 0], [6, 0], [6, 5], [0, 5], [0, 0]], height: 2.5}
objects:
  - {type: chair, pose: [3.6, 3.3, 180]}
children:
  - {name: Mia, radius: 0.18, height: 1.0, behaviour: waypoints, speed: [0.5, 0.5],
     waypoints: [[3.0, 1.2], [3.0, 3.0]]}
robot:
  start: [1.0, 2.5, 0]
)";

class Feed : public sim::SensorSink {
 public:
  Feed(LivePerception* perception, const sim::SimConfig& config)
      : p_(perception), config_(config) {}
  void OnState(const WorldState& s) override { state = s; }
  void OnOdometry(const OdometryReading& odom) override { p_->AddOdometry(odom); }
  void OnScan(const LaserScan& scan, const ScanTruth&) override {
    p_->AddScan(scan, config_.base_from_laser);
  }
  void OnRgbd(const RgbdFrame& frame, const FrameTruth&) override {
    p_->AddFrame(std::make_shared<const RgbdFrame>(frame), config_.camera_mount.LidarFromCamera());
    ++frames;
  }
  WorldState state;
  int frames = 0;

 private:
  LivePerception* p_;
  sim::SimConfig config_;
};

std::shared_ptr<const slam::SlamSnapshot> SnapshotAt(const Rigid2& map_from_odom) {
  auto s = std::make_shared<slam::SlamSnapshot>();
  s->map_from_odom = map_from_odom;
  s->map_from_base = map_from_odom;
  return s;
}

TEST(LivePerception, RecognisesAWalkingChildAndAChairWhereTheyAre) {
  const world::World room = world::ParseWorld(kRoom, "test");
  sim::SimConfig config;
  config.seed = 3;
  sim::Simulator simulator(room, config);
  std::atomic<int> results{0};
  LivePerceptionOptions options;
  options.detector.model_path =
      std::string(CLASSMATE_RESOURCES_DIR) + "/models/classmate_detector.onnx";
  LivePerception perception([&](std::shared_ptr<const PerceptionSnapshot>) { ++results; }, options);
  ASSERT_TRUE(perception.has_detector()) << perception.detector_error();
  Feed feed(&perception, config);
  simulator.AdvanceTo(0.0, &feed);
  perception.Flush();
  EXPECT_EQ(perception.Latest(), nullptr) << "nothing is placed before SLAM's first snapshot";
  perception.OnSnapshot(SnapshotAt(room.robot_start));  // the robot stands: odometry = truth
  int saw_child = 0, saw_chair = 0, checked = 0;
  while (simulator.now() < 6.0) {
    simulator.AdvanceTo(simulator.now() + 0.2, &feed);
    perception.Flush();
    const auto snap = perception.Latest();
    if (!snap || simulator.now() < 1.5) continue;
    ++checked;
    ASSERT_TRUE(snap->frame);
    EXPECT_EQ(snap->person_class, 0);
    const Eigen::Vector2d child = feed.state.agents.at(0).map_from_agent.translation();
    for (const Obstacle& o : snap->obstacles) {
      if (snap->IsPerson(o) && (o.centre2d() - child).norm() < 0.4) {
        ++saw_child;
        EXPECT_GE(o.track_id, 0);
        EXPECT_TRUE(o.has_image_box);
      }
      if (snap->ClassName(o) == "chair" && (o.centre2d() - Eigen::Vector2d(3.6, 3.3)).norm() < 0.4)
        ++saw_chair;
    }
  }
  EXPECT_GT(feed.frames, 60);
  EXPECT_GT(results.load(), 20) << "5 Hz of the 15 Hz frames, the rest skipped";
  const auto last = perception.Latest();
  ASSERT_TRUE(last);
  EXPECT_GT(last->frames_skipped, 0u);
  EXPECT_LE(last->frames_perceived, static_cast<std::uint64_t>(feed.frames));
  EXPECT_GE(saw_child, checked * 3 / 4) << "the child is recognised where it walks";
  EXPECT_GE(saw_chair, checked / 2) << "the chair is recognised where it stands";
  EXPECT_GT(last->detector_ms, 0.0);
}

TEST(LivePerception, AModelItCannotUseLeavesTheGeometryRunningAndSaysWhy) {
  const world::World room = world::ParseWorld(kRoom, "test");
  sim::SimConfig config;
  sim::Simulator simulator(room, config);
  LivePerceptionOptions options;
  options.detector.model_path = ::testing::TempDir() + "/no_such_model.onnx";
  LivePerception perception(nullptr, options);
  EXPECT_FALSE(perception.has_detector());
  EXPECT_NE(perception.detector_error().find("no_such_model.onnx"), std::string::npos)
      << perception.detector_error();
  Feed feed(&perception, config);
  perception.OnSnapshot(SnapshotAt(room.robot_start));
  while (simulator.now() < 3.0) simulator.AdvanceTo(simulator.now() + 0.2, &feed);
  perception.Flush();
  const auto snap = perception.Latest();
  ASSERT_TRUE(snap);
  EXPECT_FALSE(snap->class_names);
  EXPECT_TRUE(snap->boxes.empty());
  EXPECT_FALSE(snap->obstacles.empty()) << "the laser and depth still find the child and the chair";
  EXPECT_EQ(snap->detector_error, perception.detector_error());
  auto near = [](const PerceptionSnapshot& p, const Eigen::Vector2d& at) {
    return std::any_of(p.obstacles.begin(), p.obstacles.end(),
                       [&](const Obstacle& o) { return (o.centre2d() - at).norm() < 0.4; });
  };
  const Eigen::Vector2d chair(3.6, 3.3);
  EXPECT_TRUE(near(*snap, chair));
  // Once the SLAM map holds the chair's footprint as occupied (as it holds
  // a piece of wall), the unrecognised cluster there is not news; the child is.
  auto mapped = std::make_shared<slam::SlamSnapshot>(*SnapshotAt(room.robot_start));
  auto grid = std::make_shared<OccupancyGrid>();
  grid->limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 120, 100);
  grid->cells.assign(grid->limits.num_cells(), 0);
  for (double x = chair.x() - 0.4; x <= chair.x() + 0.4; x += 0.05)
    for (double y = chair.y() - 0.4; y <= chair.y() + 0.4; y += 0.05)
      grid->cells[grid->limits.Index(grid->limits.CellOf({x, y}))] = 100;
  mapped->map = grid;
  perception.OnSnapshot(mapped);
  while (simulator.now() < 5.0) simulator.AdvanceTo(simulator.now() + 0.2, &feed);
  perception.Flush();
  const auto later = perception.Latest();
  EXPECT_FALSE(near(*later, chair));
  EXPECT_GT(later->mapped_dropped, 0u);
  EXPECT_TRUE(near(*later, feed.state.agents.at(0).map_from_agent.translation())) << "the child is news";
  // A new map frame: nothing is placed until its first snapshot comes.
  perception.Reset();
  while (simulator.now() < 6.0) simulator.AdvanceTo(simulator.now() + 0.2, &feed);
  perception.Flush();
  EXPECT_EQ(perception.Latest()->stamp, later->stamp);
  EXPECT_GT(perception.Latest()->frames_perceived, 0u);
}

TEST(PersonClassIndex, FindsChildOrPersonInAnyCase) {
  EXPECT_EQ(PersonClassIndex({"chair", "Child", "toy"}), 1);
  EXPECT_EQ(PersonClassIndex({"bicycle", "car", "person"}), 2);
  EXPECT_EQ(PersonClassIndex({"chair", "table"}), -1);
}

}  // namespace
}  // namespace classmate::perception
