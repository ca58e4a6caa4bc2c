#include "net/recording.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace classmate::net {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("classmate_rec_" + std::to_string(::getpid()) + name)).string();
}

TEST(Recording, RoundTripAndAtomicRename) {
  const std::string path = TempPath("a.cmrec");
  {
    RecordingWriter writer(path, 1, 1234);
    ASSERT_TRUE(writer.ok());
    EXPECT_TRUE(writer.Write(10, "first"));
    EXPECT_TRUE(writer.Write(20, std::string(1000, 'x')));
    EXPECT_FALSE(std::filesystem::exists(path));  // only the .partial until Close()
    EXPECT_TRUE(writer.Close());
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  RecordingReader reader(path);
  ASSERT_EQ(reader.error(), "");
  EXPECT_EQ(reader.protocol_version(), 1u);
  EXPECT_EQ(reader.start_unix_us(), 1234u);
  auto a = reader.Next();
  auto b = reader.Next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->time_ns, 10u);
  EXPECT_EQ(a->payload, "first");
  EXPECT_EQ(b->payload.size(), 1000u);
  EXPECT_FALSE(reader.Next());
  EXPECT_FALSE(reader.truncated());
  std::remove(path.c_str());
}

TEST(Recording, TruncatedFileReadsUpToTheLastWholeRecord) {
  const std::string path = TempPath("b.cmrec");
  {
    RecordingWriter writer(path, 1, 0);
    writer.Write(1, "whole");
    writer.Write(2, "cut off here");
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
  RecordingReader reader(path);
  ASSERT_EQ(reader.error(), "");
  ASSERT_TRUE(reader.Next());
  EXPECT_FALSE(reader.Next());
  EXPECT_TRUE(reader.truncated());
  std::remove(path.c_str());
}

TEST(Recording, RejectsOtherFiles) {
  const std::string path = TempPath("c.txt");
  std::ofstream(path) << "this is not a recording at all";
  EXPECT_NE(RecordingReader(path).error(), "");
  EXPECT_NE(RecordingReader(path + ".missing").error(), "");
  std::remove(path.c_str());
}


// Overwrites the length field of the record that starts at byte `offset`.
void SetLength(const std::string& path, std::uint64_t offset, std::uint32_t length) {
  std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
  f.seekp(static_cast<std::streamoff>(offset + 8));
  const char bytes[4] = {static_cast<char>(length >> 24), static_cast<char>(length >> 16),
                         static_cast<char>(length >> 8), static_cast<char>(length)};
  f.write(bytes, 4);
}

TEST(Recording, RecordLongerThanTheLimitIsAClearErrorAfterTheWholeRecords) {
  const std::string path = TempPath("d.cmrec");
  {
    RecordingWriter writer(path, 1, 0);
    writer.Write(1, "one");
    writer.Write(2, "two");
    writer.Write(3, "three");
  }
  SetLength(path, 24 + 12 + 3, 0xfffffff0u);  // the second record
  EXPECT_NE(CheckRecording(path).find("record 2 at byte 39 announces 4294967280 bytes"), std::string::npos)
      << CheckRecording(path);
  RecordingReader reader(path);
  ASSERT_EQ(reader.error(), "");
  auto first = reader.Next();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->payload, "one");
  EXPECT_FALSE(reader.Next());
  EXPECT_FALSE(reader.truncated());
  EXPECT_NE(reader.error().find("is damaged: record 2 at byte 39"), std::string::npos) << reader.error();
  EXPECT_NE(reader.error().find("the 1 records before it are whole"), std::string::npos) << reader.error();
  EXPECT_FALSE(reader.Next());  // and stays so
  std::remove(path.c_str());
}

TEST(Recording, CheckAcceptsWholeAndTruncatedFiles) {
  const std::string path = TempPath("e.cmrec");
  {
    RecordingWriter writer(path, 1, 0);
    writer.Write(1, "whole");
    writer.Write(2, "cut off here");
  }
  EXPECT_EQ(CheckRecording(path), "");
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 4);
  EXPECT_EQ(CheckRecording(path), "");
  EXPECT_NE(CheckRecording(path + ".missing"), "");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace classmate::net
