// classmate experiment localization: seed 000's localizer against a laser-only,
// a visual-only and an AMCL-equivalent filter on the same simulated runs
// (engine/experiment/localization_experiment.h, docs/localization.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli/args.h"
#include "cli/beam_model_file.h"
#include "cli/experiment.h"
#include "engine/experiment/localization_experiment.h"
#include "engine/experiment/navigation_experiment.h"
#include "engine/io/trajectory_io.h"
#include "engine/sim/children.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate experiment localization --world W.yaml --runs N --seed S --json OUT\n"
    "                [--duration SEC] [--children K | --static] [--models "
    "fused,laser,visual,amcl]\n"
    "                [--seed-errors on|off] [--beam-model F.json]\n"
    "  --world W      the room (docs/worlds.md); mapped by SLAM first (laser map and visual\n"
    "                 landmarks, no children), never read as the map\n"
    "  --runs N       runs from random starts through random goals among moving children "
    "(1..10000)\n"
    "  --seed S       seed of the mapping drive, the runs and the filters: equal seeds, equal "
    "results\n"
    "  --duration SEC driving per run before the robot is kidnapped (default 30; then 15 s to "
    "recover)\n"
    "  --children K   exactly K children (default: the world's); --static: none\n"
    "  --models LIST  the filters to compare (default all four)\n"
    "  --seed-errors  the LiDAR's dynamic, failure and random errors raised (default on)\n"
    "  --beam-model F the beam model's q, delta, lambda from `classmate learn-beam-model` (fused, "
    "laser);\n"
    "                 an optional \"u1_cutoff\" (in delta; 0 casts every ray in full)\n"
    "  --json OUT     {\"fused\"|\"laser\"|\"visual\"|\"amcl\": {\"rmse_pct\": {\"1\"..\"4\"}, "
    "\"median_error_m\",\n"
    "                 \"p95_error_m\", \"median_heading_deg\", ...}, \"global_converged_2s\",\n"
    "                 \"kidnap_recovered\", \"runs\"}, written atomically; the top-level shares "
    "are the\n"
    "                 fused filter's (each model's own are inside it)\n";

nlohmann::json ModelJson(const experiment::ModelReport& r) {
  nlohmann::json j;
  for (std::size_t h = 0; h < 4; ++h) {
    j["rmse_pct"][std::to_string(h + 1)] = r.rmse_pct[h];
    j["rmse_m"][std::to_string(h + 1)] = r.rmse_m[h];
  }
  j["median_error_m"] = r.median_error_m;
  j["p95_error_m"] = r.p95_error_m;
  j["median_heading_deg"] = r.median_heading_deg;
  j["p95_heading_deg"] = r.p95_heading_deg;
  j["global_converged_2s"] = r.global_converged;
  j["median_converge_s"] = r.median_converge_s;
  j["kidnap_recovered"] = r.kidnap_recovered;
  j["median_update_ms"] = r.median_update_ms;
  j["p95_update_ms"] = r.p95_update_ms;
  j["lost_share"] = r.lost_share;
  j["tracking_restarts"] = r.tracking_restarts;
  j["mean_particles"] = r.mean_particles;
  return j;
}

}  // namespace

