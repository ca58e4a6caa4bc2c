#pragma once
// The handshake of docs/protocol.md §3 as two pure state machines, one per
// side: frames in, frames out, no sockets, no clocks. The server reveals
// nothing that depends on the pairing key before the console has proved it
// knows the key, and a session exists only after both proofs verified.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace classmate::net {

constexpr std::uint32_t kProtocolVersion = 1;
constexpr std::uint32_t kMinSupportedVersion = 1;
constexpr std::size_t kMaxHandshakeFrame = 1024;  // bytes, before authentication
constexpr std::size_t kMinPairingKeyBytes = 16;
constexpr std::size_t kMaxClientNameBytes = 64;  // Hello.client_name; a longer one is refused

/// The longest prefix of `s` of at most `max_bytes` that does not cut a UTF-8 character.
std::string TruncateUtf8(std::string_view s, std::size_t max_bytes);

/// Keys and facts of an authenticated session.
struct SessionKeys {
  std::uint32_t version = 0;
  std::string client_to_server;  // 32-byte AES-256-GCM key
  std::string server_to_client;
};

/// Outcome of feeding one handshake frame.
struct HandshakeStep {
  enum class State { kContinue, kDone, kFailed };
  State state = State::kContinue;
  std::vector<std::string> replies;  // payloads to send, in order (unsealed)
  int error_code = 0;                // classmate.v1.ErrorCode when kFailed
  std::string error;                 // human-readable reason when kFailed
  std::uint32_t retry_after_ms = 0;  // client side: the robot's Error.retry_after_ms
};

/// Key derivation and proofs (§3.3), exposed for tests and other-language ports.
std::string ClientProof(std::string_view key, std::string_view client_nonce,
                        std::string_view server_nonce, std::uint32_t version);
std::string ServerProof(std::string_view key, std::string_view client_nonce,
                        std::string_view server_nonce, std::uint32_t version);
SessionKeys DeriveSessionKeys(std::string_view key, std::string_view client_nonce,
                              std::string_view server_nonce, std::uint32_t version);

class ServerHandshake {
 public:
  /// `server_nonce` empty: drawn from the CSPRNG (tests and the fuzzer pass one).
  ServerHandshake(std::string pairing_key, std::string robot_name, std::uint32_t session_id,
                  std::string server_nonce = {});

  /// Feeds one frame payload received from the console.
  HandshakeStep OnFrame(std::string_view payload);

  bool done() const { return state_ == State::kDone; }
  const SessionKeys& keys() const { return keys_; }
  const std::string& client_name() const { return client_name_; }

  std::uint32_t min_version = kMinSupportedVersion;
  std::uint32_t max_version = kProtocolVersion;
  std::uint32_t max_console_frame = 64 * 1024;
  std::uint32_t max_messages_per_second = 200;

 private:
  enum class State { kAwaitHello, kAwaitProof, kDone, kFailed };
  HandshakeStep Fail(int code, std::string message);

  std::string key_, robot_name_, client_nonce_, server_nonce_, client_name_;
  std::uint32_t session_id_;
  std::uint32_t version_ = 0;
  SessionKeys keys_;
  State state_ = State::kAwaitHello;
};

class ClientHandshake {
 public:
  ClientHandshake(std::string pairing_key, std::string client_name, std::string client_nonce = {});

  /// The Hello payload to send first.
  std::string Start();
  /// Feeds one frame payload received from the robot.
  HandshakeStep OnFrame(std::string_view payload);

  bool done() const { return state_ == State::kDone; }
  const SessionKeys& keys() const { return keys_; }
  const std::string& robot_name() const { return robot_name_; }
  std::uint32_t session_id() const { return session_id_; }
  std::uint32_t max_console_frame() const { return max_console_frame_; }

  std::uint32_t min_version = kMinSupportedVersion;
  std::uint32_t max_version = kProtocolVersion;

 private:
  enum class State { kStart, kAwaitChallenge, kAwaitOk, kDone, kFailed };
  HandshakeStep Fail(int code, std::string message);

  std::string key_, client_name_, client_nonce_, server_nonce_, robot_name_;
  std::uint32_t version_ = 0, session_id_ = 0, max_console_frame_ = 0;
  SessionKeys keys_;
  State state_ = State::kStart;
};

/// Serialized Handshake{error}, for errors raised outside the state machines.
std::string HandshakeErrorPayload(int code, std::string_view message, std::uint32_t retry_after_ms = 0);

}  // namespace classmate::net
