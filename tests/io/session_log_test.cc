// Sessions read as laser logs (io::ReadLog), on sessions the tests write by
// running the simulator briefly.

#include "engine/io/session_log.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/io/log_data.h"
#include "engine/io/session_reader.h"
#include "engine/io/session_writer.h"
#include "tests/io/session_fixture.h"

namespace classmate::io {
namespace {

using sim::testing::ReadBytes;
using testing::WriteBytes;

class SessionLog : public testing::TempFiles {
 protected:
  // 2 s in the classroom with the laser mounted off-centre; no camera, to keep it quick.
  std::string WriteClassroomSession(const std::string& name) {
    const std::string path = Path(name);
    sim::SimConfig c;
    c.seed = 5;
    c.camera_enabled = false;
    c.base_from_laser = Rigid2(0.08, -0.02, 0.05);
    testing::WriteDrivenSession(path, testing::Classroom(), c, 2.0);
    return path;
  }
};

TEST_F(SessionLog, ReadLogRecognisesASessionByItsMagic) {
  const std::string path = WriteClassroomSession("driven.cms");
  const LogData log = ReadLog(path);
  EXPECT_TRUE(log.warnings.empty());
  // 2 s at 10 Hz and 50 Hz, first readings at t = 0 and the last at t = 2.
  ASSERT_EQ(log.scans.size(), 21u);
  EXPECT_EQ(log.odometry.size(), 101u);
  EXPECT_EQ(log.scans[0].ranges.size(), 360u);
  EXPECT_DOUBLE_EQ(log.scans[20].stamp, 2.0);
  EXPECT_EQ(log.world_file, std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
  EXPECT_DOUBLE_EQ(log.base_from_laser.x, 0.08);
  EXPECT_DOUBLE_EQ(log.base_from_laser.y, -0.02);
  EXPECT_DOUBLE_EQ(log.base_from_laser.theta, 0.05);
}

TEST_F(SessionLog, GroundTruthIsTheTrueBasePoseAtEveryStateStamp) {
  const std::string path = WriteClassroomSession("truth.cms");
  const LogData log = ReadLog(path);
  // Without the camera every state stamp is an odometry stamp.
  ASSERT_EQ(log.ground_truth.size(), 101u);
  const world::World w = testing::Classroom();
  EXPECT_DOUBLE_EQ(log.ground_truth[0].stamp, 0.0);
  EXPECT_DOUBLE_EQ(log.ground_truth[0].pose.x, w.robot_start.x);
  EXPECT_DOUBLE_EQ(log.ground_truth[0].pose.theta, w.robot_start.theta);
  // Every scan's ground truth is the state of its stamp.
  SessionReader reader(path);
  SessionRecord r;
  int scans = 0;
  while (reader.Next(&r)) {
    if (r.type != SessionChunk::kScan) continue;
    ++scans;
    const auto state = std::find_if(log.ground_truth.begin(), log.ground_truth.end(),
                                    [&](const StampedPose& p) { return p.stamp == r.scan.stamp; });
    ASSERT_NE(state, log.ground_truth.end()) << r.scan.stamp;
    EXPECT_EQ(state->pose.x, r.scan_truth.map_from_base.x);
    EXPECT_EQ(state->pose.y, r.scan_truth.map_from_base.y);
    EXPECT_EQ(state->pose.theta, r.scan_truth.map_from_base.theta);
  }
  EXPECT_EQ(scans, 21);
  EXPECT_GT(std::hypot(log.ground_truth.back().pose.x - w.robot_start.x,
                       log.ground_truth.back().pose.y - w.robot_start.y), 0.05);  // the robot drove
}

TEST_F(SessionLog, MountComesFromTheScansGroundTruthWhenMetaLacksIt) {
  const std::string path = Path("minimal.cms");
  LaserScan scan;
  scan.angle_increment = 0.1f;
  scan.range_min = 0.1f;
  scan.range_max = 10.0f;
  scan.ranges.assign(4, 1.0f);
  ScanTruth truth;
  truth.map_from_base = Rigid2(1.0, 2.0, 0.5);
  truth.map_from_laser = truth.map_from_base * Rigid2(0.2, 0.0, 0.1);
  truth.object_ids.assign(4, ScanTruth::kNoObject);
  truth.classes.assign(4, 0);
  truth.true_ranges.assign(4, 1.0f);
  truth.outcomes.assign(4, 0);
  {
    SessionWriter w(path, R"({"format": "classmate-session", "version": 1, "source": "robot"})");
    w.WriteScan(scan, &truth);
    w.Finish();
  }
  const LogData log = ReadLog(path);
  EXPECT_NEAR(log.base_from_laser.x, 0.2, 1e-12);
  EXPECT_NEAR(log.base_from_laser.y, 0.0, 1e-12);
  EXPECT_NEAR(log.base_from_laser.theta, 0.1, 1e-12);
  EXPECT_TRUE(log.ground_truth.empty());  // no STAT chunks
  EXPECT_TRUE(log.world_file.empty());
}

TEST_F(SessionLog, TruncatedSessionGivesWhatWasReadAndAWarning) {
  const std::string bytes = ReadBytes(WriteClassroomSession("whole.cms"));
  const std::string cut = Path("cut.cms");
  WriteBytes(cut, bytes.substr(0, bytes.size() / 2));
  const LogData part = ReadLog(cut);
  EXPECT_GT(part.scans.size(), 5u);
  EXPECT_LT(part.scans.size(), 21u);
  EXPECT_FALSE(part.ground_truth.empty());
  ASSERT_EQ(part.warnings.size(), 1u);
  EXPECT_EQ(part.warnings[0].find(cut + ": byte "), 0u) << part.warnings[0];
  EXPECT_NE(part.warnings[0].find("truncated"), std::string::npos) << part.warnings[0];
  ReadOptions strict;
  strict.strict = true;
  EXPECT_THROW(ReadLog(cut, strict), LogReadError);
}

TEST_F(SessionLog, CorruptChunkIsALogReadErrorInStrictMode) {
  std::string bytes = ReadBytes(WriteClassroomSession("good.cms"));
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5A);
  const std::string bad = Path("bad.cms");
  WriteBytes(bad, bytes);
  ReadOptions strict;
  strict.strict = true;
  try {
    ReadLog(bad, strict);
    FAIL() << "a corrupt session must not read cleanly in strict mode";
  } catch (const LogReadError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad + ": byte "), std::string::npos) << e.what();
  }
  const LogData lenient = ReadLog(bad);  // what came before the damage, and a warning
  EXPECT_GT(lenient.scans.size(), 0u);
  ASSERT_EQ(lenient.warnings.size(), 1u);
  EXPECT_NE(lenient.warnings[0].find("corrupt"), std::string::npos) << lenient.warnings[0];
}

TEST_F(SessionLog, UnreadableOrScanlessSessionIsALogReadError) {
  const std::string future = Path("v9.cms");
  WriteBytes(future, std::string(kSessionFile.magic, 8) + std::string("\x09\0\0\0\0\0\0\0", 8));
  try {
    ReadLog(future);
    FAIL();
  } catch (const LogReadError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported session format version 9"), std::string::npos) << e.what();
  }
  const std::string odometry_only = Path("odom.cms");
  {
    SessionWriter w(odometry_only, R"({"format": "classmate-session", "version": 1, "source": "robot"})");
    w.WriteOdometry(OdometryReading{});
    w.Finish();
  }
  try {
    ReadLog(odometry_only);
    FAIL();
  } catch (const LogReadError& e) {
    EXPECT_NE(std::string(e.what()).find("no laser scans"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace classmate::io
