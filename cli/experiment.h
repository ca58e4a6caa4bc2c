#pragma once
// `classmate experiment navigation|barn` (docs/experiments.md), with the
// navigator a factory makes: the tool links the real engine/nav Navigator
// (experiment_main.cc); tests pass one of their own.

#include "engine/experiment/navigator_under_test.h"

namespace classmate::cli {

/// argv[0] is "experiment"; argv[1] the experiment. Exit codes as every command's.
int RunExperimentWith(int argc, char** argv, const experiment::NavigatorFactory& navigators);
int RunNavigationExperiment(int argc, char** argv, const experiment::NavigatorFactory& navigators);
int RunBarnExperiment(int argc, char** argv, const experiment::NavigatorFactory& navigators);
int RunLocalizationExperiment(int argc, char** argv);
int RunDetectionExperiment(int argc, char** argv);

/// Whether `path` can be written (its folder exists and may be written): checked
/// before an experiment runs, so that a long run does not end without its output.
bool CanWrite(const std::string& path, std::string* why);

}  // namespace classmate::cli
