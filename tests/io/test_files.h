#pragma once
// Small file helpers for the io tests.

#include <fstream>
#include <sstream>
#include <string>

namespace classmate::io::testing {

inline std::string TempPath(const std::string& name) { return std::string(CLASSMATE_BINARY_DIR) + "/" + name; }

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace classmate::io::testing
