// What docs/protocol.md states about the edges of version 1, checked on the
// daemon over loopback: messages of a newer console, SensorConfig's unset
// fields, failed authentications per source and the log they may cause, a
// record pipelined before AuthOk, the first seq and the status rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "net/handshake.h"
#include "raw_console.h"
#include "test_backend.h"

namespace classmate::net::testing {
namespace {

TEST(ProtocolRules, AMessageOfANewerConsoleIsNotSupportedAndTheConnectionStays) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  // ConsoleMessage field 99 (unknown to this robot), an empty message: 0x9a 0x06 0x00.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(raw.SendSealed(std::string("\x9a\x06\x00", 3)));
  auto error = raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_error(); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::NOT_SUPPORTED);
  EXPECT_FALSE(error->error().fatal());
  EXPECT_EQ(error->error().ref_message(), 99u);
  // Still served: a heartbeat is acknowledged.
  v1::ConsoleMessage hb;
  hb.mutable_heartbeat()->set_seq(42);
  ASSERT_TRUE(raw.Send(hb));
  auto ack = raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_heartbeat_ack(); });
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->heartbeat_ack().seq(), 42u);
  EXPECT_EQ(robot.Snapshot().sessions, 1);
  // Logged once, not once per message.
  int lines = 0;
  for (const auto& line : robot.Logs()) lines += line.find("field 99") != std::string::npos ? 1 : 0;
  EXPECT_EQ(lines, 1);
}

TEST(ProtocolRules, AnEmptyConsoleMessageIsStillAViolation) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  ASSERT_TRUE(raw.SendSealed(""));
  auto error = raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_error(); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::PROTOCOL_VIOLATION);
  EXPECT_TRUE(error->error().fatal());
  EXPECT_TRUE(raw.WaitClosed(3.0));
}

int CountUntil(RawConsole& raw, double seconds, v1::RobotMessage::MsgCase kind) {
  int n = 0;
  raw.ReceiveWithin(seconds, [&](const v1::RobotMessage& m) {
    n += m.msg_case() == kind ? 1 : 0;
    return false;
  });
  return n;
}

TEST(ProtocolRules, SettingOnlyTheRgbdRateLeavesTheStreamsOn) {
  KinematicBackend::Options options;
  options.wall_x = 3.0;  // scans too
  KinematicBackend backend(options);
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  v1::ConsoleMessage cfg;
  cfg.mutable_sensor_config()->set_max_rgbd_rate_hz(5.0f);
  ASSERT_TRUE(raw.Send(cfg));
  CountUntil(raw, 0.3, v1::RobotMessage::kOdometry);  // let it take effect
  EXPECT_GT(CountUntil(raw, 1.0, v1::RobotMessage::kOdometry), 10);
  EXPECT_GT(CountUntil(raw, 1.0, v1::RobotMessage::kScan), 2);

  // An explicit false turns one stream off; the other stays.
  cfg.Clear();
  cfg.mutable_sensor_config()->set_odometry(false);
  ASSERT_TRUE(raw.Send(cfg));
  CountUntil(raw, 0.3, v1::RobotMessage::kOdometry);
  int odometry = 0, scans = 0;
  raw.ReceiveWithin(1.0, [&](const v1::RobotMessage& m) {
    odometry += m.has_odometry() ? 1 : 0;
    scans += m.has_scan() ? 1 : 0;
    return false;
  });
  EXPECT_EQ(odometry, 0);
  EXPECT_GT(scans, 2);
}

TEST(ProtocolRules, ABadSensorRateIsRefusedAndChangesNothing) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  v1::ConsoleMessage cfg;
  cfg.mutable_sensor_config()->set_odometry(false);
  cfg.mutable_sensor_config()->set_max_scan_rate_hz(-3.0f);
  ASSERT_TRUE(raw.Send(cfg));
  auto error = raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_error(); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->error().code(), v1::COMMAND_INVALID);
  EXPECT_FALSE(error->error().fatal());
  EXPECT_GT(CountUntil(raw, 1.0, v1::RobotMessage::kOdometry), 10);  // odometry stayed on
}

void WrongKey(std::uint16_t port, const char* source, v1::ErrorCode* code, std::uint32_t* retry_after_ms) {
  RawConsole raw(port, source);
  ClientHandshake hs("a guessed key that is wrong", "guesser");
  raw.SendBytes(EncodeFrame(hs.Start()));
  *code = v1::ERROR_UNSPECIFIED;
  for (int frames = 0; frames < 2; ++frames) {
    auto payload = raw.ReceivePayload(2.0);
    v1::Handshake h;
    if (!payload || !h.ParseFromString(*payload)) return;
    if (h.has_error()) {
      *code = h.error().code();
      *retry_after_ms = h.error().retry_after_ms();
      EXPECT_TRUE(h.error().fatal());
      EXPECT_TRUE(raw.WaitClosed(2.0));
      return;
    }
    for (const auto& reply : hs.OnFrame(*payload).replies) raw.SendBytes(EncodeFrame(reply));
  }
}

