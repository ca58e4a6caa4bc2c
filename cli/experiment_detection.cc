// classmate experiment detection: seed 001's Table 1 measured our way — the
// perception pipeline's modalities (LiDAR, RGB-D, fused, fused + detector)
// on on-path obstacles, the detector's mAP@0.5, child recall within 4 m and
// tracking identity switches (engine/experiment/detection_experiment.h,
// docs/perception.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/args.h"
#include "cli/experiment.h"
#include "engine/experiment/detection_experiment.h"
#include "engine/io/trajectory_io.h"
#include "engine/sim/children.h"
#include "engine/sim/clearance_map.h"
#include "engine/world/room_generator.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate experiment detection --world W.yaml|generated:SEED --runs N --seed S --json "
    "OUT\n"
    "                [--duration SEC] [--children K] [--model M.onnx [--names M.names]] "
    "[--no-detector]\n"
    "  --world W      the room (docs/worlds.md), or generated:SEED for a generated one\n"
    "                 (the shipped detector was trained on seeds 1000..1199: score elsewhere)\n"
    "  --runs N       random drives among moving children (1..10000)\n"
    "  --seed S       seed of the drives: equal seeds, equal results\n"
    "  --duration SEC driving per run (default 60)\n"
    "  --children K   exactly K children (default: the world's)\n"
    "  --model M      the detector, ONNX (default resources/models/classmate_detector.onnx);\n"
    "                 --names its class names (default M with .names); a YOLOv5/v8 export needs\n"
    "                 --input WxH (e.g. 640x640)\n"
    "  --no-detector  geometry only (fused_detector is then fused)\n"
    "  --no-map       do not map the empty room with SLAM first: tracking gets no static map\n"
    "  --track-process-noise A, --track-measurement-noise M\n"
    "                 the tracker's white acceleration (m/s^2, default 2) and box-centre error\n"
    "                 (m, default 0.15)\n"
    "  --track-max-unseen S  seconds a track is kept without a detection (default 1)\n"
    "  --json OUT     {\"obstacles\", \"modalities\": "
    "{\"lidar\"|\"rgbd\"|\"fused\"|\"fused_detector\":\n"
    "                 {\"recall\", \"precision\"}}, \"map50\", \"child_recall_4m\", "
    "\"id_switches_per_100s\", ...}\n";

}  // namespace

