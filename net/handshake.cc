#include "net/handshake.h"

#include <algorithm>
#include <utility>

#include "net/crypto.h"
#include "net/proto/classmate.pb.h"

namespace classmate::net {
namespace {

std::string Transcript(std::string_view label, std::string_view client_nonce,
                       std::string_view server_nonce, std::uint32_t version) {
  std::string t(label);
  t.push_back('\0');
  t.append(client_nonce);
  t.append(server_nonce);
  for (int shift = 24; shift >= 0; shift -= 8) t.push_back(static_cast<char>((version >> shift) & 0xff));
  return t;
}

std::string Serialize(const v1::Handshake& h) {
  std::string out;
  h.SerializeToString(&out);
  return out;
}

std::string Printable(std::string_view s, std::size_t max) {
  std::string out;
  for (char c : s.substr(0, max)) out.push_back(c >= 0x20 && c < 0x7f ? c : '?');
  return out;
}

}  // namespace

std::string TruncateUtf8(std::string_view s, std::size_t max_bytes) {
  if (s.size() <= max_bytes) return std::string(s);
  std::size_t n = max_bytes;
  // Back up over continuation bytes (10xxxxxx) so that no character is cut in two.
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xc0) == 0x80) --n;
  return std::string(s.substr(0, n));
}

std::string ClientProof(std::string_view key, std::string_view cn, std::string_view sn,
                        std::uint32_t version) {
  return HmacSha256(key, Transcript("classmate client proof", cn, sn, version));
}

std::string ServerProof(std::string_view key, std::string_view cn, std::string_view sn,
                        std::uint32_t version) {
  return HmacSha256(key, Transcript("classmate server proof", cn, sn, version));
}

SessionKeys DeriveSessionKeys(std::string_view key, std::string_view cn, std::string_view sn,
                              std::uint32_t version) {
  SessionKeys keys;
  keys.version = version;
  keys.client_to_server = HmacSha256(key, Transcript("classmate c2s key", cn, sn, version));
  keys.server_to_client = HmacSha256(key, Transcript("classmate s2c key", cn, sn, version));
  return keys;
}

std::string HandshakeErrorPayload(int code, std::string_view message, std::uint32_t retry_after_ms) {
  v1::Handshake h;
  auto* e = h.mutable_error();
  e->set_code(static_cast<v1::ErrorCode>(code));
  e->set_message(std::string(message));
  e->set_fatal(true);
  e->set_retry_after_ms(retry_after_ms);
  return Serialize(h);
}

// ------------------------------------------------------------------ server

ServerHandshake::ServerHandshake(std::string pairing_key, std::string robot_name,
                                 std::uint32_t session_id, std::string server_nonce)
    : key_(std::move(pairing_key)),
      robot_name_(std::move(robot_name)),
      server_nonce_(server_nonce.empty() ? RandomBytes(kNonceBytes) : std::move(server_nonce)),
      session_id_(session_id) {}

HandshakeStep ServerHandshake::Fail(int code, std::string message) {
  state_ = State::kFailed;
  HandshakeStep step;
  step.state = HandshakeStep::State::kFailed;
  step.error_code = code;
  step.error = message;
  step.replies.push_back(HandshakeErrorPayload(code, message));
  return step;
}

HandshakeStep ServerHandshake::OnFrame(std::string_view payload) {
  if (state_ == State::kDone || state_ == State::kFailed) {
    return Fail(v1::PROTOCOL_VIOLATION, "handshake already finished");
  }
  v1::Handshake in;
  if (payload.size() > kMaxHandshakeFrame ||
      !in.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    return Fail(v1::PROTOCOL_VIOLATION, "not a classmate handshake message");
  }
  if (state_ == State::kAwaitHello) {
    if (!in.has_hello()) return Fail(v1::PROTOCOL_VIOLATION, "expected Hello");
    const v1::Hello& hello = in.hello();
    if (hello.client_nonce().size() != kNonceBytes) {
      return Fail(v1::PROTOCOL_VIOLATION, "Hello.client_nonce must be 32 bytes");
    }
    if (hello.min_version() > hello.max_version()) {
      return Fail(v1::PROTOCOL_VIOLATION, "Hello offers no version: min_version " +
                                              std::to_string(hello.min_version()) + " > max_version " +
                                              std::to_string(hello.max_version()));
    }
    if (hello.client_name().size() > kMaxClientNameBytes) {
      return Fail(v1::PROTOCOL_VIOLATION, "Hello.client_name has " + std::to_string(hello.client_name().size()) +
                                              " bytes; at most " + std::to_string(kMaxClientNameBytes));
    }
    const std::uint32_t lo = std::max(hello.min_version(), min_version);
    const std::uint32_t hi = std::min(hello.max_version(), max_version);
    if (lo > hi) {
      return Fail(v1::VERSION_UNSUPPORTED,
                  "protocol version mismatch: robot supports " + std::to_string(min_version) + ".." +
                      std::to_string(max_version) + ", console offered " +
                      std::to_string(hello.min_version()) + ".." + std::to_string(hello.max_version()) +
                      "; update the " + (hello.max_version() < min_version ? "console" : "robot"));
    }
    version_ = hi;
    client_nonce_ = hello.client_nonce();
    client_name_ = Printable(hello.client_name(), kMaxClientNameBytes);
    state_ = State::kAwaitProof;
    v1::Handshake out;
    auto* c = out.mutable_challenge();
    c->set_version(version_);
    c->set_server_nonce(server_nonce_);
    c->set_robot_name(robot_name_);
    HandshakeStep step;
    step.replies.push_back(Serialize(out));
    return step;
  }
  // kAwaitProof
  if (!in.has_proof()) return Fail(v1::PROTOCOL_VIOLATION, "expected AuthProof");
  const std::string expected = ClientProof(key_, client_nonce_, server_nonce_, version_);
  if (!ConstantTimeEquals(in.proof().client_mac(), expected)) {
    return Fail(v1::AUTH_FAILED, "authentication failed: wrong pairing key");
  }
  keys_ = DeriveSessionKeys(key_, client_nonce_, server_nonce_, version_);
  state_ = State::kDone;
  v1::Handshake out;
  auto* ok = out.mutable_ok();
  ok->set_server_mac(ServerProof(key_, client_nonce_, server_nonce_, version_));
  ok->set_session_id(session_id_);
  ok->set_max_console_frame(max_console_frame);
  ok->set_max_messages_per_second(max_messages_per_second);
  HandshakeStep step;
  step.state = HandshakeStep::State::kDone;
  step.replies.push_back(Serialize(out));
  return step;
}