TEST(ProtocolRules, FailedAuthenticationsAreThrottledPerSource) {
  KinematicBackend backend;
  TestRobot robot(backend, 0, [](ServerConfig& c) {
    c.limits.auth_throttle.free_failures = 3;
    c.limits.auth_throttle.first_wait = 30.0;  // longer than the test: the wait cannot run out in it
  });
  v1::ErrorCode code;
  std::uint32_t retry = 0;
  for (int i = 0; i < 3; ++i) {
    WrongKey(robot.port(), "127.0.0.1", &code, &retry);
    EXPECT_EQ(code, v1::AUTH_FAILED) << i;
  }
  WrongKey(robot.port(), "127.0.0.1", &code, &retry);  // the fourth failure: from now on, wait
  EXPECT_EQ(code, v1::AUTH_FAILED);
  for (int i = 0; i < 50; ++i) {  // tries no longer reach the key check
    WrongKey(robot.port(), "127.0.0.1", &code, &retry);
    ASSERT_EQ(code, v1::RATE_LIMITED) << i;
    EXPECT_GT(retry, 25000u);
  }
  EXPECT_TRUE(WaitFor([&] { return robot.Snapshot().auth_failures == 4; }, 2.0));
  // Even the right key waits, from that source; another source is not affected.
  RawConsole same(robot.port(), "127.0.0.1");
  std::string why;
  EXPECT_FALSE(same.Handshake(kTestKey, "teacher", &why));
  EXPECT_NE(why.find("too many failed authentications from 127.0.0.1"), std::string::npos) << why;
  RawConsole other(robot.port(), "127.0.0.2");
  EXPECT_TRUE(other.Handshake(kTestKey, "teacher"));
}

TEST(ProtocolRules, ProofsOnConnectionsOpenedBeforeTheWaitAreRefusedToo) {
  KinematicBackend backend;
  TestRobot robot(backend, 0, [](ServerConfig& c) {
    c.limits.auth_throttle.free_failures = 1;
    c.limits.auth_throttle.first_wait = 30.0;
  });
  // Six connections get their Challenge first, then all send wrong proofs.
  std::vector<std::unique_ptr<RawConsole>> raws;
  std::vector<std::string> proofs;
  for (int i = 0; i < 6; ++i) {
    raws.push_back(std::make_unique<RawConsole>(robot.port()));
    ClientHandshake hs("a guessed key that is wrong", "guesser");
    raws.back()->SendBytes(EncodeFrame(hs.Start()));
    auto challenge = raws.back()->ReceivePayload(2.0);
    ASSERT_TRUE(challenge);
    proofs.push_back(hs.OnFrame(*challenge).replies.at(0));
  }
  std::vector<v1::ErrorCode> answers;
  for (int i = 0; i < 6; ++i) {
    raws[i]->SendBytes(EncodeFrame(proofs[i]));
    auto reply = raws[i]->ReceivePayload(2.0);  // wait for the answer, so the order is known
    v1::Handshake h;
    ASSERT_TRUE(reply && h.ParseFromString(*reply));
    answers.push_back(h.error().code());
  }
  // One free failure, one that starts the wait; the rest are refused unchecked.
  const std::vector<v1::ErrorCode> expected = {v1::AUTH_FAILED, v1::AUTH_FAILED, v1::RATE_LIMITED,
                                               v1::RATE_LIMITED, v1::RATE_LIMITED, v1::RATE_LIMITED};
  EXPECT_EQ(answers, expected);
  EXPECT_TRUE(WaitFor([&] { return robot.Snapshot().auth_failures == 2; }, 2.0));
}

