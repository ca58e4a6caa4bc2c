#include "engine/io/slam_map_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/io/test_files.h"
#include "tests/read_bytes.h"

namespace classmate::io {
namespace {

using testing::TempPath;

MapArchive SmallMap() {
  MapArchive m;
  m.resolution = 0.05;
  m.last_map_from_base = Rigid2(1.0, 2.0, 0.5);
  for (int id : {0, 1}) {
    ArchivedSubmap s;
    s.id = id;
    s.map_from_submap = Rigid2(id * 3.0, 1.0, 0.1 * id);
    s.local_from_submap = Rigid2(id * 2.9, 0.9, 0.1 * id);
    s.num_insertions = 90 + id;
    s.limits = MapLimits(0.05, Eigen::Vector2d(-1.0 + id, -2.0), 40, 30);
    s.cells.assign(s.limits.num_cells(), 0.0f);
    for (std::size_t i = 0; i < s.cells.size(); i += 3) s.cells[i] = 0.1f + 0.8f * static_cast<float>(i % 7) / 6.0f;
    m.submaps.push_back(s);
  }
  for (int id = 0; id < 5; ++id) {
    ArchivedNode n;
    n.id = id;
    n.stamp = 100.0 + id;
    n.map_from_base = Rigid2(0.2 * id, 0.0, 0.01 * id);
    n.local_from_base = Rigid2(0.2 * id, 0.01, 0.01 * id);
    n.submaps = id < 3 ? std::vector<int>{0} : std::vector<int>{0, 1};
    n.signature.assign(48, 1.0f / 48);
    m.nodes.push_back(n);
  }
  m.constraints.push_back({{true, 0}, {false, 3}, Rigid2(0.6, 0.0, 0.03), 0.02, 0.005, 0.0, "local"});
  m.constraints.push_back({{false, 3}, {false, 4}, Rigid2(0.2, 0.0, 0.01), 0.1, 0.05, 3.0, "odometry"});
  // A node matched in a bare corridor: weak along (0.6, 0.8).
  m.constraints.push_back({{true, 1}, {false, 4}, Rigid2(0.3, 0.1, 0.0), 0.02, 0.005, 0.0, "local"});
  m.constraints.back().weak_axis = Eigen::Vector2d(0.6, 0.8);
  m.constraints.back().weak_sigma = 2.0;
  return m;
}

TEST(SlamMapFile, RoundTripKeepsTheGraphAndTheGrids) {
  const std::string path = TempPath("round_trip.cmap");
  const MapArchive m = SmallMap();
  WriteSlamMap(path, m);
  EXPECT_TRUE(LooksLikeSlamMap(path));
  const MapArchive back = ReadSlamMap(path);
  EXPECT_EQ(back.resolution, m.resolution);
  EXPECT_EQ(back.last_map_from_base.y, 2.0);
  ASSERT_EQ(back.submaps.size(), 2u);
  EXPECT_EQ(back.submaps[1].num_insertions, 91);
  EXPECT_EQ(back.submaps[1].limits.origin.x(), 0.0);
  EXPECT_EQ(back.submaps[1].map_from_submap.theta, 0.1);
  ASSERT_EQ(back.submaps[0].cells.size(), m.submaps[0].cells.size());
  for (std::size_t i = 0; i < m.submaps[0].cells.size(); ++i) {
    EXPECT_NEAR(back.submaps[0].cells[i], m.submaps[0].cells[i], 1e-4) << i;
    EXPECT_EQ(back.submaps[0].cells[i] == 0.0f, m.submaps[0].cells[i] == 0.0f) << "unknown stays unknown";
  }
  ASSERT_EQ(back.nodes.size(), 5u);
  EXPECT_EQ(back.nodes[4].submaps, (std::vector<int>{0, 1}));
  EXPECT_EQ(back.nodes[4].stamp, 104.0);
  EXPECT_EQ(back.nodes[2].signature.size(), 48u);
  ASSERT_EQ(back.constraints.size(), 3u);
  EXPECT_EQ(back.constraints[0].weak_axis.squaredNorm(), 0.0);
  EXPECT_EQ(back.constraints[2].weak_axis, Eigen::Vector2d(0.6, 0.8));
  EXPECT_EQ(back.constraints[2].weak_sigma, 2.0);
  EXPECT_TRUE(back.constraints[0].from.submap);
  EXPECT_EQ(back.constraints[0].to.id, 3);
  EXPECT_EQ(back.constraints[1].kind, "odometry");
  EXPECT_EQ(back.constraints[1].huber_scale, 3.0);
}

TEST(SlamMapFile, AWeakAxisThatCouldNotBeReadBackIsNotWritten) {
  const std::string path = TempPath("bad_axis.cmap");
  std::filesystem::remove(path);
  MapArchive m = SmallMap();
  m.constraints.back().weak_axis = Eigen::Vector2d(3.0, 4.0);  // not a unit vector
  try {
    WriteSlamMap(path, m);
    FAIL() << "a map the reader would refuse was written";
  } catch (const MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("weak axis"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(SlamMapFile, AFileCutAnywhereIsAClearErrorNotACrash) {
  const std::string path = TempPath("whole.cmap");
  WriteSlamMap(path, SmallMap());
  const std::string bytes = classmate::testing::ReadBytes(path);
  const std::string cut = TempPath("cut.cmap");
  for (std::size_t n = 0; n < bytes.size(); n += std::max<std::size_t>(1, bytes.size() / 97)) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(n));
    try {
      ReadSlamMap(cut);
      ADD_FAILURE() << "a file cut at byte " << n << " of " << bytes.size() << " was read";
    } catch (const MapFileError& e) {
      EXPECT_NE(std::string(e.what()).find("cut.cmap"), std::string::npos) << e.what();
    }
  }
}

TEST(SlamMapFile, ACorruptChunkIsFound) {
  const std::string path = TempPath("corrupt.cmap");
  WriteSlamMap(path, SmallMap());
  std::string bytes = classmate::testing::ReadBytes(path);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x5a);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  EXPECT_THROW(ReadSlamMap(path), MapFileError);
}

TEST(SlamMapFile, AForeignFileIsRefusedNamingWhatItIsNot) {
  const std::string path = TempPath("foreign.cmap");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << "P5\n# not a map file\n2 2\n255\n....";
  EXPECT_FALSE(LooksLikeSlamMap(path));
  try {
    ReadSlamMap(path);
    FAIL() << "a PGM was read as a map";
  } catch (const MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a Classmate SLAM map"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadSlamMap(TempPath("no_such_file.cmap")), MapFileError);
}

TEST(SlamMapFile, AFailedWriteLeavesNoFileBehind) {
  // The final rename fails (a folder holds the name): the map was written
  // to a temporary file, which is removed; nothing half-written remains.
  const std::string dir = TempPath("map_write_fails");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/taken.cmap");
  EXPECT_THROW(WriteSlamMap(dir + "/taken.cmap", SmallMap()), MapFileError);
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/taken.cmap"));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "taken.cmap") << "left behind: " << entry.path();
  }
  // A folder that does not exist: an error naming the file, nothing created.
  try {
    WriteSlamMap(dir + "/no/such/folder/map.cmap", SmallMap());
    FAIL() << "wrote into a missing folder";
  } catch (const MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("map.cmap"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace classmate::io
