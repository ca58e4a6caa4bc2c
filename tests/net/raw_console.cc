#include "raw_console.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "net/handshake.h"

namespace classmate::net::testing {

RawConsole::RawConsole(std::uint16_t port, const char* source) {
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (source) {
    sockaddr_in from{};
    from.sin_family = AF_INET;
    ::inet_pton(AF_INET, source, &from.sin_addr);
    ::bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof(from));
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    ::close(fd_);
    fd_ = -1;
    return;
  }
  int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

RawConsole::~RawConsole() { Close(); }

void RawConsole::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool RawConsole::SendBytes(std::string_view bytes) {
  while (!bytes.empty() && fd_ >= 0) {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return bytes.empty();
}

std::optional<std::string> RawConsole::ReceivePayload(double timeout_s) {
  std::string payload;
  const int timeout_ms = static_cast<int>(timeout_s * 1000);
  while (!decoder_.Next(&payload)) {
    if (fd_ < 0 || peer_closed_) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) {
      peer_closed_ = true;
      return std::nullopt;
    }
    if (decoder_.Feed(buffer, static_cast<std::size_t>(n)) != FrameDecoder::Status::kOk) return std::nullopt;
  }
  if (rx_) return rx_->Open(payload);
  return payload;
}

std::optional<v1::RobotMessage> RawConsole::Receive(double timeout_s) {
  auto payload = ReceivePayload(timeout_s);
  v1::RobotMessage m;
  if (!payload || !m.ParseFromString(*payload)) return std::nullopt;
  return m;
}

bool RawConsole::Handshake(const std::string& key, const std::string& name, std::string* error,
                           std::uint32_t min_version, std::uint32_t max_version) {
  ClientHandshake hs(key, name);
  hs.min_version = min_version;
  hs.max_version = max_version;
  if (!SendBytes(EncodeFrame(hs.Start()))) return false;
  while (!hs.done()) {
    auto payload = ReceivePayload(5.0);
    if (!payload) {
      if (error) *error = "no reply";
      return false;
    }
    const HandshakeStep step = hs.OnFrame(*payload);
    for (const auto& reply : step.replies) SendBytes(EncodeFrame(reply));
    if (step.state == HandshakeStep::State::kFailed) {
      if (error) *error = step.error;
      return false;
    }
  }
  tx_.emplace(hs.keys().client_to_server, RecordCipher::kClientToServer);
  rx_.emplace(hs.keys().server_to_client, RecordCipher::kServerToClient);
  return true;
}

bool RawConsole::Send(const v1::ConsoleMessage& message) {
  if (!tx_) return false;
  return SendBytes(EncodeFrame(tx_->Seal(message.SerializeAsString())));
}

bool RawConsole::SendSealed(std::string_view plaintext) {
  if (!tx_) return false;
  return SendBytes(EncodeFrame(tx_->Seal(plaintext)));
}

bool RawConsole::HandshakePipelined(const std::string& key, const std::vector<std::string>& after_proof) {
  const std::string nonce = RandomBytes(kNonceBytes);
  ClientHandshake hs(key, "pipelining console", nonce);
  if (!SendBytes(EncodeFrame(hs.Start()))) return false;
  auto challenge = ReceivePayload(5.0);
  v1::Handshake parsed;
  if (!challenge || !parsed.ParseFromString(*challenge) || !parsed.has_challenge()) return false;
  const HandshakeStep step = hs.OnFrame(*challenge);
  if (step.replies.size() != 1) return false;
  // The keys follow from the Challenge: the console need not wait for AuthOk.
  const SessionKeys keys =
      DeriveSessionKeys(key, nonce, parsed.challenge().server_nonce(), parsed.challenge().version());
  tx_.emplace(keys.client_to_server, RecordCipher::kClientToServer);
  std::string bytes = EncodeFrame(step.replies[0]);
  for (const auto& plaintext : after_proof) bytes += EncodeFrame(tx_->Seal(plaintext));
  if (!SendBytes(bytes)) return false;
  auto ok = ReceivePayload(5.0);
  if (!ok || !parsed.ParseFromString(*ok) || !parsed.has_ok()) return false;
  rx_.emplace(keys.server_to_client, RecordCipher::kServerToClient);
  return true;
}

bool RawConsole::WaitClosed(double timeout_s) {
  const double step = 0.05;
  for (double waited = 0.0; waited < timeout_s && !peer_closed_; waited += step) {
    if (fd_ < 0) return true;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(step * 1000)) <= 0) continue;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) peer_closed_ = true;
  }
  return peer_closed_;
}

v1::ConsoleMessage LeaseMessage() {
  v1::ConsoleMessage m;
  m.mutable_lease()->set_acquire(true);
  return m;
}

v1::ConsoleMessage VelocityMessage(std::uint64_t seq, double linear) {
  v1::ConsoleMessage v;
  v.mutable_velocity()->set_seq(seq);
  v.mutable_velocity()->set_linear(linear);
  v.mutable_velocity()->set_ttl_ms(150);
  return v;
}

}  // namespace classmate::net::testing
