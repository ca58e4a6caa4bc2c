// The `classmate slam --config` file (cli/config_file.h).

#include "cli/config_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace classmate::cli {
namespace {

// A file in the build tree holding `text`, removed with the object.
class TempFile {
 public:
  explicit TempFile(const std::string& text)
      : path_(std::string(CLASSMATE_BINARY_DIR) + "/config_file_test_" +
              std::to_string(::getpid()) + "_" + std::to_string(count_++) + ".yaml") {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  static inline int count_ = 0;
  std::string path_;
};

// The error LoadSlamConfig throws on `text`, or a failure when it throws none.
ConfigFileError ErrorLoading(const TempFile& file) {
  slam::SlamConfig c;
  try {
    LoadSlamConfig(file.path(), &c);
  } catch (const ConfigFileError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigFileError";
  return ConfigFileError("", 0, "", "");
}

TEST(ConfigFile, ValuesOverrideTheDefaultsByFieldName) {
  const TempFile file("grid_levels: 3\nmax_range: 25.5\n");
  slam::SlamConfig c;
  LoadSlamConfig(file.path(), &c);
  EXPECT_EQ(c.grid_levels, 3);
  EXPECT_EQ(c.max_range, 25.5);
  EXPECT_EQ(c.resolution, slam::SlamConfig().resolution);
}

TEST(ConfigFile, UnknownKeySuggestsTheNearestName) {
  const TempFile file("grid_levels: 2\ngird_levels: 3\n");
  const ConfigFileError e = ErrorLoading(file);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "gird_levels");
  EXPECT_EQ(std::string(e.what()),
            file.path() + ":2: gird_levels: unknown SLAM parameter (did you mean 'grid_levels'?)");
}

TEST(ConfigFile, WrongTypeSaysExpectedANumberWithFileAndLine) {
  const TempFile file("max_range: 30\nresolution: fine\n");
  const std::string what = ErrorLoading(file).what();
  EXPECT_EQ(what.rfind(file.path() + ":2: resolution: expected a number", 0), 0u) << what;
  const TempFile list("resolution: [0.05]\n");
  EXPECT_EQ(std::string(ErrorLoading(list).what()),
            list.path() + ":1: resolution: expected a number");
}

TEST(ConfigFile, OutOfBoundsValueNamesLineFieldValueAndRange) {
  const TempFile file("# comment\ngrid_levels: 40\n");
  EXPECT_EQ(std::string(ErrorLoading(file).what()),
            file.path() + ":2: grid_levels: 40 is outside the allowed range [1, 8]");
}

TEST(ConfigFile, FractionForAnIntegerFieldIsRejected) {
  const TempFile file("scans_per_submap: 90.5\n");
  EXPECT_NE(
      std::string(ErrorLoading(file).what()).find("scans_per_submap: 90.5 is not a whole number"),
      std::string::npos);
}

TEST(ConfigFile, NanIsRejected) {
  const TempFile file("resolution: .nan\n");
  EXPECT_NE(std::string(ErrorLoading(file).what()).find("resolution: nan is not a finite number"),
            std::string::npos);
}

TEST(ConfigFile, RuleBetweenFieldsPointsAtTheLineOfTheNamedField) {
  const TempFile file("max_range: 30\nmin_range: 40\n");
  const ConfigFileError e = ErrorLoading(file);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "min_range");
}

TEST(ConfigFile, KeyGivenTwiceIsAnError) {
  const TempFile file("grid_levels: 2\ngrid_levels: 3\n");
  EXPECT_EQ(std::string(ErrorLoading(file).what()),
            file.path() + ":2: grid_levels: given twice (first on line 1)");
}

TEST(ConfigFile, ConfigIsUnchangedWhenTheFileIsBad) {
  const TempFile file("grid_levels: 3\nresolution: 0\n");
  slam::SlamConfig c;
  c.max_range = 20.0;
  EXPECT_THROW(LoadSlamConfig(file.path(), &c), ConfigFileError);
  EXPECT_EQ(c.grid_levels, slam::SlamConfig().grid_levels);
  EXPECT_EQ(c.max_range, 20.0);
}

TEST(ConfigFile, EmptyFileKeepsTheDefaults) {
  const TempFile file("# nothing changed\n");
  slam::SlamConfig c;
  EXPECT_NO_THROW(LoadSlamConfig(file.path(), &c));
  EXPECT_EQ(c.grid_levels, slam::SlamConfig().grid_levels);
}

TEST(ConfigFile, MissingFileAndBadYamlAreErrors) {
  slam::SlamConfig c;
  EXPECT_THROW(LoadSlamConfig("/nonexistent/slam.yaml", &c), ConfigFileError);
  const TempFile syntax("grid_levels: [2\n");
  EXPECT_NE(std::string(ErrorLoading(syntax).what()).find("YAML syntax error"), std::string::npos);
  const TempFile list("- grid_levels\n");
  EXPECT_EQ(std::string(ErrorLoading(list).what()),
            list.path() + ":1: expected a mapping of SLAM parameters");
}

// The printed configuration lists every field with its documentation and is
// itself a configuration file that reads back to the same values.
TEST(ConfigFile, PrintedConfigurationReadsBackToTheSameValues) {
  slam::SlamConfig printed;
  printed.grid_levels = 3;
  printed.resolution = 0.07;
  printed.density_min_peak = 12.5;
  printed.local_rotation_sigma = 1.0 / 3.0;  // needs all 17 digits
  const std::string yaml = SlamConfigYaml(printed);
  for (const slam::ConfigField& f : slam::SlamConfigFields()) {
    EXPECT_NE(yaml.find("\n" + std::string(f.name) + ": "), std::string::npos) << f.name;
    EXPECT_NE(yaml.find(f.doc), std::string::npos) << f.name;
  }
  const TempFile file(yaml);
  slam::SlamConfig read;
  LoadSlamConfig(file.path(), &read);
  for (const slam::ConfigField& f : slam::SlamConfigFields())
    EXPECT_EQ(f.Get(read), f.Get(printed)) << f.name;
}

}  // namespace
}  // namespace classmate::cli
