#include "net/frame.h"

namespace classmate::net {
namespace {

std::uint32_t ReadBigEndian32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return (std::uint32_t{u[0]} << 24) | (std::uint32_t{u[1]} << 16) | (std::uint32_t{u[2]} << 8) |
         std::uint32_t{u[3]};
}

}  // namespace

std::string EncodeFrame(std::string_view payload) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  std::string frame;
  frame.reserve(kFrameHeaderBytes + payload.size());
  frame.push_back(static_cast<char>((n >> 24) & 0xff));
  frame.push_back(static_cast<char>((n >> 16) & 0xff));
  frame.push_back(static_cast<char>((n >> 8) & 0xff));
  frame.push_back(static_cast<char>(n & 0xff));
  frame.append(payload.data(), payload.size());
  return frame;
}

FrameDecoder::Status FrameDecoder::Feed(const void* data, std::size_t size) {
  if (status_ != Status::kOk) return status_;
  // Compact before growing so the buffer never holds consumed frames.
  if (read_pos_ > 0 && (read_pos_ == buffer_.size() || read_pos_ > (1u << 16))) {
    buffer_.erase(0, read_pos_);
    read_pos_ = 0;
  }
  buffer_.append(static_cast<const char*>(data), size);
  CheckHeader();
  return status_;
}

void FrameDecoder::CheckHeader() {
  if (buffered() < kFrameHeaderBytes) return;
  const std::uint32_t length = ReadBigEndian32(buffer_.data() + read_pos_);
  if (length > max_payload_) {
    status_ = Status::kFrameTooLarge;
    rejected_length_ = length;
    buffer_.clear();
    read_pos_ = 0;
  }
}

bool FrameDecoder::Next(std::string* payload) {
  if (status_ != Status::kOk) return false;
  CheckHeader();
  if (status_ != Status::kOk || buffered() < kFrameHeaderBytes) return false;
  const std::uint32_t length = ReadBigEndian32(buffer_.data() + read_pos_);
  if (buffered() < kFrameHeaderBytes + length) return false;
  payload->assign(buffer_, read_pos_ + kFrameHeaderBytes, length);
  read_pos_ += kFrameHeaderBytes + length;
  // The next prefix, if already buffered, is checked by the next Next() or Feed(),
  // so that a limit changed after this frame (AuthOk) applies to it.
  return true;
}

}  // namespace classmate::net
