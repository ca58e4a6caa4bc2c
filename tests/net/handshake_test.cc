#include "net/handshake.h"

#include <gtest/gtest.h>

#include "net/frame.h"
#include "net/proto/classmate.pb.h"

namespace classmate::net {
namespace {

const std::string kKey = "correct horse battery staple";

TEST(Handshake, GoodKeyGivesBothSidesTheSameSessionKeys) {
  ServerHandshake server(kKey, "robot", 5);
  ClientHandshake client(kKey, "console");
  HandshakeStep s = server.OnFrame(client.Start());
  ASSERT_EQ(s.state, HandshakeStep::State::kContinue);
  HandshakeStep c = client.OnFrame(s.replies.at(0));
  ASSERT_EQ(c.state, HandshakeStep::State::kContinue);
  s = server.OnFrame(c.replies.at(0));
  ASSERT_EQ(s.state, HandshakeStep::State::kDone);
  c = client.OnFrame(s.replies.at(0));
  ASSERT_EQ(c.state, HandshakeStep::State::kDone);
  EXPECT_EQ(server.keys().client_to_server, client.keys().client_to_server);
  EXPECT_EQ(server.keys().server_to_client, client.keys().server_to_client);
  EXPECT_NE(client.keys().client_to_server, client.keys().server_to_client);
  EXPECT_EQ(client.session_id(), 5u);
  EXPECT_EQ(client.robot_name(), "robot");
  EXPECT_EQ(server.client_name(), "console");
}

TEST(Handshake, WrongKeyFailsAtTheRobotWithAuthFailed) {
  ServerHandshake server(kKey, "robot", 1);
  ClientHandshake client("not the pairing key at all", "intruder");
  HandshakeStep s = server.OnFrame(client.Start());
  HandshakeStep c = client.OnFrame(s.replies.at(0));
  s = server.OnFrame(c.replies.at(0));
  EXPECT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::AUTH_FAILED);
  EXPECT_FALSE(server.done());
  v1::Handshake reply;
  ASSERT_TRUE(reply.ParseFromString(s.replies.at(0)));
  ASSERT_TRUE(reply.has_error());
  EXPECT_TRUE(reply.error().fatal());
  // The client learns why.
  c = client.OnFrame(s.replies.at(0));
  EXPECT_EQ(c.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(c.error_code, v1::AUTH_FAILED);
}

TEST(Handshake, OldVersionGetsAClearMessage) {
  ServerHandshake server(kKey, "robot", 1);
  ClientHandshake client(kKey, "old console");
  client.min_version = client.max_version = 0;
  const HandshakeStep s = server.OnFrame(client.Start());
  ASSERT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::VERSION_UNSUPPORTED);
  EXPECT_NE(s.error.find("robot supports 1..1, console offered 0..0"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("update the console"), std::string::npos) << s.error;
  const HandshakeStep c = client.OnFrame(s.replies.at(0));
  EXPECT_EQ(c.error_code, v1::VERSION_UNSUPPORTED);
}

TEST(Handshake, NewerConsoleNegotiatesDown) {
  ServerHandshake server(kKey, "robot", 1);
  ClientHandshake client(kKey, "new console");
  client.max_version = 7;
  const HandshakeStep s = server.OnFrame(client.Start());
  ASSERT_EQ(s.state, HandshakeStep::State::kContinue);
  v1::Handshake reply;
  ASSERT_TRUE(reply.ParseFromString(s.replies.at(0)));
  EXPECT_EQ(reply.challenge().version(), kProtocolVersion);
}

TEST(Handshake, ProofBeforeHelloIsAViolation) {
  ServerHandshake server(kKey, "robot", 1);
  v1::Handshake proof;
  proof.mutable_proof()->set_client_mac(std::string(32, 'x'));
  const HandshakeStep s = server.OnFrame(proof.SerializeAsString());
  EXPECT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::PROTOCOL_VIOLATION);
}

TEST(Handshake, GarbageIsAViolation) {
  ServerHandshake server(kKey, "robot", 1);
  const HandshakeStep s = server.OnFrame("GET / HTTP/1.1\r\n\r\n");
  EXPECT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::PROTOCOL_VIOLATION);
}

TEST(Handshake, ShortNonceIsRefused) {
  ServerHandshake server(kKey, "robot", 1);
  v1::Handshake hello;
  hello.mutable_hello()->set_min_version(1);
  hello.mutable_hello()->set_max_version(1);
  hello.mutable_hello()->set_client_nonce("short");
  EXPECT_EQ(server.OnFrame(hello.SerializeAsString()).error_code, v1::PROTOCOL_VIOLATION);
}

