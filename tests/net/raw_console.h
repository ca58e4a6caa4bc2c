#pragma once
// A hand-driven console over a plain POSIX socket, for tests that need to do
// what RobotClient never does: stop mid-frame, send garbage, flood, go silent
// without closing. Every wait has a timeout.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "net/crypto.h"
#include "net/frame.h"
#include "net/proto/classmate.pb.h"

namespace classmate::net::testing {

class RawConsole {
 public:
  /// Connects to 127.0.0.1:port, from `source` (another loopback address, e.g. 127.0.0.2) if given.
  explicit RawConsole(std::uint16_t port, const char* source = nullptr);
  ~RawConsole();
  bool connected() const { return fd_ >= 0; }

  bool SendBytes(std::string_view bytes);
  /// Full handshake; true on AuthOk. On failure, *error gets the robot's reason.
  bool Handshake(const std::string& key, const std::string& name = "raw console", std::string* error = nullptr,
                 std::uint32_t min_version = 1, std::uint32_t max_version = 1);
  /// Sends a sealed ConsoleMessage (after Handshake()).
  bool Send(const v1::ConsoleMessage& message);
  /// Seals and sends these plaintext bytes as one record (after Handshake()).
  bool SendSealed(std::string_view plaintext);
  /// The handshake up to the AuthProof, then `after_proof` plaintexts sealed right
  /// behind it in the same write, without waiting for AuthOk. True on AuthOk.
  bool HandshakePipelined(const std::string& key, const std::vector<std::string>& after_proof);
  /// Next frame payload (opened after Handshake()), or nullopt on timeout/close.
  std::optional<std::string> ReceivePayload(double timeout_s);
  std::optional<v1::RobotMessage> Receive(double timeout_s);
  /// Receives until a message matching `pred` arrives.
  template <typename Pred>
  std::optional<v1::RobotMessage> ReceiveUntil(double timeout_s, Pred pred);
  /// Like ReceiveUntil(), but `timeout_s` bounds the whole wait, however many
  /// other messages keep arriving (ReceiveUntil's timeout counts quiet time).
  template <typename Pred>
  std::optional<v1::RobotMessage> ReceiveWithin(double timeout_s, Pred pred);
  /// True once the robot closed the connection (within timeout_s).
  bool WaitClosed(double timeout_s);
  void Close();

 private:
  int fd_ = -1;
  FrameDecoder decoder_{16 * 1024 * 1024};
  std::optional<RecordCipher> tx_, rx_;
  bool peer_closed_ = false;
};

/// A LeaseRequest{acquire: true}.
v1::ConsoleMessage LeaseMessage();
/// A VelocityCommand at `linear` m/s, valid for 150 ms.
v1::ConsoleMessage VelocityMessage(std::uint64_t seq, double linear);

template <typename Pred>
std::optional<v1::RobotMessage> RawConsole::ReceiveUntil(double timeout_s, Pred pred) {
  const double step = 0.05;
  for (double waited = 0.0; waited < timeout_s; waited += step) {
    while (auto m = Receive(step)) {
      if (pred(*m)) return m;
    }
    if (peer_closed_) return std::nullopt;
  }
  return std::nullopt;
}

template <typename Pred>
std::optional<v1::RobotMessage> RawConsole::ReceiveWithin(double timeout_s, Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline && !peer_closed_) {
    if (auto m = Receive(0.05)) {
      if (pred(*m)) return m;
    }
  }
  return std::nullopt;
}

}  // namespace classmate::net::testing
