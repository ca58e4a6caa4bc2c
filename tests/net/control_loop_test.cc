// The control loop carries only control: camera frames are coded on the
// daemon's image thread, so a camera frame that takes forever to code holds
// up neither odometry nor the watchdog (docs/architecture.md, Threads).
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "net/convert.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

/// An image encoder that blocks until released: a frame that takes forever.
class StuckEncoder {
 public:
  std::optional<EncodedCameraReading> Encode(const CameraReading& reading) {
    std::unique_lock<std::mutex> lock(mutex_);
    ++entered_;
    entered_cv_.notify_all();
    released_cv_.wait(lock, [this] { return released_; });
    return EncodeCamera(reading);
  }
  bool WaitEntered(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    return entered_cv_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return entered_ > 0; });
  }
  int entered() {
    std::lock_guard<std::mutex> lock(mutex_);
    return entered_;
  }
  void Release() {
    std::lock_guard<std::mutex> lock(mutex_);
    released_ = true;
    released_cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable entered_cv_, released_cv_;
  int entered_ = 0;
  bool released_ = false;
};

TEST(ControlLoop, AFrameThatNeverFinishesCodingHoldsUpNeitherOdometryNorTheWatchdog) {
  StuckEncoder encoder;
  KinematicBackend::Options options;
  options.camera_rate = 30.0;
  KinematicBackend backend(options);
  {
    TestRobot robot(backend, 0, [&](ServerConfig& c) {
      c.image_encoder = [&encoder](const CameraReading& r) { return encoder.Encode(r); };
    });
    RawConsole raw(robot.port());
    ASSERT_TRUE(raw.Handshake(kTestKey));  // wants RGB-D by default
    ASSERT_TRUE(encoder.WaitEntered(5.0));  // the image thread is now stuck
    ASSERT_TRUE(raw.Send(LeaseMessage()));
    for (std::uint64_t seq = 1; seq <= 20; ++seq) {  // 1 s at 20 Hz
      ASSERT_TRUE(raw.Send(VelocityMessage(seq, 0.5)));
      std::this_thread::sleep_for(50ms);
    }
    ASSERT_GT(backend.Wheels().linear, 0.4);
    // Silence: the watchdog stops the robot while the frame is still stuck.
    ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().stopped_since >= 0.0; }, 2.0));
    const ServerSnapshot s = robot.Snapshot();
    EXPECT_LE(s.stopped_since - s.last_controller_input, 0.30);
    // Odometry kept coming, the stuck frame never did; newer frames replaced
    // each other while waiting.
    int odometry = 0, frames = 0;
    for (int i = 0; i < 300; ++i) {
      const auto m = raw.Receive(0.5);
      if (!m) break;
      odometry += m->has_odometry();
      frames += m->has_rgbd();
    }
    EXPECT_GT(odometry, 50);
    EXPECT_EQ(frames, 0);
    EXPECT_EQ(encoder.entered(), 1);
    EXPECT_GT(robot.Snapshot().images_skipped, 10u);
    encoder.Release();  // before the robot stops: Stop() joins the image thread
  }
}

TEST(ControlLoop, FramesAreCodedOnlyWhileAConsoleWantsThem) {
  KinematicBackend::Options options;
  options.camera_rate = 30.0;
  KinematicBackend backend(options);
  TestRobot robot(backend);
  std::this_thread::sleep_for(300ms);  // nobody connected: nothing to code
  EXPECT_EQ(robot.Snapshot().images_coded, 0u);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  auto frame = raw.ReceiveUntil(3.0, [](const v1::RobotMessage& m) { return m.has_rgbd(); });
  ASSERT_TRUE(frame.has_value());
  EXPECT_TRUE(DecodeRgbd(frame->rgbd()).has_value());
  v1::ConsoleMessage off;
  off.mutable_sensor_config()->set_odometry(true);
  off.mutable_sensor_config()->set_scans(true);
  off.mutable_sensor_config()->set_rgbd(false);
  ASSERT_TRUE(raw.Send(off));
  std::this_thread::sleep_for(200ms);
  const std::uint64_t coded = robot.Snapshot().images_coded;
  std::this_thread::sleep_for(300ms);
  EXPECT_LE(robot.Snapshot().images_coded, coded + 1);  // at most the one in hand
}

}  // namespace
}  // namespace classmate::net::testing