TEST(Handshake, ConsoleDetectsAnImpostorRobot) {
  // The impostor does not know the key: it cannot produce AuthOk.server_mac.
  ClientHandshake client(kKey, "console");
  client.Start();
  v1::Handshake challenge;
  challenge.mutable_challenge()->set_version(1);
  challenge.mutable_challenge()->set_server_nonce(std::string(32, 'n'));
  ASSERT_EQ(client.OnFrame(challenge.SerializeAsString()).state, HandshakeStep::State::kContinue);
  v1::Handshake ok;
  ok.mutable_ok()->set_server_mac(std::string(32, 'm'));
  const HandshakeStep c = client.OnFrame(ok.SerializeAsString());
  EXPECT_EQ(c.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(c.error_code, v1::AUTH_FAILED);
  EXPECT_FALSE(client.done());
}

TEST(Handshake, ProofsDependOnBothNonces) {
  const std::string a(32, 'a'), b(32, 'b');
  EXPECT_NE(ClientProof(kKey, a, b, 1), ClientProof(kKey, b, a, 1));
  EXPECT_NE(ClientProof(kKey, a, b, 1), ServerProof(kKey, a, b, 1));
  EXPECT_NE(ClientProof(kKey, a, b, 1), ClientProof(kKey, a, b, 2));
}


TEST(Handshake, InvertedVersionRangeIsAViolationNotAMismatch) {
  ServerHandshake server(kKey, "robot", 1);
  ClientHandshake client(kKey, "console");
  client.min_version = 3;
  client.max_version = 1;
  const HandshakeStep s = server.OnFrame(client.Start());
  ASSERT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::PROTOCOL_VIOLATION);
  EXPECT_NE(s.error.find("min_version 3 > max_version 1"), std::string::npos) << s.error;
}

TEST(Handshake, ClientNameOver64BytesIsRefused) {
  ServerHandshake server(kKey, "robot", 1);
  v1::Handshake hello;
  hello.mutable_hello()->set_min_version(1);
  hello.mutable_hello()->set_max_version(1);
  hello.mutable_hello()->set_client_nonce(std::string(32, 'n'));
  hello.mutable_hello()->set_client_name(std::string(65, 'a'));
  const HandshakeStep s = server.OnFrame(hello.SerializeAsString());
  ASSERT_EQ(s.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(s.error_code, v1::PROTOCOL_VIOLATION);
  EXPECT_NE(s.error.find("65 bytes; at most 64"), std::string::npos) << s.error;

  ServerHandshake again(kKey, "robot", 2);
  hello.mutable_hello()->set_client_name(std::string(64, 'a'));
  EXPECT_EQ(again.OnFrame(hello.SerializeAsString()).state, HandshakeStep::State::kContinue);
}

TEST(Handshake, ConsoleCutsALongNameAtACharacterBoundary) {
  // 63 ASCII bytes, then a two-byte character: 65 bytes; the console sends 63.
  const std::string name = std::string(63, 'x') + "\xc3\xbc";
  ClientHandshake client(kKey, name);
  v1::Handshake hello;
  ASSERT_TRUE(hello.ParseFromString(client.Start()));
  EXPECT_EQ(hello.hello().client_name(), std::string(63, 'x'));
  ServerHandshake server(kKey, "robot", 1);
  EXPECT_EQ(server.OnFrame(client.Start()).state, HandshakeStep::State::kContinue);
  EXPECT_EQ(TruncateUtf8("ab\xc3\xbc", 4), "ab\xc3\xbc");
  EXPECT_EQ(TruncateUtf8("ab\xc3\xbc", 3), "ab");
}

TEST(Handshake, EveryRobotErrorIsFatal) {
  ClientHandshake old(kKey, "old console");
  old.min_version = old.max_version = 0;
  v1::Handshake proof;
  proof.mutable_proof()->set_client_mac(std::string(32, 'x'));
  const std::vector<std::string> bad = {"garbage", old.Start(), proof.SerializeAsString()};
  for (const auto& frame : bad) {
    ServerHandshake server(kKey, "robot", 1);
    const HandshakeStep s = server.OnFrame(frame);
    ASSERT_EQ(s.state, HandshakeStep::State::kFailed);
    v1::Handshake reply;
    ASSERT_TRUE(reply.ParseFromString(s.replies.at(0)));
    EXPECT_TRUE(reply.error().fatal());
    // After a failure nothing more is accepted.
    EXPECT_EQ(server.OnFrame(frame).state, HandshakeStep::State::kFailed);
  }
}


TEST(Handshake, TheConsoleLearnsHowLongAThrottledSourceMustWait) {
  ClientHandshake client(kKey, "console");
  client.Start();
  const HandshakeStep c = client.OnFrame(HandshakeErrorPayload(v1::RATE_LIMITED, "too many failures", 4000));
  EXPECT_EQ(c.state, HandshakeStep::State::kFailed);
  EXPECT_EQ(c.error_code, v1::RATE_LIMITED);
  EXPECT_EQ(c.retry_after_ms, 4000u);
}

}  // namespace
}  // namespace classmate::net
