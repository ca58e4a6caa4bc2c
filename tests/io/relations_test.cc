#include "engine/io/relations.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "engine/io/map_writer.h"
#include "engine/io/trajectory_io.h"

#include "tests/io/test_files.h"

namespace classmate::io {
namespace {

using testing::ReadBytes;
using testing::TempPath;

std::vector<StampedPose> Square() {
  std::vector<StampedPose> t;
  for (int i = 0; i < 8; ++i) t.push_back({100.0 + i * 0.5, Rigid2(i * 0.5, 0.1 * i, 0.2 * i)});
  return t;
}

TEST(Relations, PerfectTrajectoryHasZeroErrorAndRigidMotionDoesNotMatter) {
  const auto truth = Square();
  std::vector<Relation> relations;
  for (std::size_t i = 0; i + 2 < truth.size(); ++i) {
    relations.push_back({truth[i].stamp, truth[i + 2].stamp, Between(truth[i].pose, truth[i + 2].pose)});
  }
  std::vector<StampedPose> moved = truth;
  const Rigid2 offset(3.0, -2.0, 1.0);
  for (auto& p : moved) p.pose = offset * p.pose;
  const RelationError e = EvaluateRelations(moved, relations);
  EXPECT_EQ(e.matched, static_cast<int>(relations.size()));
  EXPECT_NEAR(e.trans_mean_m, 0.0, 1e-9);
  EXPECT_NEAR(e.rot_mean_deg, 0.0, 1e-9);
}

TEST(Relations, MeasuresKnownErrorsAndSkipsUnknownStamps) {
  const auto truth = Square();
  std::vector<Relation> relations = {
      {truth[0].stamp, truth[1].stamp, Between(truth[0].pose, truth[1].pose)},
      {truth[2].stamp, truth[3].stamp, Between(truth[2].pose, truth[3].pose)},
      {999.0, truth[3].stamp, Rigid2()}};  // no pose at 999: not matched
  relations[0].motion.x += 0.1;             // 0.1 m error
  relations[1].motion.theta += 2.0 * M_PI / 180.0;  // 2 degrees
  const RelationError e = EvaluateRelations(truth, relations);
  EXPECT_EQ(e.matched, 2);
  EXPECT_EQ(e.relations, 3);
  EXPECT_NEAR(e.trans_mean_m, 0.05, 1e-9);
  EXPECT_NEAR(e.trans_std_m, 0.05, 1e-9);
  EXPECT_NEAR(e.rot_mean_deg, 1.0, 1e-9);
}

TEST(Relations, FitRecoversAKnownScaleAndFrameOffset) {
  // The estimate is the reference trajectory shrunk by 2 % and expressed in
  // a frame 3 cm ahead and 1 cm left of the reference's.
  std::vector<StampedPose> reference, estimate;
  const Rigid2 ahead(0.03, 0.01, 0.0);
  for (int i = 0; i < 40; ++i) {
    const Rigid2 p(0.3 * i + 0.1 * std::sin(i), 0.2 * std::cos(0.7 * i), 0.4 * i);
    reference.push_back({10.0 + i, p});
    const Rigid2 shrunk(0.98 * p.x, 0.98 * p.y, p.theta);
    estimate.push_back({10.0 + i, shrunk * ahead});
  }
  std::vector<Relation> relations;
  for (int i = 0; i + 3 < 40; ++i) {
    relations.push_back({reference[i].stamp, reference[i + 3].stamp, Between(reference[i].pose, reference[i + 3].pose)});
  }
  const RelationError e = EvaluateRelations(estimate, relations);
  EXPECT_NEAR(e.fit_scale, 0.98, 0.01);
  EXPECT_NEAR(e.fit_offset_x_m, 0.03, 0.005);
  EXPECT_NEAR(e.fit_offset_y_m, 0.01, 0.005);
  const RelationError perfect = EvaluateRelations(reference, relations);
  EXPECT_NEAR(perfect.fit_scale, 1.0, 1e-9);
  EXPECT_NEAR(perfect.fit_offset_x_m, 0.0, 1e-9);
}

TEST(Relations, StampsRoundedToTenMicrosecondsStillMatch) {
  const std::vector<StampedPose> t = {{1134864645.903214, Rigid2()}, {1134864646.324197, Rigid2(1, 0, 0)}};
  const RelationError e = EvaluateRelations(t, {{1134864645.90321, 1134864646.32420, Rigid2(1, 0, 0)}});
  EXPECT_EQ(e.matched, 1);
}

TEST(TrajectoryIo, WritesMicrosecondStampsAndReadsBack) {
  const std::string path = TempPath("traj.txt");
  WriteTrajectory(path, {{976052857.337284, Rigid2(1.5, -2.25, 0.125)}});
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "976052857.337284 1.500000 -2.250000 0.125000");
  const auto back = ReadTrajectory(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].pose.y, -2.25);
  std::ofstream(TempPath("bad_traj.txt")) << "1.0 2.0\n";
  EXPECT_THROW(ReadTrajectory(TempPath("bad_traj.txt")), std::runtime_error);
}

// A write that fails half-way (here a file size limit, as a full disk would)
// leaves the file as it was and no temporary file beside it.
TEST(TrajectoryIo, AFailedAtomicWriteLeavesTheOldFileAndNoTemporary) {
  const std::string path = TempPath("atomic_fail.txt");
  WriteFileAtomically(path, "old contents\n");
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  void (*old_handler)(int) = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    WriteFileAtomically(path, std::string(64 * 1024, 'x'));
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(ReadBytes(path), "old contents\n");
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path())) {
    EXPECT_NE(entry.path().filename().string().rfind("atomic_fail.txt.tmp", 0), 0u) << entry.path() << " was left behind";
  }
}

TEST(MapWriter, WritesPgmAndMapServerYaml) {
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(-1.0, 2.0), 3, 2);
  map.cells = {0, 100, -1, 50, 10, 90};  // bottom row first
  const std::string yaml = TempPath("map.yaml");
  WriteRosMap(yaml, map);
  const std::string text = ReadBytes(yaml);
  EXPECT_NE(text.find("image: map.pgm"), std::string::npos);
  EXPECT_NE(text.find("resolution: 0.0500"), std::string::npos);
  EXPECT_NE(text.find("origin: [-1.0000, 2.0000, 0.0]"), std::string::npos);
  EXPECT_NE(text.find("negate: 0"), std::string::npos);
  EXPECT_NE(text.find("occupied_thresh: 0.650"), std::string::npos);
  EXPECT_NE(text.find("free_thresh: 0.196"), std::string::npos);
  const std::string pgm = ReadBytes(TempPath("map.pgm"));
  ASSERT_EQ(pgm.substr(0, 2), "P5");
  const std::string pixels = pgm.substr(pgm.size() - 6);
  // Top row of the image is the grid's last row: 50 (unknown band), 10 (free), 90 (occupied).
  EXPECT_EQ(static_cast<unsigned char>(pixels[0]), 205);
  EXPECT_EQ(static_cast<unsigned char>(pixels[1]), 254);
  EXPECT_EQ(static_cast<unsigned char>(pixels[2]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pixels[3]), 254);
  EXPECT_EQ(static_cast<unsigned char>(pixels[4]), 0);
  EXPECT_EQ(static_cast<unsigned char>(pixels[5]), 205);
}

}  // namespace
}  // namespace classmate::io