int RunDetectionExperiment(int argc, char** argv) {
  const char* me = "classmate experiment detection";
  std::string world_arg, json,
      model = std::string(CLASSMATE_RESOURCES_DIR) + "/models/classmate_detector.onnx", names,
      input;
  double runs = 0, seed = -1, duration = 60, children = -1;
  experiment::DetectionOptions options;
  bool no_detector = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--world" && has_value)
      world_arg = argv[++i];
    else if (a == "--json" && has_value)
      json = argv[++i];
    else if (a == "--model" && has_value)
      model = argv[++i];
    else if (a == "--names" && has_value)
      names = argv[++i];
    else if (a == "--input" && has_value)
      input = argv[++i];
    else if (a == "--no-detector")
      no_detector = true;
    else if (a == "--no-map")
      options.static_map = false;
    else if (a == "--runs" && has_value)
      ok = ParseNumber(argv[++i], &runs) && runs >= 1 && runs <= 10000 && runs == std::floor(runs);
    else if (a == "--seed" && has_value)
      ok = ParseNumber(argv[++i], &seed) && seed >= 0 && seed < 9e15 && seed == std::floor(seed);
    else if (a == "--duration" && has_value)
      ok = ParseNumber(argv[++i], &duration) && duration >= 5 && duration <= 3600;
    else if (a == "--track-process-noise" && has_value)
      ok = ParseNumber(argv[++i], &options.pipeline.tracker.process_noise) &&
           options.pipeline.tracker.process_noise > 0 && options.pipeline.tracker.process_noise <= 50;
    else if (a == "--track-measurement-noise" && has_value)
      ok = ParseNumber(argv[++i], &options.pipeline.tracker.measurement_noise) &&
           options.pipeline.tracker.measurement_noise > 0 &&
           options.pipeline.tracker.measurement_noise <= 5;
    else if (a == "--track-max-unseen" && has_value)
      ok = ParseNumber(argv[++i], &options.pipeline.tracker.max_unseen) &&
           options.pipeline.tracker.max_unseen > 0 && options.pipeline.tracker.max_unseen <= 30;
    else if (a == "--children" && has_value)
      ok = ParseNumber(argv[++i], &children) && children >= 0 && children <= 50 &&
           children == std::floor(children);
    else
      ok = false;
    if (!ok) return std::cerr << me << ": bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (world_arg.empty() || json.empty() || runs < 1 || seed < 0) {
    return std::cerr << me << ": --world, --runs, --seed and --json are required\n" << kUsage, 2;
  }
  options.seed = static_cast<std::uint64_t>(seed);
  options.runs = static_cast<int>(runs);
  options.duration = duration;
  if (!no_detector) {
    options.detector.model_path = model;
    options.detector.names_path = names;
    if (!input.empty()) {
      int w = 0, h = 0;
      if (std::sscanf(input.c_str(), "%dx%d", &w, &h) != 2 || w < 32 || h < 32) {
        return std::cerr << me << ": --input wants WxH, e.g. 640x640\n", 2;
      }
      options.detector.input_width = w;
      options.detector.input_height = h;
    }
  }
  std::string why;
  if (!CanWrite(json, &why))
    return std::cerr << me << ": cannot write --json " << json << ": " << why << "\n", 1;
  try {
    world::World w;
    const std::string prefix = "generated:";
    if (world_arg.rfind(prefix, 0) == 0) {
      double room_seed = -1;
      if (!ParseNumber(world_arg.substr(prefix.size()), &room_seed) || room_seed < 0 ||
          room_seed != std::floor(room_seed)) {
        return std::cerr << me << ": --world generated:SEED wants a whole number\n", 2;
      }
      w = world::GenerateRoom(static_cast<std::uint64_t>(room_seed));
    } else {
      w = world::LoadWorldFile(world_arg);
    }
    sim::SimConfig sim;
    if (children >= 0) {
      const sim::ClearanceMap clearance(w, 0.05, 0.04, sim.base.body_height);
      sim::SetChildCount(&w, clearance, static_cast<int>(children), options.seed);
    }
    const experiment::DetectionReport r = experiment::RunDetectionExperiment(w, sim, options);
    nlohmann::json out;
    out["obstacles"] = r.obstacles;
    out["obstacles_by_class"] = r.obstacles_by_class;
    std::printf("%s: %d runs, %d frames, %d on-path obstacles\n", world_arg.c_str(), r.runs,
                r.frames, r.obstacles);
    std::printf("%-15s %7s %9s %9s %7s\n", "modality", "recall", "precision", "reports", "false");
    for (const auto& [name, m] : r.modalities) {
      out["modalities"][name] = {{"recall", m.recall},
                                 {"precision", m.precision},
                                 {"detected", m.detected},
                                 {"true_reports", m.true_reports},
                                 {"false_reports", m.false_reports}};
      std::printf("%-15s %7.4f %9.4f %9d %7d\n", name.c_str(), m.recall, m.precision,
                  m.true_reports + m.false_reports, m.false_reports);
    }
    out["recall_by_class"] = r.recall_by_class;
    out["map50"] = r.map50;
    out["ap50"] = r.ap50;
    out["child_recall_4m"] = r.child_recall_4m;
    out["child_boxes_4m"] = r.child_boxes_4m;
    out["id_switches_per_100s"] = r.id_switches_per_100s;
    out["id_switches"] = r.id_switches;
    out["track_seconds"] = r.track_seconds;
    out["velocity_error_mps"] = {{"median", r.velocity_error_median},
                                 {"p95", r.velocity_error_p95}};
    out["detector_ms"] = {{"median", r.detector_ms_median}, {"p95", r.detector_ms_p95}};
    out["perception_ms"] = {{"median", r.step_ms_median}, {"p95", r.step_ms_p95}};
    out["runs"] = r.runs;
    out["frames"] = r.frames;
    out["detector"] = no_detector ? "" : model;
    out["static_map"] = r.static_map;
    out["map_alignment_rms_m"] = r.map_alignment_rms;
    out["mapping_seconds"] = r.mapping_seconds;
    out["mapped_dropped"] = r.mapped_dropped;
    if (r.static_map)
      std::printf("static map: SLAM's of the empty room (%.0f s, %.3f m from the world); %ld "
                  "obstacles left out of tracking as mapped\n",
                  r.mapping_seconds, r.map_alignment_rms, r.mapped_dropped);
    std::printf(
        "mAP@0.5 %.4f; child recall within 4 m %.4f (%d boxes); %d id switches in %.0f track-s "
        "(%.2f per 100 s)\n",
        r.map50, r.child_recall_4m, r.child_boxes_4m, r.id_switches, r.track_seconds,
        r.id_switches_per_100s);
    std::printf(
        "velocity error of walking children: median %.3f, p95 %.3f m/s; detector %.1f ms, step "
        "%.1f ms "
        "(median); wall %.0f s\n",
        r.velocity_error_median, r.velocity_error_p95, r.detector_ms_median, r.step_ms_median,
        r.wall_seconds);
    io::WriteFileAtomically(json, out.dump(2) + "\n");
    std::printf("wrote %s\n", json.c_str());
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << me << ": " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
