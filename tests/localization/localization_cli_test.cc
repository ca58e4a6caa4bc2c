// `classmate experiment localization` as a user runs it: its JSON keeps the
// names the issue fixed, and bad arguments are refused before anything runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/read_bytes.h"
#include "tests/run_classmate.h"

namespace classmate {
namespace {

using testing::RunClassmate;

std::string World(const std::string& name) {
  return std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/" + name;
}

TEST(LocalizationExperiment, OneShortRunWritesTheTableOfEveryModel) {
  const std::string out =
      (std::filesystem::temp_directory_path() / "classmate_loc_experiment.json").string();
  const auto r = RunClassmate("experiment localization --world " + World("classroom.yaml") +
                              " --runs 1 --seed 3 --duration 8 --json " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadBytes(out));
  for (const char* model : {"fused", "laser", "visual", "amcl"}) {
    ASSERT_TRUE(j.contains(model)) << model;
    for (const char* h : {"1", "2", "3", "4"})
      EXPECT_TRUE(j[model]["rmse_pct"][h].is_number()) << model << h;
    EXPECT_GT(j[model]["median_error_m"].get<double>(), 0.0);
    EXPECT_GE(j[model]["p95_error_m"].get<double>(), j[model]["median_error_m"].get<double>());
    EXPECT_TRUE(j[model]["median_heading_deg"].is_number());
  }
  // Tracking from the true start in a mapped room stays within centimetres.
  EXPECT_LT(j["fused"]["median_error_m"].get<double>(), 0.05);
  EXPECT_LT(j["laser"]["median_error_m"].get<double>(), 0.05);
  EXPECT_TRUE(j["global_converged_2s"].is_number());
  EXPECT_TRUE(j["kidnap_recovered"].is_number());
  EXPECT_EQ(j["runs"].get<int>(), 1);
  EXPECT_GT(j["landmarks"].get<int>(), 100);
}

TEST(LocalizationExperiment, RefusesBadArguments) {
  EXPECT_EQ(RunClassmate("experiment localization --world " + World("classroom.yaml") +
                         " --runs 0 --seed 1 --json /tmp/x.json")
                .exit_code,
            2);
  EXPECT_EQ(RunClassmate("experiment localization --world " + World("classroom.yaml") +
                         " --runs 1 --seed 1 --models fused,sonar --json /tmp/x.json")
                .exit_code,
            2);
  EXPECT_EQ(RunClassmate("experiment localization --runs 1 --seed 1 --json /tmp/x.json").exit_code,
            2);
  const auto r = RunClassmate("experiment localization --world " + World("classroom.yaml") +
                              " --runs 1 --seed 1 --json /nonexistent/folder/x.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot write"), std::string::npos);
  const auto missing = RunClassmate(
      "experiment localization --world /nonexistent.yaml --runs 1 --seed 1 --json /tmp/x.json");
  EXPECT_EQ(missing.exit_code, 1);
}

}  // namespace
}  // namespace classmate
