#pragma once
// Real scans for the SLAM tests, read once from ../shared/data. A test that
// reads them starts with CLASSMATE_REQUIRE_SHARED_DATA (tests/shared_data.h).

#include <string>

#include "engine/io/log_data.h"
#include "engine/io/relations.h"
#include "tests/shared_data.h"

namespace classmate::slam::testing {

inline std::string DataPath(const std::string& name) {
  return classmate::testing::SharedDataPath("slam2d/" + name);
}

inline const io::LogData& MitCsail() {
  static const io::LogData log = io::ReadLog(DataPath("mit-csail.clf.gz"));
  return log;
}

inline const LaserScan* ScanAt(const io::LogData& log, double stamp) {
  for (const LaserScan& s : log.scans) {
    if (std::abs(s.stamp - stamp) < 5e-4) return &s;
  }
  return nullptr;
}

}  // namespace classmate::slam::testing
