#include "net/frame.h"
#include "net/limits.h"

#include <gtest/gtest.h>

namespace classmate::net {
namespace {

TEST(FrameDecoder, ReassemblesFramesFedOneByteAtATime) {
  const std::string stream = EncodeFrame("hello") + EncodeFrame("") + EncodeFrame(std::string(300, 'x'));
  FrameDecoder decoder(1024);
  std::vector<std::string> frames;
  std::string payload;
  for (char c : stream) {
    ASSERT_EQ(decoder.Feed(&c, 1), FrameDecoder::Status::kOk);
    while (decoder.Next(&payload)) frames.push_back(payload);
  }
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0], "hello");
  EXPECT_EQ(frames[1], "");
  EXPECT_EQ(frames[2], std::string(300, 'x'));
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(FrameDecoder, LengthPrefixIsBigEndian) {
  const std::string frame = EncodeFrame(std::string(258, 'a'));
  ASSERT_EQ(frame.size(), 262u);
  EXPECT_EQ(frame.substr(0, 4), std::string("\x00\x00\x01\x02", 4));
}

TEST(FrameDecoder, RejectsOversizedPrefixBeforeThePayloadArrives) {
  FrameDecoder decoder(100);
  const std::string header("\x00\x00\x00\x65", 4);  // 101 bytes announced
  EXPECT_EQ(decoder.Feed(header.data(), header.size()), FrameDecoder::Status::kFrameTooLarge);
  EXPECT_EQ(decoder.rejected_length(), 101u);
  std::string payload;
  EXPECT_FALSE(decoder.Next(&payload));
  const std::string more = EncodeFrame("ok");
  EXPECT_EQ(decoder.Feed(more.data(), more.size()), FrameDecoder::Status::kFrameTooLarge);
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(FrameDecoder, AcceptsExactlyTheLimit) {
  FrameDecoder decoder(100);
  const std::string frame = EncodeFrame(std::string(100, 'z'));
  ASSERT_EQ(decoder.Feed(frame.data(), frame.size()), FrameDecoder::Status::kOk);
  std::string payload;
  ASSERT_TRUE(decoder.Next(&payload));
  EXPECT_EQ(payload.size(), 100u);
}

TEST(FrameDecoder, DetectsOversizedSecondFrameInSameChunk) {
  FrameDecoder decoder(10);
  const std::string stream = EncodeFrame("abc") + std::string("\xff\xff\xff\xff", 4);
  decoder.Feed(stream.data(), stream.size());
  std::string payload;
  ASSERT_TRUE(decoder.Next(&payload));
  EXPECT_EQ(payload, "abc");
  EXPECT_FALSE(decoder.Next(&payload));
  EXPECT_EQ(decoder.status(), FrameDecoder::Status::kFrameTooLarge);
}

TEST(FrameDecoder, HalfFrameStaysBuffered) {
  FrameDecoder decoder(1024);
  const std::string frame = EncodeFrame("0123456789");
  decoder.Feed(frame.data(), 8);
  std::string payload;
  EXPECT_FALSE(decoder.Next(&payload));
  EXPECT_EQ(decoder.buffered(), 8u);
  decoder.Feed(frame.data() + 8, frame.size() - 8);
  ASSERT_TRUE(decoder.Next(&payload));
  EXPECT_EQ(payload, "0123456789");
}


TEST(FrameDecoder, NewLimitAppliesToAFrameAlreadyBufferedBehindTheLastOne) {
  // The handshake's last frame and a larger sealed record pipelined behind it
  // arrive in one read; the limit is raised once the first frame is handled.
  FrameDecoder decoder(10);
  const std::string stream = EncodeFrame("proof") + EncodeFrame(std::string(50, 'r'));
  ASSERT_EQ(decoder.Feed(stream.data(), stream.size()), FrameDecoder::Status::kOk);
  std::string payload;
  ASSERT_TRUE(decoder.Next(&payload));
  EXPECT_EQ(payload, "proof");
  decoder.set_max_payload(100);
  ASSERT_TRUE(decoder.Next(&payload));
  EXPECT_EQ(payload.size(), 50u);
  EXPECT_EQ(decoder.status(), FrameDecoder::Status::kOk);
}


TEST(TickDue, KeepsAFixedScheduleWhenCallsComeLateAndSkipsAfterAStall) {
  // Called every 10 ms, 1 to 7 ms late (a control loop's wake-up jitter): one
  // tick per 100 ms. Scheduling from the call's time instead (next = now +
  // period) gives a tick 110 ms after the last whenever the jitter shrinks.
  double next = 0.0;
  int ticks = 0;
  for (int i = 0; i <= 1000; ++i) ticks += TickDue(i * 0.01 + 0.001 + (i % 3) * 0.003, 0.1, &next) ? 1 : 0;
  EXPECT_EQ(ticks, 101);  // 0, 0.1, ..., 10.0
  // A stall of 0.35 s: one tick, then the schedule restarts there (no burst of three).
  EXPECT_TRUE(TickDue(10.4, 0.1, &next));
  EXPECT_FALSE(TickDue(10.41, 0.1, &next));
  EXPECT_FALSE(TickDue(10.49, 0.1, &next));
  EXPECT_TRUE(TickDue(10.51, 0.1, &next));
}

}  // namespace
}  // namespace classmate::net
