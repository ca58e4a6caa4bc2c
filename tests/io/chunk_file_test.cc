// The generic chunk container, used with a format of its own (not a session).

#include "engine/io/chunk_file.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/session_format.h"
#include "tests/io/session_fixture.h"

namespace classmate::io {
namespace {

constexpr ChunkFileFormat kTestFormat = {{'C', 'L', 'M', 'T', 'T', 'E', 'S', 'T'}, 3, "test"};
constexpr std::uint32_t kAlpha = FourCc('A', 'L', 'P', 'H');
constexpr std::uint32_t kBeta = FourCc('B', 'E', 'T', 'A');

std::vector<std::uint8_t> Repetitive(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i % 7);
  return v;
}

// Bytes that do not deflate: a linear congruential sequence.
std::vector<std::uint8_t> Noise(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  std::uint32_t x = 12345;
  for (auto& b : v) b = static_cast<std::uint8_t>((x = x * 1103515245u + 12345u) >> 24);
  return v;
}

class ChunkFile : public testing::TempFiles {
 protected:
  // Three chunks: repetitive (deflated), noise (stored although asked to deflate), empty.
  std::string WriteThree(const std::string& name) {
    const std::string path = Path(name);
    ChunkWriter w(path, kTestFormat);
    w.Write(kAlpha, Repetitive(5000), 6);
    w.Write(kBeta, Noise(3000), 6);
    w.Write(kAlpha, {});
    EXPECT_EQ(w.chunks_written(), 3u);
    w.Finish();
    return path;
  }
};

TEST_F(ChunkFile, AnotherFormatRoundTripsItsChunks) {
  const std::string path = WriteThree("three.cmt");
  ChunkReader r(path, kTestFormat);
  EXPECT_EQ(r.version(), 3u);
  Chunk c;
  ASSERT_TRUE(r.Next(&c));
  EXPECT_EQ(c.type, kAlpha);
  EXPECT_EQ(c.offset, kChunkFileHeaderSize);
  EXPECT_EQ(c.payload, Repetitive(5000));
  ASSERT_TRUE(r.Next(&c));
  EXPECT_EQ(FourCcName(c.type), "BETA");
  EXPECT_EQ(c.payload, Noise(3000));
  ASSERT_TRUE(r.Next(&c));
  EXPECT_TRUE(c.payload.empty());
  EXPECT_FALSE(r.Next(&c));
  EXPECT_EQ(r.position(), r.size());
}

TEST_F(ChunkFile, DeflatesOnlyWhenThatIsSmaller) {
  const std::string bytes = sim::testing::ReadBytes(WriteThree("sizes.cmt"));
  // Header, then the deflated ALPH chunk (much less than 5000 bytes), then
  // BETA stored as it is: its header says stored == raw == 3000, flags 0.
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + kChunkFileHeaderSize + 8, 8);
  EXPECT_LT(stored, 500u);
  const std::size_t beta = kChunkFileHeaderSize + kChunkHeaderSize + stored;
  std::uint32_t flags = 1;
  std::uint64_t beta_stored = 0, beta_raw = 0;
  std::memcpy(&flags, bytes.data() + beta + 4, 4);
  std::memcpy(&beta_stored, bytes.data() + beta + 8, 8);
  std::memcpy(&beta_raw, bytes.data() + beta + 16, 8);
  EXPECT_EQ(flags, 0u);
  EXPECT_EQ(beta_stored, 3000u);
  EXPECT_EQ(beta_raw, 3000u);
}

TEST_F(ChunkFile, FormatsDoNotReadEachOther) {
  const std::string path = WriteThree("mine.cmt");
  try {
    ChunkReader r(path, kSessionFile);
    FAIL();
  } catch (const ChunkFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": byte 0: not a Classmate session file (bad magic)");
  }
  ChunkFileFormat newer = kTestFormat;
  newer.version = 4;
  try {
    ChunkReader r(path, newer);
    FAIL();
  } catch (const ChunkFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": byte 8: unsupported test format version 3 (this build reads 4)");
  }
}

TEST_F(ChunkFile, TruncatedChunkIsReportedWithItsOffsetAfterTheCompleteOnes) {
  const std::string bytes = sim::testing::ReadBytes(WriteThree("whole.cmt"));
  const std::string cut = Path("cut.cmt");
  testing::WriteBytes(cut, bytes.substr(0, bytes.size() - 28 - 1000));  // into BETA's payload
  ChunkReader r(cut, kTestFormat);
  Chunk c;
  ASSERT_TRUE(r.Next(&c));
  EXPECT_EQ(c.payload, Repetitive(5000));
  const std::uint64_t beta = r.position();
  try {
    r.Next(&c);
    FAIL();
  } catch (const ChunkFileError& e) {
    EXPECT_EQ(std::string(e.what()), cut + ": byte " + std::to_string(beta) +
                                         ": truncated: chunk 'BETA' declares 3000 bytes, only 2000 remain");
  }
}

TEST_F(ChunkFile, AFlippedBitIsAChecksumMismatch) {
  std::string bytes = sim::testing::ReadBytes(WriteThree("good.cmt"));
  bytes[bytes.size() - 28 - 10] ^= 0x10;  // inside BETA's payload
  const std::string bad = Path("bad.cmt");
  testing::WriteBytes(bad, bytes);
  ChunkReader r(bad, kTestFormat);
  Chunk c;
  ASSERT_TRUE(r.Next(&c));
  try {
    r.Next(&c);
    FAIL();
  } catch (const ChunkFileError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt chunk 'BETA': checksum mismatch"), std::string::npos) << e.what();
  }
}

TEST_F(ChunkFile, NothingAppearsUnderTheFinalNameBeforeFinish) {
  const std::string path = Path("atomic.cmt");
  {
    ChunkWriter w(path, kTestFormat);
    w.Write(kAlpha, Repetitive(10));
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(path + ".tmp-" + std::to_string(::getpid())));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp-" + std::to_string(::getpid())));
  ChunkWriter w(path, kTestFormat);
  w.Finish();
  EXPECT_THROW(w.Write(kAlpha, {}), ChunkFileError);
  ChunkReader r(path, kTestFormat);
  Chunk c;
  EXPECT_FALSE(r.Next(&c));  // a header alone is a valid, empty chunk file
}

}  // namespace
}  // namespace classmate::io
