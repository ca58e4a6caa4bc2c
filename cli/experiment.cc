// classmate experiment navigation|barn: which experiment, and the checks they share.

#include "cli/experiment.h"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

namespace classmate::cli {

const char kExperimentUsage[] =
    "usage: classmate experiment navigation --world W.yaml --trials N --seed S --json OUT [options]\n"
    "       classmate experiment barn --world barn_NNN.json --json OUT [options]\n"
    "       classmate experiment localization --world W.yaml --runs N --seed S --json OUT [options]\n"
    "       classmate experiment detection --world W.yaml --runs N --seed S --json OUT [options]\n"
    "  `classmate experiment navigation --help` (or barn --help) lists the options\n";

bool CanWrite(const std::string& path, std::string* why) {
  const std::filesystem::path p(path);
  const std::filesystem::path folder = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (std::filesystem::is_directory(p, error)) {
    *why = path + " is a folder";
    return false;
  }
  if (!std::filesystem::is_directory(folder, error)) {
    *why = "the folder " + folder.string() + " does not exist";
    return false;
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    *why = "the folder " + folder.string() + " cannot be written: " + std::strerror(errno);
    return false;
  }
  return true;
}

int RunExperimentWith(int argc, char** argv, const experiment::NavigatorFactory& navigators) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    (argc < 2 ? std::cerr : std::cout) << kExperimentUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string which = argv[1];
  if (which == "navigation") return RunNavigationExperiment(argc - 1, argv + 1, navigators);
  if (which == "barn") return RunBarnExperiment(argc - 1, argv + 1, navigators);
  if (which == "localization") return RunLocalizationExperiment(argc - 1, argv + 1);
  if (which == "detection") return RunDetectionExperiment(argc - 1, argv + 1);
  std::cerr << "classmate experiment: unknown experiment '" << which << "'\n" << kExperimentUsage;
  return 2;
}

}  // namespace classmate::cli
