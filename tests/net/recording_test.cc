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

}  // namespace
}  // namespace classmate::net
