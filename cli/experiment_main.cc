// `classmate experiment` with the real navigator (engine/nav/navigator.h).
// Built only once engine/nav has the navigator's implementation (cli/CMakeLists.txt).

#include "cli/commands.h"
#include "cli/experiment.h"
#include "engine/nav/navigator.h"

namespace classmate::cli {

int RunExperiment(int argc, char** argv) {
  return RunExperimentWith(argc, argv, experiment::MakeNavigatorFactory<nav::Navigator>());
}

}  // namespace classmate::cli
