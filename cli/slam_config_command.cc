// classmate slam-config [FILE.yaml]
// Prints the SLAM configuration as a `classmate slam --config` file: every
// field with its value, bounds and documentation. With FILE, its values over
// the defaults, after checking it (exit 1 naming the key when it is unusable).

#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/config_file.h"

namespace classmate::cli {

int RunSlamConfig(int argc, char** argv) {
  if (argc > 2 ||
      (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))) {
    std::cerr
        << "usage: classmate slam-config [FILE.yaml]\n"
           "  prints every SLAM parameter with its default (or FILE's value), bounds and meaning\n";
    return argc == 2 ? 0 : 2;
  }
  slam::SlamConfig config;
  if (argc == 2) {
    try {
      LoadSlamConfig(argv[1], &config);
    } catch (const ConfigFileError& e) {
      std::cerr << "classmate slam-config: " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << SlamConfigYaml(config);
  return 0;
}

}  // namespace classmate::cli