// ------------------------------------------------------------------ client

ClientHandshake::ClientHandshake(std::string pairing_key, std::string client_name,
                                 std::string client_nonce)
    : key_(std::move(pairing_key)),
      client_name_(std::move(client_name)),
      client_nonce_(client_nonce.empty() ? RandomBytes(kNonceBytes) : std::move(client_nonce)) {}

HandshakeStep ClientHandshake::Fail(int code, std::string message) {
  state_ = State::kFailed;
  HandshakeStep step;
  step.state = HandshakeStep::State::kFailed;
  step.error_code = code;
  step.error = std::move(message);
  return step;
}

std::string ClientHandshake::Start() {
  state_ = State::kAwaitChallenge;
  v1::Handshake out;
  auto* h = out.mutable_hello();
  h->set_min_version(min_version);
  h->set_max_version(max_version);
  h->set_client_nonce(client_nonce_);
  h->set_client_name(TruncateUtf8(client_name_, kMaxClientNameBytes));
  return Serialize(out);
}

HandshakeStep ClientHandshake::OnFrame(std::string_view payload) {
  v1::Handshake in;
  if (state_ != State::kAwaitChallenge && state_ != State::kAwaitOk) {
    return Fail(v1::PROTOCOL_VIOLATION, "unexpected handshake frame");
  }
  if (payload.size() > kMaxHandshakeFrame ||
      !in.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    return Fail(v1::PROTOCOL_VIOLATION, "robot sent an unparsable handshake message");
  }
  if (in.has_error()) {
    HandshakeStep step = Fail(in.error().code(), "robot refused: " + Printable(in.error().message(), 512));
    step.retry_after_ms = in.error().retry_after_ms();
    return step;
  }
  if (state_ == State::kAwaitChallenge) {
    if (!in.has_challenge()) return Fail(v1::PROTOCOL_VIOLATION, "expected Challenge");
    const auto& c = in.challenge();
    if (c.version() < min_version || c.version() > max_version) {
      return Fail(v1::VERSION_UNSUPPORTED,
                  "robot selected protocol version " + std::to_string(c.version()) +
                      ", console supports " + std::to_string(min_version) + ".." +
                      std::to_string(max_version));
    }
    if (c.server_nonce().size() != kNonceBytes) {
      return Fail(v1::PROTOCOL_VIOLATION, "Challenge.server_nonce must be 32 bytes");
    }
    version_ = c.version();
    server_nonce_ = c.server_nonce();
    robot_name_ = Printable(c.robot_name(), 64);
    state_ = State::kAwaitOk;
    v1::Handshake out;
    out.mutable_proof()->set_client_mac(ClientProof(key_, client_nonce_, server_nonce_, version_));
    HandshakeStep step;
    step.replies.push_back(Serialize(out));
    return step;
  }
  if (!in.has_ok()) return Fail(v1::PROTOCOL_VIOLATION, "expected AuthOk");
  if (!ConstantTimeEquals(in.ok().server_mac(),
                          ServerProof(key_, client_nonce_, server_nonce_, version_))) {
    return Fail(v1::AUTH_FAILED, "robot failed to prove the pairing key (impostor or wrong key)");
  }
  session_id_ = in.ok().session_id();
  max_console_frame_ = in.ok().max_console_frame();
  keys_ = DeriveSessionKeys(key_, client_nonce_, server_nonce_, version_);
  state_ = State::kDone;
  HandshakeStep step;
  step.state = HandshakeStep::State::kDone;
  return step;
}

}  // namespace classmate::net
