// The reference-data guard of tests/shared_data.h, on a folder that is not
// there: a developer's clone skips, CI fails.

#include "tests/shared_data.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <optional>

namespace classmate::testing {
namespace {

const char kMissing[] = "/nonexistent/classmate-shared/data/slam2d/intel.clf.gz";

TEST(SharedData, MissingFolderSkipsTheTestOnADevelopersMachine) {
  for (const char* ci : {static_cast<const char*>(nullptr), "", "false"}) {
    const DataCheck check = CheckSharedData(kMissing, ci);
    EXPECT_EQ(check.status, DataStatus::kSkip);
    EXPECT_NE(check.message.find(kMissing), std::string::npos) << check.message;
  }
}

TEST(SharedData, MissingFolderFailsTheTestOnCi) {
  const DataCheck check = CheckSharedData(kMissing, "true");
  EXPECT_EQ(check.status, DataStatus::kFail);
  EXPECT_NE(check.message.find(kMissing), std::string::npos) << check.message;
  EXPECT_NE(check.message.find("CI=true"), std::string::npos) << check.message;
}

TEST(SharedData, PresentFileIsUsedEverywhere) {
  const std::string path = std::string(CLASSMATE_BINARY_DIR) + "/shared_data_present.txt";
  std::ofstream(path) << "x";
  EXPECT_EQ(CheckSharedData(path, nullptr).status, DataStatus::kPresent);
  EXPECT_EQ(CheckSharedData(path, "true").status, DataStatus::kPresent);
  std::remove(path.c_str());
}

// The macro itself, on CI: a fatal failure naming the path. (Its skip path
// would skip this test; CheckSharedData above covers it.)
void RequireMissingData() { CLASSMATE_REQUIRE_SHARED_DATA("no-such-folder/no-such-file"); }

TEST(SharedData, RequireMacroFailsOnCiNamingThePath) {
  const char* before = std::getenv("CI");
  const std::optional<std::string> saved =
      before ? std::optional<std::string>(before) : std::nullopt;
  ::setenv("CI", "true", 1);
  EXPECT_FATAL_FAILURE(RequireMissingData(), "no-such-folder/no-such-file");
  if (saved) {
    ::setenv("CI", saved->c_str(), 1);
  } else {
    ::unsetenv("CI");
  }
}

}  // namespace
}  // namespace classmate::testing
