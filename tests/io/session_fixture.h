#pragma once
// Session files for the io tests, written by running the simulator briefly.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/io/session_writer.h"
#include "engine/sim/route_driver.h"
#include "engine/sim/session_recording.h"
#include "tests/sim/sim_test_util.h"

namespace classmate::io::testing {

inline world::World Classroom() {
  return world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
}

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

/// Drives the robot with the route driver at 10 Hz for `seconds` and writes
/// the session with its commands, as `classmate sim` does.
inline void WriteDrivenSession(const std::string& path, const world::World& w, const sim::SimConfig& c,
                               double seconds) {
  sim::Simulator simulator(w, c);
  sim::RouteDriver driver(simulator.clearance(), c.base.footprint_radius, 0.45, sim::Random(c.seed).Fork(99));
  SessionWriter writer(path, sim::SessionMetaJson(w, c));
  sim::SessionSink sink(&writer);
  for (double t = 0.0; t < seconds - 1e-9; t += 0.1) {
    const sim::DriveCommand cmd = sim::Steer(&driver, &simulator);
    writer.WriteCommand({simulator.now(), cmd.linear, cmd.angular});
    simulator.AdvanceTo(t + 0.1, &sink);
  }
  writer.Finish();
}

/// Temporary files named after the test process, removed after each test.
class TempFiles : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& p : paths_) std::remove(p.c_str());
  }
  std::string Path(const std::string& name) {
    paths_.push_back((std::filesystem::temp_directory_path() /
                      ("classmate_io_test_" + std::to_string(::getpid()) + "_" + name))
                         .string());
    return paths_.back();
  }
  std::vector<std::string> paths_;
};

}  // namespace classmate::io::testing
