#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/io/session_reader.h"
#include "engine/io/session_writer.h"
#include "tests/io/session_fixture.h"

namespace classmate::io {
namespace {

namespace fs = std::filesystem;

using sim::SessionMetaJson;
using sim::SimConfig;
using sim::testing::ReadBytes;
using testing::Classroom;
using testing::WriteBytes;

// A short driven session in the classroom, as `classmate sim` writes it.
void WriteSession(const std::string& path, std::uint64_t seed, double seconds) {
  SimConfig c;
  c.seed = seed;
  testing::WriteDrivenSession(path, Classroom(), c, seconds);
}

class SessionFile : public testing::TempFiles {};

TEST_F(SessionFile, RoundTripKeepsEveryStreamAndTheGroundTruth) {
  const std::string path = Path("roundtrip.cms");
  WriteSession(path, 3, 2.0);
  // What the simulator produced, captured directly with the same seed.
  const world::World w = Classroom();
  SessionReader reader(path);
  EXPECT_EQ(reader.version(), kSessionVersion);
  ASSERT_EQ(reader.meta().objects.size(), w.objects.size());
  EXPECT_EQ(reader.meta().objects[0].class_id, static_cast<std::uint8_t>(world::ObjectClass::kFloor));
  EXPECT_NE(reader.meta_json().find("\"rplidar_a1\""), std::string::npos);
  SessionRecord r;
  int states = 0, odom = 0, scans = 0, frames = 0, commands = 0;
  double last_stamp = -1.0;
  while (reader.Next(&r)) {
    switch (r.type) {
      case SessionChunk::kState:
        ++states;
        EXPECT_GE(r.state.stamp, last_stamp);
        last_stamp = r.state.stamp;
        EXPECT_EQ(r.state.agents.size(), w.children.size());
        break;
      case SessionChunk::kOdom: ++odom; break;
      case SessionChunk::kScan:
        ++scans;
        ASSERT_TRUE(r.has_truth);
        EXPECT_EQ(r.scan.ranges.size(), 360u);
        EXPECT_EQ(r.scan_truth.classes.size(), 360u);
        EXPECT_DOUBLE_EQ(r.scan.stamp, last_stamp);  // truth precedes the reading
        break;
      case SessionChunk::kRgbd:
        ++frames;
        ASSERT_TRUE(r.has_truth);
        EXPECT_EQ(r.frame.intrinsics.width, 320);
        EXPECT_EQ(r.frame.depth.size(), 320u * 240u);
        EXPECT_EQ(r.frame_truth.object_ids.size(), 320u * 240u);
        break;
      case SessionChunk::kCommand: ++commands; break;
      default: ADD_FAILURE() << "unexpected chunk";
    }
  }
  // 2 s at 50 / 10 / 15 Hz, first readings at t = 0 and the last at t = 2.
  EXPECT_EQ(odom, 101);
  EXPECT_EQ(scans, 21);
  EXPECT_EQ(frames, 31);
  EXPECT_EQ(commands, 20);
  // One state per distinct stamp: the 101 odometry stamps (every scan is on
  // one of them) and the 20 camera stamps that are not (k/15 s, k not a multiple of 3).
  EXPECT_EQ(states, 121);
  EXPECT_FALSE(reader.Next(&r));
}

TEST_F(SessionFile, SameSeedGivesTheSameBytes) {
  const std::string a = Path("a.cms"), b = Path("b.cms"), c = Path("c.cms");
  WriteSession(a, 11, 3.0);
  WriteSession(b, 11, 3.0);
  WriteSession(c, 12, 3.0);
  const std::string bytes_a = ReadBytes(a);
  ASSERT_GT(bytes_a.size(), 100000u);
  EXPECT_TRUE(bytes_a == ReadBytes(b));
  EXPECT_FALSE(bytes_a == ReadBytes(c));
}

TEST_F(SessionFile, TruncatedFileIsReportedAfterItsCompleteChunks) {
  const std::string path = Path("full.cms"), cut = Path("cut.cms");
  WriteSession(path, 2, 1.0);
  const std::string bytes = ReadBytes(path);
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  SessionReader reader(cut);
  SessionRecord r;
  int delivered = 0;
  try {
    while (reader.Next(&r)) ++delivered;
    FAIL() << "a truncated file must not read cleanly";
  } catch (const SessionError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(cut), std::string::npos) << msg;
    EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  }
  EXPECT_GT(delivered, 10);
  // Cut exactly at a chunk boundary: the missing END chunk is reported.
  SessionReader whole(path);
  std::uint64_t boundary = 0;
  for (int i = 0; i < 5 && whole.Next(&r); ++i) boundary = r.offset;
  WriteBytes(cut, bytes.substr(0, boundary));
  SessionReader at_boundary(cut);
  try {
    while (at_boundary.Next(&r)) {
    }
    FAIL();
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("END chunk is missing"), std::string::npos) << e.what();
  }
}

