#pragma once
// Runs the built `classmate` executable as a user would, capturing its exit
// status and output. Test executables that use it depend on the `classmate`
// target (add_dependencies in their CMakeLists.txt).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace classmate::testing {

struct CliResult {
  int exit_code = -1;  ///< -1 when the process did not exit normally
  std::string out, err;
};

inline std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `classmate ARGS` (ARGS as a shell would split them).
inline CliResult RunClassmate(const std::string& args) {
  static int calls = 0;
  const std::string base =
      (std::filesystem::temp_directory_path() /
       ("classmate_cli_" + std::to_string(::getpid()) + "_" + std::to_string(calls++)))
          .string();
  const std::string cmd = std::string(CLASSMATE_BINARY_DIR) + "/cli/classmate " + args + " >" +
                          base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadWholeFile(base + ".out");
  r.err = ReadWholeFile(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace classmate::testing
