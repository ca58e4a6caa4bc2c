// Maps saved and loaded: the native file resumes mapping where it stopped,
// both files can be localized on, and bad files leave the caller's map be.

#include "engine/slam/map_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "engine/io/log_replay.h"
#include "engine/io/map_reader.h"
#include "engine/io/slam_map_file.h"
#include "engine/slam/map_localizer.h"
#include "engine/slam/online_slam.h"
#include "tests/read_bytes.h"
#include "tests/slam/test_data.h"

namespace classmate::slam {
namespace {

std::string TempPath(const std::string& name) { return std::string(CLASSMATE_BINARY_DIR) + "/" + name; }

// Streams mit-csail between `from` and `to` seconds after its start.
template <typename Engine>
void Feed(Engine* engine, double from, double to) {
  const io::LogData& log = testing::MitCsail();
  const double t0 = log.scans.front().stamp;
  io::ReplayInStampOrder(
      log,
      [&](const OdometryReading& o) {
        if (o.stamp >= t0 + from - 0.5 && o.stamp <= t0 + to + 0.5) engine->AddOdometry(o);
        return o.stamp <= t0 + to + 0.5;
      },
      [&](const LaserScan& s) {
        if (s.stamp >= t0 + from && s.stamp <= t0 + to) engine->AddScan(s, Rigid2());
        return s.stamp <= t0 + to;
      });
}

std::map<double, Rigid2> Poses(const std::vector<TrajectoryPose>& t) {
  std::map<double, Rigid2> m;
  for (const TrajectoryPose& p : t) m[p.stamp] = p.map_from_base;
  return m;
}

// The first 100 s in one run: the reference for everything below.
const std::map<double, Rigid2>& OneRun() {
  static const std::map<double, Rigid2> poses = [] {
    OnlineSlam slam(SlamConfig{}, nullptr);
    Feed(&slam, 0.0, 100.0);
    slam.FinishTrajectory();
    return Poses(slam.Trajectory());
  }();
  return poses;
}

// The first 50 s, saved.
const SavedMapFiles& FirstHalfSaved() {
  static const SavedMapFiles files = [] {
    OnlineSlam slam(SlamConfig{}, nullptr);
    Feed(&slam, 0.0, 50.0);
    return SaveMapFiles(slam.ExportMap(), TempPath("mit_first_half"));
  }();
  return files;
}

TEST(MapFiles, SavesBothFormatsAndReadsThemBack) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const SavedMapFiles& files = FirstHalfSaved();
  EXPECT_EQ(files.native, TempPath("mit_first_half.cmap"));
  const LoadedMap native = LoadMapFile(files.native);
  ASSERT_TRUE(native.archive);
  EXPECT_GE(native.archive->submaps.size(), 2u);
  EXPECT_GT(native.archive->nodes.size(), 100u);
  EXPECT_GT(native.archive->constraints.size(), native.archive->nodes.size());
  const LoadedMap ros = LoadMapFile(files.ros_yaml);
  EXPECT_FALSE(ros.archive) << "a map_server map has no graph";
  ASSERT_TRUE(ros.grid);
  // The same map either way: the PGM is the trinary image of the composed grid.
  EXPECT_EQ(ros.grid->limits.width, native.grid->limits.width);
  EXPECT_EQ(ros.grid->limits.height, native.grid->limits.height);
  int agree = 0, occupied = 0;
  for (std::size_t i = 0; i < native.grid->cells.size(); ++i) {
    if (native.grid->cells[i] < 65) continue;
    ++occupied;
    agree += ros.grid->cells[i] >= 65 ? 1 : 0;
  }
  EXPECT_GT(occupied, 500);
  EXPECT_EQ(agree, occupied);
}

TEST(MapFiles, ContinueMappingEndsWhereOneRunEnds) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const LoadedMap saved = LoadMapFile(FirstHalfSaved().native);
  OnlineSlamOptions options;
  options.resume = saved.archive;
  options.map_from_base_at_start = saved.archive->last_map_from_base;
  OnlineSlam slam(SlamConfig{}, nullptr, options);
  EXPECT_EQ(slam.mode(), SlamMode::kContinueMapping);
  Feed(&slam, 50.0, 100.0);
  slam.FinishTrajectory();
  const auto resumed = slam.Trajectory();
  ASSERT_GT(resumed.size(), 100u);
  const std::map<double, Rigid2>& one = OneRun();
  double worst = 0.0;
  int compared = 0;
  for (const TrajectoryPose& p : resumed) {
    const auto it = one.find(p.stamp);
    if (it == one.end()) continue;
    worst = std::max(worst, (it->second.translation() - p.map_from_base.translation()).norm());
    ++compared;
  }
  std::printf("resumed vs one run: worst %.3f m over %d scans\n", worst, compared);
  EXPECT_GT(compared, 100);
  EXPECT_LT(worst, 0.15) << "the second half continues the first half's map";
  const auto s = slam.LatestSnapshot();
  EXPECT_EQ(s->mode, SlamMode::kContinueMapping);
  EXPECT_GT(s->global->nodes.size(), saved.archive->nodes.size()) << "the saved nodes are in the graph";
}

