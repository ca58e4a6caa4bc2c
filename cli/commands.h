#pragma once
// Entry points of the `classmate` subcommands. argv[0] is the command name.
// Each returns the process exit code: 0 success, 1 failure, 2 bad usage.

namespace classmate::cli {

int RunWorld(int argc, char** argv);
int RunSim(int argc, char** argv);
int RunSlam(int argc, char** argv);
int RunSlamConfig(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunPlan(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunCloud(int argc, char** argv);
int RunDataset(int argc, char** argv);
int RunLearnBeamModel(int argc, char** argv);
/// Only in a build whose engine/nav has the navigator (cli/CMakeLists.txt).
int RunExperiment(int argc, char** argv);

}  // namespace classmate::cli
