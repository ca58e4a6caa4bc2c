#include "net/connection.h"

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

#include <chrono>
#include <utility>

namespace classmate::net {

namespace asio = boost::asio;
using boost::system::error_code;

Connection::Connection(asio::ip::tcp::socket socket, Limits limits)
    : socket_(std::move(socket)),
      linger_(socket_.get_executor()),
      limits_(limits),
      decoder_(limits.max_inbound_frame) {
  error_code ec;
  const auto endpoint = socket_.remote_endpoint(ec);
  peer_address_ = ec ? "?" : endpoint.address().to_string();
  peer_ = ec ? "?" : peer_address_ + ":" + std::to_string(endpoint.port());
  socket_.set_option(asio::ip::tcp::no_delay(true), ec);
}

void Connection::Start(Handlers handlers) {
  handlers_ = std::move(handlers);
  Read();
}

void Connection::Read() {
  if (closing_ || !reading_) return;
  read_pending_ = true;
  socket_.async_read_some(asio::buffer(read_buffer_),
                          [self = shared_from_this()](const error_code& ec, std::size_t n) {
                            self->read_pending_ = false;
                            if (!ec && self->draining_) {
                              self->DrainRead();
                              return;
                            }
                            if (ec) {
                              self->Finish(ec == asio::error::eof ? "peer closed the connection"
                                                                  : "read error: " + ec.message());
                              return;
                            }
                            self->OnRead(n);
                          });
}

void Connection::OnRead(std::size_t n) {
  if (closing_) return;
  bytes_received_ += n;
  if (decoder_.Feed(read_buffer_.data(), n) != FrameDecoder::Status::kOk) {
    OnOversized();
    return;
  }
  std::string payload;
  while (!closing_ && reading_ && decoder_.Next(&payload)) {
    if (rx_) {
      auto plain = rx_->Open(payload);
      if (!plain) {
        Close("record failed authentication (tampered, replayed or wrong key)");
        return;
      }
      handlers_.on_payload(std::move(*plain));
    } else {
      handlers_.on_payload(std::move(payload));
    }
  }
  if (!closing_ && decoder_.status() != FrameDecoder::Status::kOk) {
    OnOversized();
    return;
  }
  Read();
}

void Connection::OnOversized() {
  reading_ = false;
  if (handlers_.on_oversized) {
    handlers_.on_oversized(decoder_.rejected_length());
    return;
  }
  Close("frame length " + std::to_string(decoder_.rejected_length()) + " above the limit of " +
        std::to_string(decoder_.max_payload()) + " bytes");
}

void Connection::SendPlain(const std::string& payload) {
  if (closing_ && finished_) return;
  Enqueue(EncodeFrame(payload));
}

void Connection::EnableSealing(const std::string& tx_key, std::uint32_t tx_direction,
                               const std::string& rx_key, std::uint32_t rx_direction,
                               std::size_t max_inbound_frame) {
  tx_.emplace(tx_key, tx_direction);
  rx_.emplace(rx_key, rx_direction);
  decoder_.set_max_payload(max_inbound_frame + kTagBytes);
}

bool Connection::Send(const std::string& payload, bool droppable) {
  if (closing_) return false;
  if (droppable && pending_bytes_ > limits_.soft_pending_bytes) return false;
  Enqueue(EncodeFrame(tx_ ? tx_->Seal(payload) : payload));
  if (pending_bytes_ > limits_.hard_pending_bytes) {
    Close("peer too slow: " + std::to_string(pending_bytes_) + " bytes pending");
    return false;
  }
  return true;
}

void Connection::Enqueue(std::string frame) {
  if (finished_) return;
  pending_bytes_ += frame.size();
  queue_.push_back(std::move(frame));
  Write();
}

void Connection::Write() {
  if (writing_ || queue_.empty() || finished_) return;
  writing_ = true;
  asio::async_write(socket_, asio::buffer(queue_.front()),
                    [self = shared_from_this()](const error_code& ec, std::size_t n) {
                      self->writing_ = false;
                      if (self->finished_) return;  // closed meanwhile: the queue is gone
                      if (ec) {
                        self->Finish("write error: " + ec.message());
                        return;
                      }
                      self->bytes_sent_ += n;
                      self->pending_bytes_ -= self->queue_.front().size();
                      self->queue_.pop_front();
                      if (self->queue_.empty() && self->closing_) {
                        self->Drain();
                        return;
                      }
                      self->Write();
                    });
}

void Connection::CloseAfterFlush(const std::string& reason) {
  if (closing_) return;
  closing_ = true;
  reading_ = false;
  close_reason_ = reason;
  linger_.expires_after(std::chrono::seconds(1));
  linger_.async_wait([self = shared_from_this()](const error_code& ec) {
    if (!ec) self->Finish(self->close_reason_);
  });
  if (queue_.empty() && !writing_) Drain();
}

void Connection::Drain() {
  // Half-close, then read and discard until the peer closes too (or the linger
  // timer fires): closing with unread input would send a RST, and the peer's
  // kernel could drop our last frames (the error message) before delivering them.
  if (finished_ || draining_) return;
  draining_ = true;
  error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_send, ec);
  if (!read_pending_) DrainRead();
}

void Connection::DrainRead() {
  read_pending_ = true;
  socket_.async_read_some(asio::buffer(read_buffer_), [self = shared_from_this()](const error_code& ec, std::size_t) {
    self->read_pending_ = false;
    if (ec) {
      self->Finish(self->close_reason_);
      return;
    }
    self->DrainRead();
  });
}

void Connection::Close(const std::string& reason) {
  closing_ = true;
  Finish(reason);
}

void Connection::Finish(const std::string& reason) {
  if (finished_) return;
  finished_ = true;
  closing_ = true;
  error_code ec;
  linger_.cancel();
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  queue_.clear();
  pending_bytes_ = 0;
  auto on_closed = std::move(handlers_.on_closed);
  handlers_.on_closed = nullptr;
  if (on_closed) on_closed(reason);
  // Drop the handlers (and what they captured) once no handler runs any more.
  asio::post(socket_.get_executor(), [self = shared_from_this()] { self->handlers_ = {}; });
}

}  // namespace classmate::net