TEST(ProtocolRules, NobodyWithoutTheKeyCanFloodTheLog) {
  KinematicBackend backend;
  TestRobot robot(backend, 0, [](ServerConfig& c) {
    c.limits.auth_throttle.free_failures = 2;
    c.limits.auth_throttle.first_wait = 30.0;
    c.limits.max_unauthenticated = 2;  // evictions, too
  });
  v1::ErrorCode code;
  std::uint32_t retry = 0;
  for (int i = 0; i < 40; ++i) WrongKey(robot.port(), "127.0.0.1", &code, &retry);
  std::vector<std::unique_ptr<RawConsole>> idle;
  for (int i = 0; i < 40; ++i) {
    idle.push_back(std::make_unique<RawConsole>(robot.port(), "127.0.0.3"));
    idle.back()->SendBytes(std::string("\x00\x00\x00\x30", 4));  // half a header's frame, then silence
  }
  for (auto& raw : idle) raw->WaitClosed(0.5);
  ASSERT_TRUE(WaitFor([&] { return robot.Snapshot().rejected_connections >= 60; }, 5.0));
  const auto logs = robot.Logs();
  const auto count = [&](const std::string& text) {
    return std::count_if(logs.begin(), logs.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
  };
  // 80 connections that failed; the default limit lets 10 lines per kind through at once.
  EXPECT_LE(count("failed: authentication failed"), 10);
  EXPECT_LE(count("too many failed authentications"), 11);
  EXPECT_LE(count("too many connections in the handshake"), 11);
  EXPECT_GE(count("too many connections in the handshake"), 1);
  EXPECT_LE(logs.size(), 40u);
}

TEST(ProtocolRules, ARecordPipelinedBehindTheProofIsServedOnceTheProofVerified) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  v1::ConsoleMessage lease, estop;
  lease.mutable_lease()->set_acquire(true);
  estop.mutable_estop()->set_reason(std::string(180, 'r') + std::string(2000, ' '));  // a record above 1 KiB
  ASSERT_TRUE(raw.HandshakePipelined(kTestKey, {lease.SerializeAsString(), estop.SerializeAsString()}));
  auto granted = raw.ReceiveWithin(2.0, [](const v1::RobotMessage& m) { return m.has_lease() && m.lease().held_by_you(); });
  EXPECT_TRUE(granted);
  EXPECT_TRUE(WaitFor([&] { return robot.Snapshot().estop_latched; }, 2.0));
  EXPECT_EQ(robot.Snapshot().sessions, 1);
}

TEST(ProtocolRules, SeqStartsAtOneAndCountsEveryMessage) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  std::vector<std::uint64_t> seqs;
  raw.ReceiveWithin(2.0, [&](const v1::RobotMessage& m) {
    seqs.push_back(m.seq());
    return seqs.size() >= 30;
  });
  ASSERT_GE(seqs.size(), 30u);
  EXPECT_EQ(seqs[0], 1u);
  for (std::size_t i = 1; i < seqs.size(); ++i) EXPECT_EQ(seqs[i], seqs[i - 1] + 1);
}

TEST(ProtocolRules, StatusComesEvery100MsOfTheRobotsClock) {
  KinematicBackend backend;
  TestRobot robot(backend);
  RawConsole raw(robot.port());
  ASSERT_TRUE(raw.Handshake(kTestKey));
  std::vector<double> stamps;
  raw.ReceiveWithin(5.0, [&](const v1::RobotMessage& m) {
    if (m.has_status()) stamps.push_back(m.status().stamp());
    return stamps.size() >= 21;
  });
  ASSERT_GE(stamps.size(), 21u);
  // On the robot's clock. The schedule itself is TickDue's (tests/net/
  // frame_test.cc); here, loosely, since a busy machine delays single cycles.
  std::vector<double> gaps;
  for (std::size_t i = 1; i < stamps.size(); ++i) gaps.push_back(stamps[i] - stamps[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  EXPECT_NEAR(gaps[gaps.size() / 2], 0.1, 0.02);
}

TEST(ProtocolRules, EveryHandshakeErrorClosesTheConnection) {
  KinematicBackend backend;
  TestRobot robot(backend);
  ClientHandshake old(kTestKey, "old console");
  old.min_version = old.max_version = 0;
  v1::Handshake inverted;
  inverted.mutable_hello()->set_min_version(2);
  inverted.mutable_hello()->set_max_version(1);
  inverted.mutable_hello()->set_client_nonce(std::string(32, 'n'));
  for (const std::string& frame : {old.Start(), inverted.SerializeAsString(), std::string("junk")}) {
    RawConsole raw(robot.port());
    ASSERT_TRUE(raw.SendBytes(EncodeFrame(frame)));
    auto reply = raw.ReceivePayload(2.0);
    ASSERT_TRUE(reply);
    v1::Handshake h;
    ASSERT_TRUE(h.ParseFromString(*reply));
    EXPECT_TRUE(h.has_error());
    EXPECT_TRUE(h.error().fatal());
    EXPECT_TRUE(raw.WaitClosed(2.0));
  }
}

}  // namespace
}  // namespace classmate::net::testing
