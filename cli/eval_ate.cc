// classmate eval ate --trajectory T (--session S.cms | --reference R.txt) [--frame start|world] [--max-gap S]
// Absolute trajectory error of a trajectory file against a simulated
// session's ground truth (engine/eval/trajectory_error.h, docs/evaluation.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/args.h"
#include "cli/eval_commands.h"
#include "engine/eval/trajectory_error.h"
#include "engine/io/log_data.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate eval ate --trajectory T.txt (--session S.cms | --reference R.txt) [--frame start|world]\n"
    "                          [--max-gap S] [--truth-out G.txt]\n"
    "  --trajectory  poses 'stamp x y theta' (classmate slam --trajectory)\n"
    "  --session     a simulated session: its STAT chunks are the ground truth\n"
    "  --reference   a trajectory file in the same map frame as the reference (e.g. the SLAM\n"
    "                trajectory a localizer's map was built with); compared as is, no --frame\n"
    "  --frame       start (default): the trajectory's map frame is the robot's true start pose,\n"
    "                as a SLAM that starts at the identity has it; world: the world file's frame\n"
    "  --max-gap     longest ground-truth gap to interpolate across, s (default 0.5)\n"
    "  --truth-out   also write the session's ground truth as a trajectory file, in the frame\n"
    "                compared in (the true start pose at the origin for --frame start)\n";

nlohmann::ordered_json Stats(const eval::ErrorStats& s) {
  return {{"rmse", Rounded(s.rmse, 1e6)}, {"mean", Rounded(s.mean, 1e6)}, {"median", Rounded(s.median, 1e6)},
          {"max", Rounded(s.max, 1e6)}};
}

}  // namespace

int RunEvalAte(int argc, char** argv) {
  std::string trajectory_path, session_path, reference_path, truth_out;
  eval::AteOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--trajectory" && has_value) trajectory_path = argv[++i];
    else if (a == "--session" && has_value) session_path = argv[++i];
    else if (a == "--reference" && has_value) reference_path = argv[++i];
    else if (a == "--truth-out" && has_value) truth_out = argv[++i];
    else if (a == "--frame" && has_value) ok = ParseFrame(argv[++i], &options.anchor_at_start);
    else if (a == "--max-gap" && has_value) ok = ParseNumber(argv[++i], &options.max_gap) && options.max_gap > 0.0;
    else ok = false;
    if (!ok) return std::cerr << "classmate eval ate: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (trajectory_path.empty() || session_path.empty() == reference_path.empty()) return std::cerr << kUsage, 2;
  try {
    const std::vector<io::StampedPose> trajectory = io::ReadTrajectory(trajectory_path);
    std::vector<io::StampedPose> truth;
    if (!reference_path.empty()) {
      truth = io::ReadTrajectory(reference_path);
      options.anchor_at_start = false;  // one map frame: compared as they are
      session_path = reference_path;
    } else {
      const io::LogData session = io::ReadLog(session_path);
      for (const std::string& w : session.warnings) std::cerr << "warning: " << w << "\n";
      if (session.ground_truth.empty()) {
        std::cerr << "classmate eval ate: " << session_path << ": no ground truth (STAT chunks); a simulated session is needed\n";
        return 1;
      }
      truth = session.ground_truth;
      if (!truth_out.empty()) {
        std::vector<io::StampedPose> out = truth;
        const Rigid2 start_inverse = options.anchor_at_start ? truth.front().pose.inverse() : Rigid2();
        for (io::StampedPose& p : out) p.pose = start_inverse * p.pose;
        io::WriteTrajectory(truth_out, out);
      }
    }
    const eval::TrajectoryError e = eval::EvaluateTrajectory(trajectory, truth, options);
    std::printf("%s against %s: %d poses matched, %d without ground truth\n", trajectory_path.c_str(),
                session_path.c_str(), e.matched, e.unmatched);
    std::printf("  as is:   RMSE %.4f m (mean %.4f, median %.4f, max %.4f), rotation RMSE %.3f deg\n",
                e.translation_m.rmse, e.translation_m.mean, e.translation_m.median, e.translation_m.max,
                e.rotation_rmse_deg);
    std::printf("  aligned: RMSE %.4f m (mean %.4f, median %.4f, max %.4f), rotation RMSE %.3f deg\n",
                e.aligned_translation_m.rmse, e.aligned_translation_m.mean, e.aligned_translation_m.median,
                e.aligned_translation_m.max, e.aligned_rotation_rmse_deg);
    nlohmann::ordered_json j;
    j["trajectory"] = trajectory_path;
    j["session"] = session_path;
    j["frame"] = options.anchor_at_start ? "start" : "world";
    j["matched"] = e.matched;
    j["unmatched"] = e.unmatched;
    j["trans_m"] = Stats(e.translation_m);
    j["rot_rmse_deg"] = Rounded(e.rotation_rmse_deg, 1e4);
    j["aligned_trans_m"] = Stats(e.aligned_translation_m);
    j["aligned_rot_rmse_deg"] = Rounded(e.aligned_rotation_rmse_deg, 1e4);
    j["alignment"] = {{"x", Rounded(e.alignment.x, 1e6)}, {"y", Rounded(e.alignment.y, 1e6)},
                      {"theta_deg", Rounded(e.alignment.theta * 180.0 / M_PI, 1e4)}};
    std::cout << j.dump() << std::endl;
    if (e.matched == 0) {
      std::cerr << "classmate eval ate: no trajectory stamp lies within the ground truth's time span\n";
      return 1;
    }
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "classmate eval ate: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