TEST(MapFiles, ContinueMappingFromAWrongPoseFindsTheMapGlobally) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const LoadedMap saved = LoadMapFile(FirstHalfSaved().native);
  OnlineSlamOptions options;
  options.resume = saved.archive;
  // Told it stands 3 m and 40 degrees from where it is.
  options.map_from_base_at_start = saved.archive->last_map_from_base * Rigid2(3.0, -1.0, 0.7);
  OnlineSlam slam(SlamConfig{}, nullptr, options);
  Feed(&slam, 50.0, 110.0);
  slam.FinishTrajectory();
  const std::map<double, Rigid2>& one = OneRun();
  const auto resumed = slam.Trajectory();
  const TrajectoryPose& last = resumed[resumed.size() * 3 / 4];  // within OneRun's 100 s
  const auto it = one.find(last.stamp);
  ASSERT_NE(it, one.end());
  EXPECT_LT((it->second.translation() - last.map_from_base.translation()).norm(), 0.3);
  EXPECT_GE(slam.LatestSnapshot()->stats.global_closures, 2);
}

TEST(MapFiles, LocalizesOnTheSavedMapInEitherFormat) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  for (const std::string& path : {FirstHalfSaved().native, FirstHalfSaved().ros_yaml}) {
    const LoadedMap map = LoadMapFile(path);
    const std::map<double, Rigid2>& one = OneRun();
    const double t0 = testing::MitCsail().scans.front().stamp;
    LocalizerOptions options;
    options.initial_map_from_base = one.lower_bound(t0 + 20.0)->second;
    MapLocalizer localizer(SlamConfig{}, map.grid, nullptr, options);
    Feed(&localizer, 20.0, 45.0);
    localizer.Flush();
    const auto s = localizer.LatestSnapshot();
    EXPECT_EQ(s->tracking, TrackingState::kTracking) << path;
    const auto it = one.find(s->stamp);
    ASSERT_NE(it, one.end());
    EXPECT_LT((it->second.translation() - s->map_from_base.translation()).norm(), 0.1) << path;
  }
}

TEST(MapFiles, ATruncatedOrForeignFileIsAnErrorNamingIt) {
  CLASSMATE_REQUIRE_SHARED_DATA("slam2d/mit-csail.clf.gz");
  const std::string bytes = classmate::testing::ReadBytes(FirstHalfSaved().native);
  const std::string cut = TempPath("cut_map.cmap");
  std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  try {
    LoadMapFile(cut);
    FAIL() << "half a map was loaded";
  } catch (const io::MapFileError& e) {
    EXPECT_NE(std::string(e.what()).find("cut_map.cmap"), std::string::npos) << e.what();
  }
  const std::string foreign = TempPath("foreign_map.yaml");
  std::ofstream(foreign, std::ios::trunc) << "this: is not\na: map\n";
  EXPECT_THROW(LoadMapFile(foreign), io::MapFormatError);
}

TEST(MapFiles, AFileNamedLikeANativeMapThatIsNotOneSaysSo) {
  const std::string foreign = TempPath("an_image.cmap");
  std::ofstream(foreign, std::ios::binary | std::ios::trunc) << "\x89PNG\r\n\x1a\n and then pixels";
  try {
    LoadMapFile(foreign);
    FAIL() << "an image was loaded as a map";
  } catch (const io::MapFileError& e) {
    EXPECT_EQ(std::string(e.what()), foreign + ": not a Classmate map (it does not begin with the .cmap header)");
  }
  // A file that is not there is said to be missing, whatever its name.
  try {
    LoadMapFile(TempPath("not_there.cmap"));
    FAIL() << "a missing file was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace classmate::slam
