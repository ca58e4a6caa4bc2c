// `classmate experiment` as a user runs it, with the tests' navigator
// (cli::RunExperimentWith): arguments, errors that lose nothing, the JSON.

#include "cli/experiment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "tests/experiment/experiment_test_util.h"
#include "tests/read_bytes.h"

namespace classmate::experiment {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

CliRun Experiment(std::vector<std::string> args) {
  args.insert(args.begin(), "experiment");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  CliRun r;
  r.exit_code = cli::RunExperimentWith(static_cast<int>(argv.size()), argv.data(), testing::TinyNavigators());
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

class ExperimentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("classmate_experiment_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    Write("room.yaml", testing::SmallRoomYaml());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  std::filesystem::path dir_;
};

TEST_F(ExperimentCli, MissingOrBadArgumentsAreUsageErrors) {
  EXPECT_EQ(Experiment({}).exit_code, 2);
  EXPECT_EQ(Experiment({"swim"}).exit_code, 2);
  const std::string w = Path("room.yaml"), out = Path("out.json");
  EXPECT_EQ(Experiment({"navigation", "--world", w, "--trials", "2", "--seed", "1"}).exit_code, 2);  // no --json
  const CliRun zero = Experiment({"navigation", "--world", w, "--trials", "0", "--seed", "1", "--json", out});
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_NE(zero.err.find("bad argument '--trials'"), std::string::npos) << zero.err;
  EXPECT_EQ(Experiment({"navigation", "--world", w, "--trials", "2.5", "--seed", "1", "--json", out}).exit_code, 2);
  EXPECT_EQ(Experiment({"navigation", "--world", w, "--trials", "2", "--seed", "-1", "--json", out}).exit_code, 2);
  EXPECT_EQ(Experiment({"navigation", "--world", w, "--trials", "2", "--seed", "1", "--json", out, "--safety", "maybe"}).exit_code, 2);
  const CliRun both = Experiment({"navigation", "--world", w, "--trials", "2", "--seed", "1", "--json", out, "--static", "--children", "2"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
  EXPECT_EQ(Experiment({"barn", "--world", w}).exit_code, 2);  // no --json
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(Experiment({"navigation", "--help"}).exit_code, 0);
}

TEST_F(ExperimentCli, ABadWorldFileNamesItsLineAndTheOldOutputStays) {
  const std::string bad = Write("bad.yaml", "version: 1\nname: bad\nfloor: [[0, 0], [4, 0], [4, 4]]\nheigth: 3\n"
                                            "robot: {start: [1, 1, 0]}\n");
  const std::string out = Write("out.json", "the previous results\n");
  const CliRun r = Experiment({"navigation", "--world", bad, "--trials", "2", "--seed", "1", "--json", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.yaml:4: heigth"), std::string::npos) << r.err;
  EXPECT_EQ(classmate::testing::ReadBytes(out), "the previous results\n");
}

TEST_F(ExperimentCli, ABadZonesFileIsAnErrorAndNothingIsWritten) {
  const std::string zones = Write("room.zones.yaml", "version: 1\nframe: map\nno_go:\n  - {name: sliver, polygon: [[1, 1], [2, 1]]}\n");
  const std::string out = Path("out.json");
  const CliRun r = Experiment({"navigation", "--world", Path("room.yaml"), "--trials", "2", "--seed", "1", "--zones", zones,
                            "--json", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("room.zones.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sliver"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(ExperimentCli, AnOutputThatCannotBeWrittenFailsBeforeTheRun) {
  const CliRun r = Experiment({"navigation", "--world", Path("room.yaml"), "--trials", "200", "--seed", "1", "--json",
                            Path("no/such/folder/out.json")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // nothing ran
}

TEST_F(ExperimentCli, ARunWritesTheJsonDownstreamToolsRead) {
  const std::string out = Path("out.json");
  const CliRun r = Experiment({"navigation", "--world", Path("room.yaml"), "--trials", "2", "--seed", "4", "--json", out,
                            "--zones", "RANDOM"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("trial 2/2:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("small room: success "), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(classmate::testing::ReadBytes(out));
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["zones"], "RANDOM");
  EXPECT_TRUE(j["success_rate"].is_number());
  ASSERT_EQ(j["trials"].size(), 2u);
  for (const auto& t : j["trials"]) {
    for (const char* n : {"outcome", "child_collisions", "furniture_collisions", "zone_entries", "path_ratio", "time_s",
                          "min_child_clearance_m"}) {
      EXPECT_TRUE(t.contains(n)) << n;
    }
    EXPECT_GE(t["no_go_zones"].get<int>(), 1);
  }
}

TEST_F(ExperimentCli, ABarnRunWritesItsFourFields) {
  std::string course = "{\"cylinders\": [[-4.0, 1.0, 0.075], [-0.5, 1.0, 0.075]], \"start\": [-2, 1, 1.57], "
                       "\"goal\": [-2, 3], \"reference_path_length_m\": 2.0}";
  const std::string out = Path("barn.json");
  const CliRun r = Experiment({"barn", "--world", Write("course.json", course), "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(classmate::testing::ReadBytes(out));
  EXPECT_TRUE(j["success"].is_boolean());
  EXPECT_TRUE(j["collision"].is_boolean());
  EXPECT_TRUE(j["time_s"].is_number());
  EXPECT_TRUE(j["metric"].is_number());
  EXPECT_EQ(j["success"], true) << j.dump();
  const CliRun bad = Experiment({"barn", "--world", Write("bad.json", "{\"cylinders\": 3}"), "--json", out});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("cylinders: expected a list"), std::string::npos) << bad.err;
  EXPECT_EQ(nlohmann::json::parse(classmate::testing::ReadBytes(out))["success"], true);  // the old file stays
}

}  // namespace
}  // namespace classmate::experiment
