#pragma once
// One TCP connection of the link, either side: framing, the switch from plain
// handshake frames to sealed records, a bounded send queue. All methods run on
// the io_context's thread. Handlers are called on that thread too.

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "net/crypto.h"
#include "net/frame.h"

namespace classmate::net {

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  struct Handlers {
    /// A frame's payload: raw before EnableSealing(), decrypted after.
    std::function<void(std::string&& payload)> on_payload;
    /// Called once when the connection is gone, with the reason.
    std::function<void(const std::string& reason)> on_closed;
    /// A length prefix above the inbound limit arrived; reading has stopped.
    /// Unset: the connection just closes.
    std::function<void(std::size_t length)> on_oversized;
  };
  struct Limits {
    std::size_t max_inbound_frame = 1024;
    std::size_t soft_pending_bytes = 4 * 1024 * 1024;
    std::size_t hard_pending_bytes = 32 * 1024 * 1024;
  };

  Connection(boost::asio::ip::tcp::socket socket, Limits limits);

  void Start(Handlers handlers);

  /// Queues a frame as is (handshake phase).
  void SendPlain(const std::string& payload);
  /// From now on frames are sealed/opened with these keys; inbound frame limit changes.
  void EnableSealing(const std::string& tx_key, std::uint32_t tx_direction, const std::string& rx_key,
                     std::uint32_t rx_direction, std::size_t max_inbound_frame);
  bool sealed() const { return tx_.has_value(); }
  /// Queues a record (sealed once EnableSealing() ran). A droppable record is
  /// skipped when more than soft_pending_bytes wait; returns false then. Above
  /// hard_pending_bytes the connection closes.
  bool Send(const std::string& payload, bool droppable = false);
  /// Stops reading, lets queued frames go out (at most 1 s), then closes.
  void CloseAfterFlush(const std::string& reason);
  /// Closes now.
  void Close(const std::string& reason);

  bool open() const { return !closing_; }
  std::size_t pending_bytes() const { return pending_bytes_; }
  std::uint64_t bytes_received() const { return bytes_received_; }
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  const std::string& peer() const { return peer_; }           ///< "address:port"
  const std::string& peer_address() const { return peer_address_; }  ///< the address alone

 private:
  void Read();
  void OnRead(std::size_t n);
  void OnOversized();
  void Drain();
  void DrainRead();
  void Enqueue(std::string frame);
  void Write();
  void Finish(const std::string& reason);

  boost::asio::ip::tcp::socket socket_;
  boost::asio::steady_timer linger_;
  Limits limits_;
  Handlers handlers_;
  FrameDecoder decoder_;
  std::optional<RecordCipher> tx_, rx_;
  std::array<char, 64 * 1024> read_buffer_{};
  std::deque<std::string> queue_;
  std::size_t pending_bytes_ = 0;
  bool writing_ = false, closing_ = false, draining_ = false, read_pending_ = false, finished_ = false, reading_ = true;
  std::string close_reason_;
  std::uint64_t bytes_received_ = 0, bytes_sent_ = 0;
  std::string peer_, peer_address_;
};

}  // namespace classmate::net
