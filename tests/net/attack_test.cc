// The daemon keeps serving a good console while other connections misbehave.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "net/handshake.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

using namespace std::chrono_literals;

TEST(RobotLinkUnderAttack, OversizedLengthPrefixGetsAnErrorAndAClose) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.SendBytes(std::string("\x7f\xff\xff\xff", 4)));
  auto reply = raw.ReceivePayload(2.0);
  ASSERT_TRUE(reply);
  v1::Handshake error;
  ASSERT_TRUE(error.ParseFromString(*reply));
  EXPECT_EQ(error.error().code(), v1::FRAME_TOO_LARGE);
  EXPECT_TRUE(raw.WaitClosed(2.0));
}

TEST(RobotLinkUnderAttack, OversizedFrameAfterAuthenticationCloses) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  ASSERT_TRUE(raw.SendBytes(std::string("\x00\x10\x00\x00", 4)));  // 1 MiB > 64 KiB
  auto error = raw.ReceiveUntil(2.0, [](const v1::RobotMessage& m) { return m.has_error(); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::FRAME_TOO_LARGE);
  EXPECT_TRUE(error->error().fatal());
  EXPECT_TRUE(raw.WaitClosed(2.0));
}

TEST(RobotLinkUnderAttack, FloodIsRateLimited) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  v1::ConsoleMessage hb;
  for (int i = 0; i < 2000 && raw.connected(); ++i) {
    hb.mutable_heartbeat()->set_seq(static_cast<std::uint64_t>(i));
    if (!raw.Send(hb)) break;
  }
  auto error = raw.ReceiveUntil(3.0, [](const v1::RobotMessage& m) { return m.has_error(); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::RATE_LIMITED);
  EXPECT_TRUE(raw.WaitClosed(3.0));
}

TEST(RobotLinkUnderAttack, TamperedRecordClosesTheConnection) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  ASSERT_TRUE(raw.SendBytes(EncodeFrame(std::string(40, 'x'))));
  EXPECT_TRUE(raw.WaitClosed(2.0));
  EXPECT_TRUE(WaitFor([&] { return robot.LogContains("failed authentication"); }, 2.0));
}

TEST(RobotLinkUnderAttack, HalfOpenHandshakesTimeOutAndCannotLockAConsoleOut) {
  KinematicBackend backend;
  TestRobot robot(backend, 0, [](ServerConfig& c) { c.limits.handshake_timeout = 0.5; });
  std::vector<std::unique_ptr<RawConsole>> idle;
  for (int i = 0; i < 12; ++i) {  // more than max_unauthenticated (8)
    idle.push_back(std::make_unique<RawConsole>(robot.port()));
    idle.back()->SendBytes(std::string("\x00\x00\x00\x30", 4) + "half");  // half a frame, then nothing
  }
  RobotClient client(TestClientConfig(robot.port(), "teacher", false));
  client.Start();
  EXPECT_TRUE(WaitFor([&] { return client.state() == LinkState::kConnected; }, 3.0));
  for (auto& raw : idle) EXPECT_TRUE(raw->WaitClosed(2.0));
}

TEST(RobotLinkUnderAttack, GoodConsoleKeepsItsStreamWhileOthersSendGarbageAndFlood) {
  KinematicBackend backend;
  TestRobot robot(backend, 0, [](ServerConfig& c) { c.limits.handshake_timeout = 0.5; });
  Inbox inbox;  // outlives the client, whose io thread writes to it
  RobotClient good(TestClientConfig(robot.port(), "teacher", true));
  inbox.Attach(good);
  good.Start();
  ASSERT_TRUE(WaitFor([&] { return good.state() == LinkState::kConnected && robot.Snapshot().lease_held; }, 5.0));
  const int before = inbox.Count(v1::RobotMessage::kOdometry);
  const auto start = std::chrono::steady_clock::now();

  std::atomic<bool> stop{false};
  std::vector<std::thread> attackers;
  const std::uint16_t port = robot.port();
  attackers.emplace_back([&] {  // random bytes
    std::mt19937 rng(1);
    while (!stop) {
      RawConsole raw(port);
      std::string junk(1 + rng() % 3000, '\0');
      for (auto& c : junk) c = static_cast<char>(rng());
      raw.SendBytes(junk);
      raw.WaitClosed(0.1);
    }
  });
  attackers.emplace_back([&] {  // oversized prefixes and half frames
    while (!stop) {
      RawConsole a(port);
      a.SendBytes(std::string("\xff\xff\xff\xff", 4));
      RawConsole b(port);
      b.SendBytes(std::string("\x00\x00\x01\x00", 4) + "partial");
      std::this_thread::sleep_for(20ms);
    }
  });
  attackers.emplace_back([&] {  // connection flood
    while (!stop) {
      RawConsole raw(port);
      std::this_thread::sleep_for(2ms);
    }
  });
  attackers.emplace_back([&] {  // wrong-key handshakes followed by commands
    while (!stop) {
      RawConsole raw(port);
      raw.Handshake("wrong wrong wrong wrong key");
    }
  });
  attackers.emplace_back([&] {  // an authenticated flooder (it is rate-limited and closed)
    while (!stop) {
      RawConsole raw(port);
      if (!raw.Handshake(kTestKey, "flooder")) continue;
      v1::ConsoleMessage v;
      for (std::uint64_t i = 1; i < 3000 && !stop; ++i) {
        v.mutable_velocity()->set_seq(i);
        v.mutable_velocity()->set_linear(0.5);
        if (!raw.Send(v)) break;
      }
      raw.WaitClosed(0.5);
    }
  });
  // The good console drives slowly meanwhile.
  for (int i = 0; i < 40; ++i) {
    good.SendVelocity(0.1, 0.0);
    std::this_thread::sleep_for(50ms);
  }
  stop = true;
  for (auto& t : attackers) t.join();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const int received = inbox.Count(v1::RobotMessage::kOdometry) - before;
  EXPECT_GE(received, static_cast<int>(0.8 * 50.0 * elapsed)) << "over " << elapsed << " s";
  EXPECT_EQ(good.Stats().connects, 1u);
  EXPECT_EQ(good.state(), LinkState::kConnected);
  EXPECT_EQ(robot.Snapshot().lease_holder, "teacher");
  EXPECT_GT(backend.Pose().x, 0.05);  // its commands were executed throughout
  const ServerSnapshot s = robot.Snapshot();
  EXPECT_GT(s.auth_failures, 0u);
  EXPECT_GT(s.rejected_connections, 0u);
}

}  // namespace
}  // namespace classmate::net::testing
