#include "engine/slam/slam_config.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <type_traits>

#include "engine/common/aggregate_fields.h"
#include "engine/common/nearest_name.h"

namespace classmate::slam {
namespace {

using C = SlamConfig;

// The table. Bounds are generous for real robots and logs (ranges to 200 m,
// grids of 1 cm to 1 m, submaps of up to 10 000 scans) and reject what can
// only be a mistake or would exhaust memory or time: a zero resolution, a
// submap of no scans, 2^40 grid levels, a branch-and-bound depth whose
// precomputed grids (one per level, each 2^depth cells wider than the submap)
// outgrow memory. Rules between fields are in Validate() below. One field,
// one line:
// clang-format off
const ConfigField kFields[] = {
    // Scan preprocessing.
    {"min_range", &C::min_range, 0.0, 100.0, "metres; shorter returns are dropped"},
    {"max_range", &C::max_range, 0.1, 200.0, "metres; longer returns are dropped"},
    {"voxel_size", &C::voxel_size, 0.0, 1.0, "metres; matching points are thinned to one per cell of this size (0: off)"},
    // Grids and submaps.
    {"resolution", &C::resolution, 0.01, 1.0, "finest grid, metres per cell"},
    {"grid_levels", &C::grid_levels, 1, 8, "multi-resolution grids: resolution * 2^k, k < levels"},
    {"scans_per_submap", &C::scans_per_submap, 2, 10000, "insertions before a new submap starts (each gets 2x)"},
    {"hit_probability", &C::hit_probability, 0.5, 0.95, "submap cell update for a return (above 0.5)"},
    {"miss_probability", &C::miss_probability, 0.05, 0.5, "submap cell update for a beam passing through (below 0.5)"},
    // Motion filter.
    {"node_min_distance", &C::node_min_distance, 0.0, 10.0, "metres moved before a scan becomes a graph node"},
    {"node_min_angle_deg", &C::node_min_angle_deg, 0.0, 180.0, "degrees turned before a scan becomes a graph node"},
    {"node_max_time", &C::node_max_time, 0.0, 3600.0, "seconds after which a scan becomes a graph node anyway"},
    // Gauss-Newton scan matcher.
    {"matcher_iterations", &C::matcher_iterations, 1, 1000, "Gauss-Newton iterations per grid level"},
    {"matcher_translation_weight", &C::matcher_translation_weight, 0.0, 1e4, "prior pulling towards the odometry prediction"},
    {"matcher_rotation_weight", &C::matcher_rotation_weight, 0.0, 1e4, "prior pulling towards the predicted heading"},
    {"degenerate_weak_share", &C::degenerate_weak_share, 0.0, 0.5, "normals' scatter share below which an axis is degenerate (0: off)"},
    {"localizability_radius", &C::localizability_radius, 0.01, 5.0, "metres, neighbourhood of a scan point's normal"},
    {"degenerate_translation_sigma", &C::degenerate_translation_sigma, 1e-6, 1e4, "metres, node in submap along a degenerate axis"},
    // Real-time correlative search; scores are mean hit probabilities in [0, 1].
    {"correlative_min_score", &C::correlative_min_score, 0.0, 1.0, "below this match score the correlative search runs"},
    {"match_min_accept_score", &C::match_min_accept_score, 0.0, 1.0, "below this after the search, odometry is used"},
    {"correlative_large_motion", &C::correlative_large_motion, 0.0, 100.0, "metres between scans counted as large (search)"},
    {"correlative_large_rotation_deg", &C::correlative_large_rotation_deg, 0.0, 180.0, "degrees between scans counted as large"},
    {"correlative_linear_window", &C::correlative_linear_window, 0.0, 2.0, "+- metres searched"},
    {"correlative_angular_window_deg", &C::correlative_angular_window_deg, 0.0, 180.0, "+- degrees searched"},
    {"correlative_angular_step_deg", &C::correlative_angular_step_deg, 0.05, 10.0, "degrees between searched headings"},
    {"correlative_translation_cost_weight", &C::correlative_translation_cost_weight, 0.0, 1e3, "1/m^2; prefers candidates near the prediction"},
    {"correlative_rotation_cost_weight", &C::correlative_rotation_cost_weight, 0.0, 1e3, "1/rad^2; prefers headings near the prediction"},
    {"recovery_weak_axis_weight", &C::recovery_weak_axis_weight, 0.0, 1e3, "1/m^2; a recovery's move from the prediction along the scan's weak axis pays exp(-w d^2) in score (0: off)"},
    {"break_unmatched_distance", &C::break_unmatched_distance, 0.1, 1000.0, "metres odometry alone may carry the robot (no scan matched) before local tracking starts a fresh submap"},
    // Loop closure (branch and bound).
    {"loop_max_distance", &C::loop_max_distance, 0.0, 1000.0, "metres; submaps whose centre is nearer to the node are tried"},
    {"loop_linear_window", &C::loop_linear_window, 0.0, 20.0, "+- metres searched, at most"},
    {"loop_angular_window_deg", &C::loop_angular_window_deg, 0.0, 180.0, "+- degrees searched, at most"},
    {"loop_window_base", &C::loop_window_base, 0.0, 20.0, "+- metres searched right after a revisit"},
    {"loop_window_growth", &C::loop_window_growth, 0.0, 1.0, "window metres per metre travelled since a revisit"},
    {"loop_angular_window_base_deg", &C::loop_angular_window_base_deg, 0.0, 180.0, "+- degrees right after a revisit"},
    {"loop_angular_window_growth_deg", &C::loop_angular_window_growth_deg, 0.0, 180.0, "window degrees per metre since a revisit"},
    {"loop_old_submap_nodes", &C::loop_old_submap_nodes, 0, 1000000, "nodes between a submap and a node that make their closure a revisit"},
    {"loop_window_reset_jump", &C::loop_window_reset_jump, 0.0, 100.0, "metres a match moved a scan off its odometry prediction that widen the window fully"},
    {"loop_angular_step_range", &C::loop_angular_step_range, 1.0, 100.0, "metres; angular step = resolution / this range"},
    {"loop_branch_depth", &C::loop_branch_depth, 0, 8, "levels of the precomputed max grids"},
    {"loop_voxel_size", &C::loop_voxel_size, 0.0, 2.0, "metres; points for the search are thinned to this (0: off)"},
    {"loop_min_score", &C::loop_min_score, 0.0, 1.0, "mean hit probability of a verified match"},
    {"loop_every_n_nodes", &C::loop_every_n_nodes, 1, 1000000, "try closures for every n-th node"},
    {"loop_max_candidates", &C::loop_max_candidates, 0, 1000, "nearest finished submaps tried per node (0: no loop closure)"},
    {"loop_retry_after_failure", &C::loop_retry_after_failure, 0, 1000000, "nodes to wait before retrying a submap that failed"},
    {"loop_retry_after_success", &C::loop_retry_after_success, 0, 1000000, "nodes to wait before searching a submap that just closed again"},
    {"loop_from_degenerate_scans", &C::loop_from_degenerate_scans, 0, 1, "a node whose scan is degenerate searches for loop closures (true) or not (false)"},
    // Global loop closure by place signature.
    {"global_search_after_seconds", &C::global_search_after_seconds, 0.0, 1e9, "seconds without a closure before the global search runs"},
    {"global_search_every_n_nodes", &C::global_search_every_n_nodes, 1, 1000000, "at most one global verification per this many nodes"},
    {"global_min_age_seconds", &C::global_min_age_seconds, 0.0, 1e9, "candidate nodes are at least this much older"},
    {"global_max_descriptor_distance", &C::global_max_descriptor_distance, 0.0, 1.0, "place signatures farther apart are no candidates"},
    {"global_linear_window", &C::global_linear_window, 0.0, 20.0, "+- metres searched around the candidate node (full circle)"},
    {"global_min_score", &C::global_min_score, 0.0, 1.0, "mean hit probability of a verified global match"},
    {"global_confirm_within_nodes", &C::global_confirm_within_nodes, 1, 1000000, "nodes within which a second agreeing match must come"},
    {"global_confirm_separation", &C::global_confirm_separation, 0.0, 1000.0, "metres travelled between the two agreeing global matches"},
    {"global_agree_translation", &C::global_agree_translation, 0.0, 100.0, "metres the two matches' corrections may differ"},
    {"global_agree_rotation_deg", &C::global_agree_rotation_deg, 0.0, 180.0, "degrees the two matches' corrections may differ"},
    {"loop_verify_outlier_sigmas", &C::loop_verify_outlier_sigmas, 0.5, 100.0, "a confirmed global pair is rejected if, optimised with it, a constraint within this many sigmas goes beyond it (or the pair does)"},
    {"loop_verify_iterations", &C::loop_verify_iterations, 1, 1000, "optimisation iterations of that check"},
    // Pose graph, residuals in standard deviations.
    {"local_translation_sigma", &C::local_translation_sigma, 1e-6, 100.0, "metres, node in submap from local SLAM"},
    {"local_rotation_sigma", &C::local_rotation_sigma, 1e-6, 100.0, "radians"},
    {"odometry_translation_sigma", &C::odometry_translation_sigma, 1e-6, 100.0, "metres per consecutive node pair"},
    {"odometry_rotation_sigma", &C::odometry_rotation_sigma, 1e-6, 100.0, "radians per consecutive node pair"},
    {"odometry_translation_sigma_per_m", &C::odometry_translation_sigma_per_m, 0.0, 100.0, "metres added per metre between the nodes"},
    {"odometry_rotation_sigma_per_m", &C::odometry_rotation_sigma_per_m, 0.0, 100.0, "radians added per metre between the nodes"},
    {"odometry_huber_scale", &C::odometry_huber_scale, 0.0, 100.0, "standard deviations (0: no robust loss)"},
    {"loop_translation_sigma", &C::loop_translation_sigma, 1e-6, 100.0, "metres"},
    {"loop_rotation_sigma", &C::loop_rotation_sigma, 1e-6, 100.0, "radians"},
    {"loop_huber_scale", &C::loop_huber_scale, 0.0, 100.0, "standard deviations (0: no robust loss)"},
    {"optimize_every_n_nodes", &C::optimize_every_n_nodes, 1, 1000000, "nodes between optimisations during the run"},
    {"optimize_iterations", &C::optimize_iterations, 0, 10000, "Ceres iterations during the run"},
    {"final_optimize_iterations", &C::final_optimize_iterations, 0, 10000, "Ceres iterations at the end"},
    {"final_refinement_passes", &C::final_refinement_passes, 0, 10, "final scan-to-map refinement passes (0: off)"},
    {"density_sigma_cells", &C::density_sigma_cells, 0.25, 20.0, "Gaussian blur of the refinement's return density, cells"},
    {"density_normalise_radius", &C::density_normalise_radius, 0, 100, "cells over which the density is normalised to its maximum"},
    {"density_min_peak", &C::density_min_peak, 0.0, 1e6, "returns; a ridge of fewer (a passer-by) reads lower"},
    // Bounded memory.
    {"trim_fresh_submaps", &C::trim_fresh_submaps, 0, 1000, "newer submaps that make a finished submap's cell stale (0: never trim)"},
    {"trim_min_fresh_area", &C::trim_min_fresh_area, 0.0, 1e6, "square metres of fresh cells a submap needs to be kept"},
    {"trim_cell_size", &C::trim_cell_size, 0.01, 10.0, "metres, raster the trimmer counts coverage on"},
    // Localization on a frozen map.
    {"localization_field_sigma", &C::localization_field_sigma, 0.005, 1.0, "metres; fall-off of the likelihood field matched on a frozen map"},
    {"localization_min_score", &C::localization_min_score, 0.0, 1.0, "a scan matching worse rides on odometry"},
    {"localization_lost_after_scans", &C::localization_lost_after_scans, 1, 100000, "consecutive poor scans before the robot is lost"},
    {"relocalization_min_score", &C::relocalization_min_score, 0.0, 1.0, "score of a global relocalization over the whole map"},
    {"relocalization_confirm_scans", &C::relocalization_confirm_scans, 0, 100000, "scans that must match after a relocalization"},
    {"localization_particle_filter", &C::localization_particle_filter, 0, 1, "localize with seed 000's particle filter (1) instead of scan matching (0)"},
    // Sensor collation.
    {"collator_window", &C::collator_window, 0.0, 10.0, "seconds of sensor time a reading waits for the other channels (online engines; batch waits for odometry)"},
    // Final map.
    {"map_resolution", &C::map_resolution, 0.01, 1.0, "metres per cell of the written map"},
    {"map_log_odds_hit", &C::map_log_odds_hit, 0.01, 8.0, "log-odds added for a return"},
    {"map_log_odds_miss", &C::map_log_odds_miss, -8.0, 0.0, "log-odds added for a beam passing through"},
};
// clang-format on

static_assert(std::size(kFields) == AggregateFieldCount<SlamConfig>(),
              "every SlamConfig field needs one row in kFields (slam_config.cc)");

// Submaps grow to hold every return: with max_range / resolution capped, a
// submap's finest grid stays within about 4000 x 4000 cells.
constexpr double kMaxRangeCells = 2000.0;
// The coarsest matching grid: coarser than this cannot place a scan.
constexpr double kMaxCoarsestResolution = 2.0;

// Shortest text that reads back as the same double.
std::string Format(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

std::string Range(const ConfigField& f) { return "[" + Format(f.min) + ", " + Format(f.max) + "]"; }

}  // namespace

ConfigError::ConfigError(std::string field, std::string problem)
    : std::invalid_argument(field + ": " + problem),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

FieldType ConfigField::type() const {
  if (std::holds_alternative<int C::*>(member)) return FieldType::kInt;
  if (std::holds_alternative<bool C::*>(member)) return FieldType::kBool;
  return FieldType::kDouble;
}

double ConfigField::Get(const SlamConfig& config) const {
  return std::visit([&config](auto m) { return static_cast<double>(config.*m); }, member);
}

void ConfigField::Check(double value) const {
  if (!std::isfinite(value)) {
    throw ConfigError(name,
                      Format(value) + " is not a finite number (allowed: " + Range(*this) + ")");
  }
  if (type() == FieldType::kBool && value != 0.0 && value != 1.0) {
    throw ConfigError(name, Format(value) + " is not a boolean (0 or 1)");
  }
  if (type() == FieldType::kInt && std::floor(value) != value) {
    throw ConfigError(
        name, Format(value) + " is not a whole number (allowed: integers in " + Range(*this) + ")");
  }
  if (value < min || value > max) {
    throw ConfigError(name, Format(value) + " is outside the allowed range " + Range(*this));
  }
}

void ConfigField::Set(SlamConfig* config, double value) const {
  Check(value);
  // Check() bounds ints well inside int's range, so the casts are exact.
  std::visit(
      [config, value](auto m) {
        using T = std::remove_reference_t<decltype(config->*m)>;
        config->*m = std::is_same_v<T, bool> ? value != 0.0 : static_cast<T>(value);
      },
      member);
}

const std::vector<ConfigField>& SlamConfigFields() {
  static const std::vector<ConfigField> fields(std::begin(kFields), std::end(kFields));
  return fields;
}

const ConfigField& FieldNamed(const std::string& name) {
  std::vector<std::string> names;
  for (const ConfigField& f : kFields) {
    if (name == f.name) return f;
    names.emplace_back(f.name);
  }
  throw ConfigError(name, "unknown SLAM parameter" + DidYouMean(name, names));
}

void SetField(SlamConfig* config, const std::string& name, double value) {
  FieldNamed(name).Set(config, value);
}

void SlamConfig::Validate() const {
  for (const ConfigField& f : kFields) f.Check(f.Get(*this));

  // Rules between fields.
  if (!(min_range < max_range)) {
    throw ConfigError("min_range",
                      Format(min_range) + " must be below max_range (" + Format(max_range) + ")");
  }
  if (max_range / resolution > kMaxRangeCells) {
    throw ConfigError("max_range", Format(max_range) + " m is " + Format(max_range / resolution) +
                                       " cells of resolution " + Format(resolution) + "; at most " +
                                       Format(kMaxRangeCells) + " cells (max_range <= " +
                                       Format(kMaxRangeCells * resolution) +
                                       " m at this resolution) keeps a submap in memory");
  }
  const double coarsest = resolution * std::pow(2.0, grid_levels - 1);
  if (coarsest > kMaxCoarsestResolution) {
    const int allowed =
        1 + static_cast<int>(std::floor(std::log2(kMaxCoarsestResolution / resolution)));
    throw ConfigError("grid_levels",
                      std::to_string(grid_levels) + " makes the coarsest grid " + Format(coarsest) +
                          " m per cell; at most " + Format(kMaxCoarsestResolution) +
                          " m is allowed (grid_levels in [1, " + std::to_string(allowed) +
                          "] at resolution " + Format(resolution) + ")");
  }
  if (!(hit_probability > 0.5)) {
    throw ConfigError("hit_probability", Format(hit_probability) +
                                             " must be above 0.5 (a return must raise the odds)");
  }
  if (!(miss_probability < 0.5)) {
    throw ConfigError("miss_probability",
                      Format(miss_probability) + " must be below 0.5 (a pass must lower the odds)");
  }
  if (match_min_accept_score > correlative_min_score) {
    throw ConfigError("match_min_accept_score",
                      Format(match_min_accept_score) + " must not exceed correlative_min_score (" +
                          Format(correlative_min_score) +
                          "): a match good enough to skip the search must be accepted");
  }
}

}  // namespace classmate::slam
