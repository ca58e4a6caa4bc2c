// The camera's links for the pose graph (engine/rgbd/visual_links.h), on
// frames the simulator renders along a short drive.

#include "engine/rgbd/visual_links.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/sim/rgbd_camera.h"
#include "engine/slam/visual_worker.h"
#include "engine/sim/simulator.h"
#include "engine/world/world_loader.h"

namespace classmate::rgbd {
namespace {

// The simulator's camera in the classroom, on a robot at a given pose.
class VisualLinker320 : public ::testing::Test {
 protected:
  VisualLinker320()
      : world_(
            world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml")),
        camera_(world_, sim::CameraProfile::RealsenseD455(320, 240, 15), sim::Random(3)),
        base_from_camera_(sim::BaseFromCamera(sim::SimConfig{})) {}

  // The camera on a robot at `map_from_base`.
  std::shared_ptr<RgbdFrame> Render(double stamp, const Rigid2& map_from_base) {
    auto frame = std::make_shared<RgbdFrame>();
    FrameTruth truth;
    camera_.Render(stamp, Lift(map_from_base) * base_from_camera_, {}, frame.get(), &truth);
    frame->stamp = stamp;
    return frame;
  }
  // Offers the frame there, with that pose as the motion estimate.
  std::optional<VisualLink> Add(double stamp, const Rigid2& map_from_base) {
    return linker_.Add(*Render(stamp, map_from_base), base_from_camera_, map_from_base);
  }
  // 1.3 m towards the craft table from the room's middle, turning 6 degrees
  // (0.3 degrees and 6.5 cm every 1/15 s).
  static Rigid2 Drive(double stamp) {
    const double k = stamp * 15.0, s = 0.065 * k, heading = (-120.0 + 0.3 * k) * M_PI / 180.0;
    return Rigid2(4.5 + s * std::cos(-120.0 * M_PI / 180.0), 4.5 + s * std::sin(-120.0 * M_PI / 180.0),
                  heading);
  }

  world::World world_;
  sim::RgbdCamera camera_;
  Eigen::Isometry3d base_from_camera_;
  VisualLinker linker_;
};

TEST_F(VisualLinker320, LinksKeyframesWithTheirPlanarMotion) {
  // 1.3 m towards the craft table from the room's middle, turning 6 degrees,
  // a frame every 6.5 cm and 1/15 s.
  std::vector<Rigid2> truth;
  std::vector<VisualLink> links;
  for (int k = 0; k <= 20; ++k) {
    const Rigid2 map_from_base = Drive(k / 15.0);
    truth.push_back(map_from_base);
    if (const auto link = Add(k / 15.0, map_from_base)) links.push_back(*link);
  }
  // A keyframe every 0.3 m: frames 0, 5, 10, 15, 20.
  EXPECT_EQ(linker_.stats().frames, 21);
  EXPECT_EQ(linker_.stats().keyframes, 4);
  ASSERT_EQ(links.size(), 4u) << linker_.stats().failures << " failures";
  for (std::size_t i = 0; i < links.size(); ++i) {
    const VisualLink& l = links[i];
    const int from = static_cast<int>(std::lround(l.stamp_from * 15.0));
    const int to = static_cast<int>(std::lround(l.stamp_to * 15.0));
    EXPECT_EQ(to - from, 5);
    const Rigid2 expected =
        Between(truth[static_cast<std::size_t>(from)], truth[static_cast<std::size_t>(to)]);
    EXPECT_NEAR(l.from_from_to.x, expected.x, 0.01) << i;
    EXPECT_NEAR(l.from_from_to.y, expected.y, 0.01) << i;
    EXPECT_NEAR(l.from_from_to.theta, expected.theta, 0.5 * M_PI / 180.0) << i;
    EXPECT_NEAR(l.translation_sigma, 0.005 + 0.02 * l.from_from_to.translation().norm(), 1e-9);
    EXPECT_GT(l.huber_scale, 0.0);
  }
}

TEST_F(VisualLinker320, AGapInTheFramesStartsAfresh) {
  EXPECT_FALSE(Add(0.0, Rigid2(4.5, 4.5, -2.0)));
  // Ten seconds later (frames lost) and 0.4 m on: no registration across it.
  EXPECT_FALSE(Add(10.0, Rigid2(4.3, 4.15, -2.0)));
  EXPECT_EQ(linker_.stats().keyframes, 0);
  // The next one links to the frame after the gap.
  const auto link = Add(10.5, Rigid2(4.1, 3.85, -2.0));
  ASSERT_TRUE(link) << linker_.stats().failures << " failures";
  EXPECT_EQ(link->stamp_from, 10.0);
}

// OnlineSlam's "slam-visual" worker: a frame waits until local SLAM has
// processed a scan at or after it; then its keyframes' links come out.
TEST_F(VisualLinker320, TheEnginesWorkerRegistersAFrameOnceLocalSlamHasPassedIt) {
  std::mutex mutex;
  std::vector<VisualLink> links;
  slam::VisualWorker worker(
      VisualLinkConfig{}, [](double stamp) -> std::optional<Rigid2> { return Drive(stamp); },
      [&](const VisualLink& l) {
        std::lock_guard<std::mutex> lock(mutex);
        links.push_back(l);
      },
      false);
  for (int k = 0; k <= 20; ++k) worker.AddFrame(Render(k / 15.0, Drive(k / 15.0)), base_from_camera_);
  worker.Drain();
  EXPECT_TRUE(links.empty()) << "no scan processed yet: no prior for any frame";
  worker.ScanProcessed(0.7);  // frames 0..10
  worker.Drain();
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_EQ(links.size(), 2u);
  }
  worker.ScanProcessed(2.0);
  worker.Drain();
  const slam::VisualWorkerStats stats = worker.stats();
  EXPECT_EQ(stats.frames, 21u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_EQ(stats.linker.frames, 21);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(links.size(), 4u) << stats.linker.failures << " failures";
  for (const VisualLink& l : links) {
    const Rigid2 expected = Between(Drive(l.stamp_from), Drive(l.stamp_to));
    EXPECT_NEAR(l.from_from_to.x, expected.x, 0.01);
    EXPECT_NEAR(l.from_from_to.y, expected.y, 0.01);
    EXPECT_NEAR(l.from_from_to.theta, expected.theta, 0.5 * M_PI / 180.0);
  }
}

TEST_F(VisualLinker320, TheEnginesWorkerDropsTheOldestFrameWhenBehindAndSurvivesACorruptOne) {
  int linked = 0;
  slam::VisualWorker worker(
      VisualLinkConfig{}, [](double stamp) -> std::optional<Rigid2> { return Drive(stamp); },
      [&linked](const VisualLink&) { ++linked; }, false, 3);
  for (int k = 0; k < 5; ++k) worker.AddFrame(Render(k / 15.0, Drive(k / 15.0)), base_from_camera_);
  EXPECT_EQ(worker.stats().dropped, 2u) << "three wait; the two oldest made room";
  worker.ScanProcessed(0.3);
  worker.Drain();
  // A frame whose depth image does not match its intrinsics, then two good ones.
  auto corrupt = Render(0.5, Drive(0.5));
  corrupt->depth.resize(corrupt->depth.size() / 2);
  worker.AddFrame(corrupt, base_from_camera_);
  worker.AddFrame(Render(0.6, Drive(0.6)), base_from_camera_);
  worker.AddFrame(Render(1.0, Drive(1.0)), base_from_camera_);
  worker.ScanProcessed(1.0);
  worker.Drain();
  EXPECT_EQ(worker.stats().malformed, 1u);
  EXPECT_GE(linked, 1) << "the frames after the corrupt one still link";
}

// A replay as fast as it can (OnlineSlam::WaitForCamera): when local SLAM
// lags, the frames waiting for it fill the queue; the replay waits for room
// instead of dropping one, and gives up when no scan ever comes.
TEST_F(VisualLinker320, TheEnginesWorkerMakesAReplayWaitForRoomWhileLocalSlamLags) {
  slam::VisualWorker worker(
      VisualLinkConfig{}, [](double stamp) -> std::optional<Rigid2> { return Drive(stamp); },
      [](const VisualLink&) {}, false, 3);
  for (int k = 0; k < 3; ++k) worker.AddFrame(Render(k / 15.0, Drive(k / 15.0)), base_from_camera_);
  EXPECT_FALSE(worker.WaitForRoom(std::chrono::milliseconds(200))) << "no scan processed: no room";
  // Local SLAM catches up on another thread while the replay waits.
  std::thread local([&worker] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    worker.ScanProcessed(0.1);
  });
  EXPECT_TRUE(worker.WaitForRoom(std::chrono::seconds(30)));
  local.join();
  worker.AddFrame(Render(0.2, Drive(0.2)), base_from_camera_);
  EXPECT_EQ(worker.stats().dropped, 0u);
  worker.ScanProcessed(1.0);
  worker.Drain();
  EXPECT_EQ(worker.stats().linker.frames, 4);
}

}  // namespace
}  // namespace classmate::rgbd
