#pragma once
// Reference data for the tests that need real logs: ../shared/data beside the
// checkout (CLASSMATE_SHARED_DIR, tests/CMakeLists.txt), which a clone on a
// new machine may not have. Such a test then skips, naming the missing path;
// on CI (CI=true, .ci/run) the data must be there and its absence fails.
//
//   TEST(Slam2D, MapsIntel) {
//     CLASSMATE_REQUIRE_SHARED_DATA("slam2d/intel.clf.gz");
//     ... read SharedDataPath("slam2d/intel.clf.gz") ...

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace classmate::testing {

/// `relative` (e.g. "slam2d/intel.clf.gz") in the shared data folder.
inline std::string SharedDataPath(const std::string& relative) {
  return std::string(CLASSMATE_SHARED_DIR) + "/data/" + relative;
}

enum class DataStatus { kPresent, kSkip, kFail };

struct DataCheck {
  DataStatus status = DataStatus::kPresent;
  std::string message;  ///< names the missing path; empty when present
};

/// What a test should do about `path`, given the value of $CI (null when unset).
inline DataCheck CheckSharedData(const std::string& path, const char* ci) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) return {};
  const bool on_ci = ci != nullptr && std::string(ci) == "true";
  return {on_ci ? DataStatus::kFail : DataStatus::kSkip,
          "reference data missing: " + path +
              " (the ../shared folder beside the checkout, CLASSMATE_SHARED_DIR)" +
              (on_ci ? "; CI=true requires it" : "; skipped: CI=true makes this a failure")};
}

}  // namespace classmate::testing

/// In a test body: skip the test, or fail it on CI, unless the shared data
/// file `relative` is there.
#define CLASSMATE_REQUIRE_SHARED_DATA(relative)                                               \
  do {                                                                                        \
    const ::classmate::testing::DataCheck classmate_data_check =                              \
        ::classmate::testing::CheckSharedData(::classmate::testing::SharedDataPath(relative), \
                                              std::getenv("CI"));                             \
    if (classmate_data_check.status == ::classmate::testing::DataStatus::kSkip) {             \
      GTEST_SKIP() << classmate_data_check.message;                                           \
    }                                                                                         \
    if (classmate_data_check.status == ::classmate::testing::DataStatus::kFail) {             \
      FAIL() << classmate_data_check.message;                                                 \
    }                                                                                         \
  } while (false)
