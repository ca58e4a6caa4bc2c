// Runs `classmate slam` and `classmate slam-config` as a user would.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "engine/io/ply_file.h"
#include "tests/run_classmate.h"

namespace {

namespace fs = std::filesystem;
using classmate::testing::RunClassmate;

std::string Temp(const std::string& name) {
  return (fs::temp_directory_path() /
          ("classmate_slam_cli_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// A CARMEN log of three 5-beam scans: enough for `classmate slam` to start.
std::string TinyLog() {
  const std::string path = Temp("tiny.clf");
  std::ofstream out(path);
  for (int i = 0; i < 3; ++i) {
    const double t = 100.0 + 0.2 * i;
    out << "ODOM 0 0 0 0 0 0 " << t << " host " << t << "\n"
        << "FLASER 5 2.0 2.1 2.2 2.1 2.0 0 0 0 0 0 0 " << t << " host " << t << "\n";
  }
  return path;
}

TEST(SlamCommand, BadConfigExitsOneNamingFileLineAndField) {
  const std::string log = TinyLog(), config = Temp("bad.yaml"), trajectory = Temp("trajectory.txt");
  std::ofstream(config) << "min_range: 0.1\ngrid_levels: 40\n";
  const auto r =
      RunClassmate("slam --input " + log + " --trajectory " + trajectory + " --config " + config);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find(config + ":2: grid_levels: 40 is outside the allowed range [1, 8]"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(trajectory));

  std::ofstream(config) << "gird_levels: 3\n";
  const auto typo =
      RunClassmate("slam --input " + log + " --trajectory " + trajectory + " --config " + config);
  EXPECT_EQ(typo.exit_code, 1) << typo.err;
  EXPECT_NE(typo.err.find("did you mean 'grid_levels'?"), std::string::npos) << typo.err;
  std::remove(log.c_str());
  std::remove(config.c_str());
}

TEST(SlamConfigCommand, PrintsADefaultConfigurationThatItAcceptsBack) {
  const auto defaults = RunClassmate("slam-config");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_NE(defaults.out.find("grid_levels: 2 "), std::string::npos) << defaults.out;
  EXPECT_NE(defaults.out.find("# [1, 8] multi-resolution grids"), std::string::npos)
      << defaults.out;
  const std::string file = Temp("defaults.yaml");
  std::ofstream(file) << defaults.out;
  const auto again = RunClassmate("slam-config " + file);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, defaults.out);
  std::remove(file.c_str());
}

TEST(SlamConfigCommand, BadFileExitsOne) {
  const std::string file = Temp("bad.yaml");
  std::ofstream(file) << "resolution: 0\n";
  const auto r = RunClassmate("slam-config " + file);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(file + ":1: resolution: 0 is outside the allowed range [0.01, 1]"),
            std::string::npos)
      << r.err;
  std::remove(file.c_str());
}

}  // namespace

namespace {

// eval ate's RMSE, as is and after alignment.
std::pair<double, double> Ate(const std::string& trajectory, const std::string& session) {
  const auto r = RunClassmate("eval ate --trajectory " + trajectory + " --session " + session);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.LastLine());
  return {j.at("trans_m").at("rmse").get<double>(), j.at("aligned_trans_m").at("rmse").get<double>()};
}

}  // namespace