int RunLocalizationExperiment(int argc, char** argv) {
  const char* me = "classmate experiment localization";
  std::string world, json, models_text, seed_errors = "on", beam_model;
  double runs = 0, seed = -1, duration = 30, children = -1;
  bool static_world = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--world" && has_value)
      world = argv[++i];
    else if (a == "--json" && has_value)
      json = argv[++i];
    else if (a == "--models" && has_value)
      models_text = argv[++i];
    else if (a == "--beam-model" && has_value)
      beam_model = argv[++i];
    else if (a == "--seed-errors" && has_value)
      ok = (seed_errors = argv[++i]) == "on" || seed_errors == "off";
    else if (a == "--static")
      static_world = true;
    else if (a == "--runs" && has_value)
      ok = ParseNumber(argv[++i], &runs) && runs >= 1 && runs <= 10000 && runs == std::floor(runs);
    else if (a == "--seed" && has_value)
      ok = ParseNumber(argv[++i], &seed) && seed >= 0 && seed < 9e15 && seed == std::floor(seed);
    else if (a == "--duration" && has_value)
      ok = ParseNumber(argv[++i], &duration) && duration >= 5 && duration <= 3600;
    else if (a == "--children" && has_value)
      ok = ParseNumber(argv[++i], &children) && children >= 0 && children <= 50 &&
           children == std::floor(children);
    else
      ok = false;
    if (!ok) return std::cerr << me << ": bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (world.empty() || json.empty() || runs < 1 || seed < 0) {
    return std::cerr << me << ": --world, --runs, --seed and --json are required\n" << kUsage, 2;
  }
  experiment::LocalizationOptions options;
  if (!models_text.empty()) {
    options.models.clear();
    std::stringstream in(models_text);
    std::string name;
    while (std::getline(in, name, ',')) {
      localization::ObservationModel m;
      if (!localization::ModelByName(name, &m)) {
        return std::cerr << me << ": unknown model '" << name << "' (fused, laser, visual, amcl)\n",
               2;
      }
      options.models.push_back(m);
    }
  }
  std::string why;
  if (!CanWrite(json, &why))
    return std::cerr << me << ": cannot write --json " << json << ": " << why << "\n", 1;
  try {
    const auto s = static_cast<std::uint64_t>(seed);
    experiment::NavigationExperiment e =
        experiment::DefaultNavigationExperiment(world::LoadWorldFile(world), 1, s);
    if (static_world) e.world.children.clear();
    if (children >= 0) {
      const sim::ClearanceMap clearance(e.world, 0.05, 0.04, e.sim.base.body_height);
      sim::SetChildCount(&e.world, clearance, static_cast<int>(children), s);
    }
    options.seed = s;
    options.runs = static_cast<int>(runs);
    options.duration = duration;
    options.raise_errors = seed_errors == "on";
    options.mapping = e.mapping;
    if (!beam_model.empty()) options.mcl.beam = ReadBeamModelFile(beam_model, options.mcl.beam);
    const experiment::LocalizationReport r =
        experiment::RunLocalizationExperiment(e.world, e.sim, e.slam, options);
    nlohmann::json out;
    std::printf(
        "%s: %d runs, %.1f m driven per run, %.1f children, %zu landmarks, map aligned to %.3f m\n",
        world.c_str(), r.runs, r.mean_distance_m, r.mean_children, r.landmarks,
        r.map_alignment_rms);
    std::printf("%-7s %27s %8s %8s %8s %7s %7s %9s %9s %8s\n", "model", "rmse % at 1/2/3/4 s",
                "median m", "p95 m", "head deg", "global", "kidnap", "update ms", "particles",
                "restarts");
    for (const auto& [name, m] : r.models) {
      out[name] = ModelJson(m);
      std::printf("%-7s %6.3f %6.3f %6.3f %6.3f %8.4f %8.4f %8.3f %7.2f %7.2f %9.2f %9.0f %8d\n",
                  name.c_str(), m.rmse_pct[0], m.rmse_pct[1], m.rmse_pct[2], m.rmse_pct[3],
                  m.median_error_m, m.p95_error_m, m.median_heading_deg, m.global_converged,
                  m.kidnap_recovered, m.median_update_ms, m.mean_particles, m.tracking_restarts);
    }
    const std::string headline = r.models.count("fused") != 0 ? "fused" : r.models.begin()->first;
    out["global_converged_2s"] = r.models.at(headline).global_converged;
    out["kidnap_recovered"] = r.models.at(headline).kidnap_recovered;
    out["headline_model"] = headline;
    out["runs"] = r.runs;
    out["mean_distance_m"] = r.mean_distance_m;
    out["mean_children"] = r.mean_children;
    out["landmarks"] = r.landmarks;
    out["keyframes"] = r.keyframes;
    out["median_features_ms"] = r.median_features_ms;
    out["seed_errors"] = options.raise_errors;
    out["beam_model"] = BeamModelJson(options.mcl.beam);
    out["duration_s"] = options.duration;
    out["rmse_pct_definition"] =
        "100 x RMSE of the position error of a filter observing once every h seconds, over all "
        "runs, / mean "
        "distance driven per run";
    std::printf("features %.2f ms per frame; %zu keyframes; mapping %.0f s, wall %.0f s\n",
                r.median_features_ms, r.keyframes, r.mapping_seconds, r.wall_seconds);
    io::WriteFileAtomically(json, out.dump(2) + "\n");
    std::printf("wrote %s\n", json.c_str());
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << me << ": " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli
