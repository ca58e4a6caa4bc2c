#pragma once
// Small file helpers for the io tests.

#include <string>

#include "tests/read_bytes.h"

namespace classmate::io::testing {

inline std::string TempPath(const std::string& name) { return std::string(CLASSMATE_BINARY_DIR) + "/" + name; }

using classmate::testing::ReadBytes;

}  // namespace classmate::io::testing