TEST_F(SessionFile, CorruptBytesAreDetected) {
  const std::string path = Path("good.cms"), bad = Path("bad.cms");
  WriteSession(path, 2, 1.0);
  std::string bytes = ReadBytes(path);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);
  WriteBytes(bad, bytes);
  SessionReader reader(bad);
  SessionRecord r;
  try {
    while (reader.Next(&r)) {
    }
    FAIL();
  } catch (const SessionError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt"), std::string::npos) << e.what();
  }
}

TEST_F(SessionFile, OtherFilesAreRejectedClearly) {
  const std::string junk = Path("junk.cms"), short_file = Path("short.cms"), future = Path("v9.cms");
  WriteBytes(junk, "this is not a session file at all, just some text");
  WriteBytes(short_file, "CLMT");
  std::string header(kSessionFile.magic, 8);
  header += std::string("\x09\0\0\0\0\0\0\0", 8);
  WriteBytes(future, header);
  for (const auto& [path, expect] : {std::pair<std::string, std::string>{junk, "not a Classmate session"},
                                     {short_file, "truncated"},
                                     {future, "unsupported session format version 9"},
                                     {Path("missing.cms"), "cannot open"}}) {
    try {
      SessionReader reader(path);
      FAIL() << path;
    } catch (const SessionError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST_F(SessionFile, UnfinishedWriterLeavesNoFile) {
  const std::string path = Path("unfinished.cms");
  {
    const world::World w = sim::testing::FlatWorld("");
    SessionWriter writer(path, SessionMetaJson(w, SimConfig()));
    writer.WriteCommand({0.0, 0.1, 0.0});
    EXPECT_FALSE(fs::exists(path));  // only the temporary file exists while writing
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& entry : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(entry.path().string().find(path + ".tmp"), std::string::npos) << entry.path();
  }
}

TEST_F(SessionFile, MinimalMetaIsEnoughForALiveRecording) {
  const std::string path = Path("minimal.cms");
  {
    SessionWriter writer(path, R"({"format": "classmate-session", "version": 1, "source": "robot"})");
    OdometryReading odom;
    odom.stamp = 0.5;
    odom.odom_from_base = Rigid2(1.0, 2.0, 0.3);
    writer.WriteOdometry(odom);
    writer.Finish();
  }
  SessionReader reader(path);
  EXPECT_TRUE(reader.meta().objects.empty());
  SessionRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.type, SessionChunk::kOdom);
  EXPECT_DOUBLE_EQ(r.odometry.odom_from_base.y, 2.0);
  EXPECT_FALSE(reader.Next(&r));
}

TEST_F(SessionFile, LiveDataWithoutTruthRoundTrips) {
  const std::string path = Path("live.cms");
  LaserScan scan;
  scan.stamp = 1.5;
  scan.angle_min = -1.0f;
  scan.angle_increment = 0.5f;
  scan.range_min = 0.1f;
  scan.range_max = 8.0f;
  scan.ranges = {1.0f, LaserScan::kNoReturn, 2.5f, 3.0f, 0.5f};
  {
    const world::World w = sim::testing::FlatWorld("");
    SessionWriter writer(path, SessionMetaJson(w, SimConfig(), "robot"));
    writer.WriteScan(scan);
    writer.Finish();
  }
  SessionReader reader(path);
  EXPECT_NE(reader.meta_json().find("\"robot\""), std::string::npos);
  SessionRecord r;
  ASSERT_TRUE(reader.Next(&r));
  EXPECT_EQ(r.type, SessionChunk::kScan);
  EXPECT_FALSE(r.has_truth);
  EXPECT_EQ(r.scan.ranges.size(), 5u);
  EXPECT_TRUE(std::isinf(r.scan.ranges[1]));
  EXPECT_FLOAT_EQ(r.scan.ranges[2], 2.5f);
  EXPECT_DOUBLE_EQ(r.scan.stamp, 1.5);
  EXPECT_FALSE(reader.Next(&r));
}

}  // namespace
}  // namespace classmate::io