// Issue 13's laser-degenerate corridor (resources/worlds/corridor.yaml), as
// docs/benchmarks.md measures it: both end walls beyond the laser's 12 m.
// Before the degeneracy check the matcher held the robot near where it
// entered (ATE 8.7 m). Along the corridor the wheels and the camera's links
// decide; the degenerate scans' own loop closures, which moved it along the
// corridor (6 cm ATE here), are not searched.
TEST(SlamCommand, TheBareCorridorIsMeasuredAlongItByOdometryAndTheCamerasLinks) {
  const std::string session = Temp("corridor.cms"), trajectory = Temp("corridor.txt");
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/corridor.yaml";
  const auto sim = RunClassmate("sim --world " + world + " --duration 120 --seed 2 --route west,east" +
                                " --wheel-errors 0.01,-0.01,0.02 --out " + session);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;

  const auto laser = RunClassmate("slam --input " + session + " --camera off --trajectory " + trajectory);
  ASSERT_EQ(laser.exit_code, 0) << laser.err;
  const nlohmann::json l = nlohmann::json::parse(laser.LastLine());
  EXPECT_GT(l.at("degenerate_matches").get<int>(), l.at("scans").get<int>() / 2);
  EXPECT_GT(l.at("degenerate_nodes_unsearched").get<int>(), l.at("nodes").get<int>() / 2);
  EXPECT_FALSE(l.contains("camera_links"));
  const auto [laser_ate, laser_aligned] = Ate(trajectory, session);
  EXPECT_LT(laser_ate, 0.045);
  EXPECT_LT(laser_aligned, 0.02);
  // With the degenerate scans' loop closures the trajectory slides along the corridor.
  const std::string with_loops = Temp("loops.yaml");
  std::ofstream(with_loops) << "loop_from_degenerate_scans: true\n";
  const auto looped = RunClassmate("slam --input " + session + " --camera off --config " + with_loops +
                                   " --trajectory " + trajectory);
  ASSERT_EQ(looped.exit_code, 0) << looped.err;
  const nlohmann::json lj = nlohmann::json::parse(looped.LastLine());
  EXPECT_EQ(lj.at("degenerate_nodes_unsearched").get<int>(), 0);
  EXPECT_GT(lj.at("loop_closures").get<int>(), 50);
  EXPECT_GT(Ate(trajectory, session).first, 1.5 * laser_ate);
  std::remove(with_loops.c_str());

  const auto camera = RunClassmate("slam --input " + session + " --trajectory " + trajectory);
  ASSERT_EQ(camera.exit_code, 0) << camera.err;
  const nlohmann::json c = nlohmann::json::parse(camera.LastLine());
  EXPECT_GT(c.at("camera_links").get<int>(), 100) << "on by default for a session with the camera";
  EXPECT_LE(c.at("camera_links").get<int>() + c.at("camera_failures").get<int>(),
            c.at("camera_keyframes").get<int>());
  EXPECT_GT(c.at("camera_links_in_graph").get<int>(), c.at("camera_links").get<int>() * 9 / 10);
  // The links' bias (-0.3 %, docs/benchmarks.md) is above the simulated
  // wheels' here: they hold the corridor about as well, not better.
  const auto [camera_ate, camera_aligned] = Ate(trajectory, session);
  EXPECT_LT(camera_ate, 0.05);
  EXPECT_LT(camera_aligned, 0.025);

  EXPECT_EQ(RunClassmate("slam --input " + session + " --camera maybe --trajectory " + trajectory).exit_code, 2);

  // The console's engine: the links registered on local SLAM's motion as the
  // frames come, joined to its pose graph (every frame: not paced).
  const auto online_laser = RunClassmate("slam --online --camera off --input " + session + " --trajectory " + trajectory);
  ASSERT_EQ(online_laser.exit_code, 0) << online_laser.err;
  EXPECT_FALSE(nlohmann::json::parse(online_laser.LastLine()).contains("camera_links"));
  const auto [online_laser_ate, online_laser_aligned] = Ate(trajectory, session);
  EXPECT_LT(online_laser_ate, 0.045);
  EXPECT_LT(online_laser_aligned, 0.02);
  const auto online = RunClassmate("slam --online --input " + session + " --trajectory " + trajectory);
  ASSERT_EQ(online.exit_code, 0) << online.err;
  const nlohmann::json o = nlohmann::json::parse(online.LastLine());
  EXPECT_EQ(o.at("camera_frames").get<int>(), 1801);
  EXPECT_EQ(o.at("camera_frames_dropped").get<int>(), 0);
  EXPECT_GT(o.at("camera_links_in_graph").get<int>(), 100);
  EXPECT_LE(o.at("camera_links_in_graph").get<int>(), o.at("camera_links").get<int>());
  const auto [online_ate, online_aligned] = Ate(trajectory, session);
  EXPECT_LT(online_ate, 0.05);
  EXPECT_LT(online_aligned, 0.025);
  std::remove(session.c_str());
  std::remove(trajectory.c_str());
}

