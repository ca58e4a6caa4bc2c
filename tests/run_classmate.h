#pragma once
// Runs the built `classmate` executable as a user would, capturing its exit
// status and output. Test executables that use it depend on the `classmate`
// target (add_dependencies in their CMakeLists.txt).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/read_bytes.h"

namespace classmate::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out, err;
  /// The last line of stdout (the commands' JSON summary).
  std::string LastLine() const {
    const std::string trimmed = out.substr(0, out.find_last_not_of('\n') + 1);
    return trimmed.substr(trimmed.find_last_of('\n') + 1);
  }
};

/// `classmate <args>` through the shell; stdout and stderr captured.
inline CommandResult RunClassmate(const std::string& args) {
  static int calls = 0;  // distinct files for every call (tests may run commands concurrently)
  const std::string base = (std::filesystem::temp_directory_path() /
                            ("classmate_cli_" + std::to_string(::getpid()) + "_" + std::to_string(calls++)))
                               .string();
  const std::string cmd = std::string(CLASSMATE_BINARY_DIR) + "/cli/classmate " + args + " >" + base + ".out 2>" +
                          base + ".err";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadBytes(base + ".out");
  r.err = ReadBytes(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace classmate::testing
