// classmate eval relations --trajectory T --relations R
// The relation metric of Kümmerle et al. 2009 (see engine/io/relations.h);
// prints one JSON object.

#include <cstdio>
#include <iostream>
#include <string>

#include "cli/eval_commands.h"
#include "engine/io/relations.h"

namespace classmate::cli {

int RunEvalRelations(int argc, char** argv) {
  auto usage = [] {
    std::cerr << "usage: classmate eval relations --trajectory TRAJ.txt --relations FILE.relations\n";
    return 2;
  };
  std::string trajectory_path, relations_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trajectory" && i + 1 < argc) trajectory_path = argv[++i];
    else if (a == "--relations" && i + 1 < argc) relations_path = argv[++i];
    else return usage();
  }
  if (trajectory_path.empty() || relations_path.empty()) return usage();
  try {
    const auto trajectory = io::ReadTrajectory(trajectory_path);
    const auto relations = io::ReadRelations(relations_path);
    const io::RelationError e = io::EvaluateRelations(trajectory, relations);
    std::printf(
        "{\"trans_mean_m\": %.4f, \"trans_std_m\": %.4f, \"rot_mean_deg\": %.4f, \"rot_std_deg\": %.4f, "
        "\"matched\": %d, \"relations\": %d, \"fit_scale\": %.4f, \"fit_offset_x_m\": %.4f, "
        "\"fit_offset_y_m\": %.4f}\n",
        e.trans_mean_m, e.trans_std_m, e.rot_mean_deg, e.rot_std_deg, e.matched, e.relations, e.fit_scale,
        e.fit_offset_x_m, e.fit_offset_y_m);
    return e.matched > 0 ? 0 : 1;
  } catch (const std::exception& ex) {
    std::cerr << "classmate eval: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