// The console's live 3D map, built headless beside the online engine from a
// session's frames: every frame taken when the replay runs as fast as it
// can, the cloud where the room is, the memory log with its columns.
TEST(SlamCommand, OnlineBuildsTheConsoles3DMapFromTheSessionsFrames) {
  const std::string session = Temp("cloud.cms"), trajectory = Temp("cloud.txt");
  const std::string ply = Temp("room.ply"), memory = Temp("memory.txt");
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  const auto sim = RunClassmate("sim --world " + world + " --duration 20 --seed 4 --out " + session);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // The world's start pose: the map frame is the world's.
  const std::string online = "slam --online --initial-pose 1,1,0 --input " + session + " --trajectory " + trajectory;
  const auto r = RunClassmate(online + " --cloud " + ply + " --memory-log " + memory);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.LastLine());
  EXPECT_EQ(j.at("cloud_frames").get<int>(), 301) << "20 s at 15 Hz";
  EXPECT_EQ(j.at("cloud_frames_dropped").get<int>(), 0) << "nothing is lost when not paced";
  EXPECT_LE(j.at("cloud_frames_unplaced").get<int>(), 2) << "only before the first snapshot";
  EXPECT_GT(j.at("cloud_keyframes").get<int>(), 10);
  const std::vector<classmate::ColouredPoint> points = classmate::io::ReadPly(ply);
  EXPECT_EQ(points.size(), j.at("cloud_points").get<std::size_t>());
  ASSERT_GT(points.size(), 50000u);
  std::size_t inside = 0;  // the 9 m x 7 m room, walls 2.6 m high, give or take the depth noise
  for (const auto& p : points) {
    inside += p.xyz.x() > -0.3f && p.xyz.x() < 9.3f && p.xyz.y() > -0.3f && p.xyz.y() < 7.3f &&
              p.xyz.z() > -0.3f && p.xyz.z() < 3.0f;
  }
  EXPECT_GT(inside, points.size() * 99 / 100);
  std::ifstream log(memory);
  std::string header;
  std::getline(log, header);
  EXPECT_NE(header.find("cloud_points keyframe_points cloud_keyframes landmark_keyframes frames_dropped"),
            std::string::npos)
      << header;

  // A session cut in half: the frames before the cut still build the map, with a warning.
  const std::string cut = Temp("cut.cms");
  fs::copy_file(session, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const auto half = RunClassmate("slam --online --initial-pose 1,1,0 --input " + cut + " --trajectory " + trajectory +
                                 " --cloud " + ply);
  ASSERT_EQ(half.exit_code, 0) << half.err;
  EXPECT_NE(half.err.find("the camera's frames end early"), std::string::npos) << half.err;
  const nlohmann::json h = nlohmann::json::parse(half.LastLine());
  EXPECT_GT(h.at("cloud_frames").get<int>(), 100);
  EXPECT_LT(h.at("cloud_frames").get<int>(), 301);
  EXPECT_GT(classmate::io::ReadPly(ply).size(), 10000u);
  std::remove(cut.c_str());

  // Without the camera there is nothing to build it from: a clear error, no file.
  std::remove(ply.c_str());
  ASSERT_EQ(RunClassmate("sim --world " + world + " --duration 5 --no-camera --out " + session).exit_code, 0);
  const auto blind = RunClassmate(online + " --cloud " + ply);
  EXPECT_EQ(blind.exit_code, 1);
  EXPECT_NE(blind.err.find("no camera"), std::string::npos) << blind.err;
  EXPECT_FALSE(fs::exists(ply));
  EXPECT_EQ(RunClassmate("slam --input " + session + " --trajectory " + trajectory + " --cloud " + ply).exit_code, 2)
      << "--cloud needs --online";
  for (const std::string& f : {session, trajectory, ply, memory}) std::remove(f.c_str());
}
