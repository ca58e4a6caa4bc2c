// classmate learn-beam-model: seed 000's beam model U fitted to a recorded
// log by EM (engine/localization/beam_em.h, docs/localization.md): every
// scan's readings against the ranges the map expects from a reference pose.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/args.h"
#include "cli/beam_model_file.h"
#include "cli/commands.h"
#include "engine/eval/trajectory_error.h"
#include "engine/io/log_data.h"
#include "engine/io/trajectory_io.h"
#include "engine/localization/beam_em.h"
#include "engine/slam/map_files.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate learn-beam-model --input LOG --map MAP --reference T.txt [--beams N] "
    "[--write F.json]\n"
    "  --input      CARMEN log, ROS1 bag or session (its scans)\n"
    "  --map        the map the reference trajectory is in (.cmap or map_server .yaml)\n"
    "  --reference  the robot's pose at the scans in that map ('stamp x y theta'; e.g. the SLAM\n"
    "               trajectory the map was built with, or a localizer's)\n"
    "  --beams N    beams per scan (default 60, as the filter uses)\n"
    "  --write F    the learned parameters as JSON, atomically, for --beam-model\n"
    "  Prints the seed's fixed q = (0.4, 0.3, 0.2, 0.1) and the learned q, delta, lambda with the\n"
    "  mean log-likelihood of a reading under each.\n";

}  // namespace

int RunLearnBeamModel(int argc, char** argv) {
  const char* me = "classmate learn-beam-model";
  std::string input, map_path, reference, write;
  double beams = 60;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--input" && has_value)
      input = argv[++i];
    else if (a == "--map" && has_value)
      map_path = argv[++i];
    else if (a == "--reference" && has_value)
      reference = argv[++i];
    else if (a == "--write" && has_value)
      write = argv[++i];
    else if (a == "--beams" && has_value)
      ok = ParseNumber(argv[++i], &beams) && beams >= 1 && beams <= 10000 &&
           beams == std::floor(beams);
    else
      ok = false;
    if (!ok) return std::cerr << me << ": bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (input.empty() || map_path.empty() || reference.empty()) return std::cerr << kUsage, 2;
  try {
    const io::LogData log = io::ReadLog(input);
    const slam::LoadedMap map = slam::LoadMapFile(map_path);
    const std::vector<io::StampedPose> poses = io::ReadTrajectory(reference);
    const localization::RangeField field(*map.grid);
    std::vector<localization::BeamSample> samples;
    int used = 0;
    double z_max = 0.0;
    for (const LaserScan& scan : log.scans) {
      const std::optional<Rigid2> pose = eval::InterpolatePose(poses, scan.stamp, 0.5);
      if (!pose) continue;
      const localization::BeamSet b = localization::SelectBeams(scan, static_cast<int>(beams));
      if (b.empty()) continue;
      z_max = b.z_max;
      localization::AppendBeamSamples(field, *pose * log.base_from_laser, b, &samples);
      ++used;
    }
    if (samples.empty()) {
      std::cerr << me << ": no scan of " << input
                << " lies within the reference trajectory's time span\n";
      return 1;
    }
    const localization::BeamEmResult fixed =
        localization::LearnSeedBeamParams(samples, z_max, {}, 1);
    const localization::BeamEmResult learned = localization::LearnSeedBeamParams(samples, z_max);
    const localization::SeedBeamParams& p = learned.params;
    std::printf("%s: %d scans, %zu readings, z_max %.1f m\n", input.c_str(), used, samples.size(),
                z_max);
    std::printf(
        "  seed's q = (0.4, 0.3, 0.2, 0.1), delta 0.05, lambda 1: mean log-likelihood %.4f\n",
        fixed.mean_log_likelihood);
    std::printf(
        "  learned q = (%.3f, %.3f, %.3f, %.3f), delta %.4f, lambda %.3f: %.4f (%d iterations%s)\n",
        p.q1, p.q2, p.q3, p.q4, p.delta, p.lambda, learned.mean_log_likelihood, learned.iterations,
        learned.converged ? "" : ", not converged");
    const nlohmann::json j = BeamModelJson(p);
    if (!write.empty()) {
      WriteBeamModelFile(write, p);
      std::printf("wrote %s\n", write.c_str());
    }
    std::cout << j.dump() << std::endl;
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << me << ": " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
