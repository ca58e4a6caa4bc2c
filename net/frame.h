#pragma once
// Length-prefixed framing (docs/protocol.md §2): every frame is a 4-byte
// big-endian payload length followed by that many payload bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace classmate::net {

constexpr std::size_t kFrameHeaderBytes = 4;

/// Returns the frame carrying `payload`: 4-byte big-endian length, then payload.
std::string EncodeFrame(std::string_view payload);

/// Incremental decoder: feed it whatever the socket delivered, then pop whole
/// frames. A length prefix above the limit is a fatal error: the decoder stops
/// accepting input and the connection must be closed. Memory held is bounded by
/// header + max_payload + the last Feed().
class FrameDecoder {
 public:
  enum class Status { kOk, kFrameTooLarge };

  explicit FrameDecoder(std::size_t max_payload) : max_payload_(max_payload) {}

  /// Appends bytes. Returns kFrameTooLarge once a prefix exceeded the limit.
  Status Feed(const void* data, std::size_t size);

  /// Pops the next complete payload into *payload. Returns false when no
  /// whole frame is buffered (or after an error).
  bool Next(std::string* payload);

  /// Changes the limit; it applies to every frame not yet returned by Next().
  void set_max_payload(std::size_t max_payload) { max_payload_ = max_payload; }
  std::size_t max_payload() const { return max_payload_; }
  Status status() const { return status_; }
  /// Bytes buffered but not yet returned.
  std::size_t buffered() const { return buffer_.size() - read_pos_; }
  /// Length announced by the offending prefix, after kFrameTooLarge.
  std::uint32_t rejected_length() const { return rejected_length_; }

 private:
  void CheckHeader();

  std::size_t max_payload_;
  std::string buffer_;
  std::size_t read_pos_ = 0;
  Status status_ = Status::kOk;
  std::uint32_t rejected_length_ = 0;
};

}  // namespace classmate::net
