// classmate experiment barn: one BARN course run with the challenge's
// footprint, speed limit, rules and metric (engine/experiment/barn_run.h).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/args.h"
#include "cli/experiment.h"
#include "cli/safety_guard.h"
#include "net/sim_base.h"
#include "engine/experiment/barn_run.h"
#include "engine/experiment/report_json.h"
#include "engine/io/trajectory_io.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate experiment barn --world barn_NNN.json --json OUT [--seed S] [--map live|unknown]\n"
    "                                 [--safety on|off]\n"
    "  --world    a BARN course (../shared/data/barn/README.md): cylinders, start, goal, reference path\n"
    "  --seed S   the simulator's seed (sensor noise; default 1)\n"
    "  --safety   the robot's safety layer between navigator and wheels (default off: the challenge's\n"
    "             Jackal has none; its referee ends the run at the first collision)\n"
    "  --json     {\"success\", \"collision\", \"time_s\", \"metric\", ...}, written atomically\n"
    "  --map      no prior map either way: live (default) gives the navigator live SLAM's map every\n"
    "             second of simulated time over an unknown grid; unknown, the unknown grid alone (unknown\n"
    "             is free), so only its obstacle layer holds obstacles. The pose comes from live SLAM.\n"
    "  Success: within 0.3 m of the goal, no collision, in 100 s; metric =\n"
    "  success x optimal_time / clip(time, 2 optimal_time, 8 optimal_time), optimal_time = path / 2 m/s.\n";

}  // namespace

int RunBarnExperiment(int argc, char** argv, const experiment::NavigatorFactory& navigators) {
  const char* me = "classmate experiment barn";
  std::string world, json, safety = "off", map = "live";
  double seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--world" && has_value) world = argv[++i];
    else if (a == "--json" && has_value) json = argv[++i];
    else if (a == "--safety" && has_value) ok = (safety = argv[++i]) == "on" || safety == "off";
    else if (a == "--map" && has_value) ok = (map = argv[++i]) == "live" || map == "unknown";
    else if (a == "--seed" && has_value) ok = ParseNumber(argv[++i], &seed) && seed >= 0 && seed < 9e15 && seed == std::floor(seed);
    else ok = false;
    if (!ok) return std::cerr << me << ": bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (world.empty() || json.empty()) return std::cerr << me << ": --world and --json are required\n" << kUsage, 2;
  std::string why;
  if (!CanWrite(json, &why)) return std::cerr << me << ": cannot write --json " << json << ": " << why << "\n", 1;
  try {
    const experiment::BarnCourse course = experiment::ReadBarnCourse(world);
    const experiment::BarnMap barn_map = map == "live" ? experiment::BarnMap::kLiveSlam : experiment::BarnMap::kUnknown;
    const experiment::TrialContext context = experiment::BarnContext(course, static_cast<std::uint64_t>(seed), {}, barn_map);
    // The Jackal as the safety layer sees it: the simulated base's limits and its rectangle.
    net::BaseDescription jackal = net::DescribeBase(context.sim.base);
    jackal.footprint = context.footprint;
    net::SafetyConfig policy;  // the classroom robot's clamps (0.5 m/s) would not be the challenge's speed limit
    policy.max_linear = jackal.max_linear_speed;
    policy.max_angular = jackal.max_angular_speed;
    const experiment::GuardFactory guards =
        safety == "on" ? SafetyGuards(jackal, policy) : experiment::GuardFactory();
    const experiment::BarnResult r =
        experiment::RunBarn(course, navigators, guards, static_cast<std::uint64_t>(seed), {}, barn_map);
    std::printf("%s: %s%s, %.2f s (optimal %.2f s), path %.2f m, metric %.4f%s%s\n", course.source.c_str(),
                r.success ? "success" : "failure", r.collision ? " (collision)" : "", r.time_s, r.optimal_time,
                r.trial.path_length, r.metric, r.trial.reason.empty() ? "" : "; ", r.trial.reason.c_str());
    for (const std::string& e : r.trial.events) std::printf("  %s\n", e.c_str());
    io::WriteFileAtomically(json, experiment::BarnJson(r));
    std::printf("wrote %s\n", json.c_str());
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << me << ": " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
