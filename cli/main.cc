// classmate: command-line tools of the Classmate engine.
//   classmate <command> [options]; `classmate help` lists the commands.

#include <cstring>
#include <exception>
#include <iomanip>
#include <iostream>
#include <new>
#include <string>

#include "cli/commands.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);  // argv[0] is the command name
  const char* subcommands = nullptr;  // lines listed under the summary
};

// Each command lives in its own file under cli/ and is declared in commands.h.
const Command kCommands[] = {
    {"world", "check a world file and print a summary", classmate::cli::RunWorld},
    {"sim", "simulate the classroom robot and write a session (or --bench)", classmate::cli::RunSim},
    {"slam", "2D LiDAR graph SLAM on a CARMEN log, ROS1 bag or session", classmate::cli::RunSlam},
    {"slam-config", "print the SLAM parameters (defaults or a --config file) with bounds and docs",
     classmate::cli::RunSlamConfig},
    {"eval", "score the engine's output against ground truth (docs/evaluation.md):", classmate::cli::RunEval,
     "          relations  the Freiburg relation error (Kuemmerle et al. 2009) of a trajectory\n"
     "          ate        absolute trajectory error of a trajectory against a session's ground truth\n"
     "          map        an occupancy map against the world's static solids: precision, recall, F1\n"
     "          rgbd       RGB-D odometry on a TUM, Redwood or ICL-NUIM folder against its reference poses\n"
     "          camera     the depth layer against the obstacles the laser misses, on a simulated session\n"},
    {"cloud", "the 3D map: a session's RGB-D frames on the SLAM trajectory, voxel-filtered, as PLY", classmate::cli::RunCloud},
    {"calibrate", "the camera's mount on the LiDAR from a recorded drive (seed 001's eq. 2)", classmate::cli::RunCalibrate},
    {"dataset", "detection: camera frames of generated rooms with YOLO labels, to train the detector",
     classmate::cli::RunDataset},
    {"learn-beam-model", "seed 000's beam model U fitted by EM to a log on its map (docs/localization.md)",
     classmate::cli::RunLearnBeamModel},
    {"plan", "global planners (A*, seed 001's GA) on a Moving AI benchmark map", classmate::cli::RunPlan},
#ifdef CLASSMATE_HAVE_NAVIGATOR
    {"experiment", "the navigator scored headless in the simulator (docs/experiments.md):", classmate::cli::RunExperiment,
     "          navigation  random reachable trials in a room mapped by SLAM: success, collisions, zones\n"
     "          barn        a BARN obstacle course with the challenge's robot, rules and metric\n"
     "          localization  seed 000's localizer against laser-only, visual-only and AMCL filters\n"
     "          detection   seed 001's obstacle detection and recognition: modalities, mAP, tracking\n"},
#endif
};

void PrintUsage(std::ostream& out) {
  out << "usage: classmate <command> [options]\n\ncommands:\n";
  for (const Command& c : kCommands) {
    out << "  " << std::left << std::setw(8) << (std::string(c.name) + " ") << c.summary << "\n";
    if (c.subcommands) out << c.subcommands;
  }
  out << "\n`classmate <command> --help` describes a command.\n";
}

// The last line of defence. Commands translate the errors they expect (a bad
// world file, a bad --config) into messages of their own; whatever else
// escapes one still becomes a message naming the command and exit status 1,
// never an abort.
int RunGuarded(const Command& c, int argc, char** argv) {
  try {
    return c.run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "classmate " << c.name
              << ": out of memory (the input asks for more than this machine has)\n";
  } catch (const std::exception& e) {
    std::cerr << "classmate " << c.name << ": failed: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "classmate " << c.name << ": failed with an unknown error\n";
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0) {
    PrintUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const Command& c : kCommands) {
    if (argv[1] == std::string(c.name)) return RunGuarded(c, argc - 1, argv + 1);
  }
  std::cerr << "classmate: unknown command '" << argv[1] << "'\n";
  PrintUsage(std::cerr);
  return 2;
}
