#pragma once
// Every tunable of the 2D LiDAR SLAM engine, with the defaults used for all
// benchmark logs. The engine never parses files: the CLI reads `--config`
// YAML into this struct (cli/config_file.h; keys are the field names).
//
// The struct stays a plain struct with defaults; SlamConfigFields() (in
// slam_config.cc) is its table of fields: name, type, bounds and a line of
// documentation. Validate(), setting a field by name and listing the fields
// all read that table, so a new field is one line there (the build fails
// until it has one).

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace classmate::slam {

struct SlamConfig {
  // Scan preprocessing.
  double min_range = 0.1;   ///< metres; shorter returns are dropped
  double max_range = 30.0;  ///< metres; longer returns are dropped
  double voxel_size = 0.03; ///< matching points are thinned to one per cell of this size

  // Grids and submaps (seed 001, Algorithm 1 steps 1-2).
  double resolution = 0.05;           ///< finest grid, metres per cell
  int grid_levels = 2;                ///< multi-resolution grids: resolution * 2^k, k < levels
  int scans_per_submap = 90;          ///< insertions before a new submap starts (each gets 2x)
  double hit_probability = 0.55;
  double miss_probability = 0.49;

  // Motion filter: a scan becomes a graph node when the robot moved this much.
  double node_min_distance = 0.2;   ///< metres
  double node_min_angle_deg = 1.0;  ///< degrees
  double node_max_time = 5.0;       ///< seconds

  // Gauss-Newton / Levenberg-Marquardt scan matcher (seed 001 steps 14-20).
  int matcher_iterations = 20;
  double matcher_translation_weight = 0.5;  ///< prior pulling towards the odometry prediction
  double matcher_rotation_weight = 0.3;
  /// Degeneracy (localizability.h): when the scan's surface normals put less
  /// than this share of their scatter along some direction (two parallel
  /// walls and nothing across them), the match's translation along it is
  /// replaced by the prediction's, and its local constraint is weak along it
  /// (degenerate_translation_sigma). 0: off.
  double degenerate_weak_share = 0.005;
  double localizability_radius = 0.25;  ///< metres: neighbourhood of a point's normal
  /// metres, node in submap along the weak axis: "nothing known", far looser
  /// than the odometry chain across any corridor (the loop matcher snaps
  /// consistently to the grid along a corridor, so a few metres is not loose enough).
  double degenerate_translation_sigma = 100.0;

  // Real-time correlative search, run when the match is poor or the motion large.
  // Scores are mean interpolated hit probabilities in [0, 1].
  double correlative_min_score = 0.40;      ///< below this score we search
  double match_min_accept_score = 0.38;     ///< below this after the search, odometry is used
  double correlative_large_motion = 0.3;    ///< metres between scans counted as large
  double correlative_large_rotation_deg = 10.0;
  double correlative_linear_window = 0.4;   ///< +- metres
  double correlative_angular_window_deg = 15.0;
  double correlative_angular_step_deg = 0.5;
  double correlative_translation_cost_weight = 0.1;  ///< see SearchWindow
  double correlative_rotation_cost_weight = 0.1;
  /// 1/m^2: a recovery's move away from the prediction along the scan's
  /// weak axis must pay exp(-weight d^2) in score (HoldWeakAxisToPrior). 0: off.
  double recovery_weak_axis_weight = 1.0;

  /// Metres odometry alone may carry the robot (no scan matched: the laser
  /// dark or seeing too little) before local tracking breaks: the next node
  /// starts a fresh submap and its segment hangs on odometry until a
  /// confirmed, verified loop closure attaches it.
  double break_unmatched_distance = 2.0;

  // Loop closure (branch-and-bound correlative matcher, Hess et al. 2016).
  double loop_max_distance = 12.0;          ///< submaps whose origin is nearer to the node are tried
  double loop_linear_window = 4.0;          ///< +- metres, at most
  double loop_angular_window_deg = 25.0;    ///< +- degrees, at most
  // The window grows with the distance travelled since the last closure
  // with an old submap (a revisit), as drift does; a small one keeps a maze
  // or a row of alike rooms from closing onto the neighbouring corridor.
  double loop_window_base = 0.5;            ///< metres right after a revisit
  double loop_window_growth = 0.04;         ///< metres per metre travelled
  double loop_angular_window_base_deg = 5.0;
  double loop_angular_window_growth_deg = 0.4;  ///< degrees per metre travelled
  int loop_old_submap_nodes = 180;          ///< a submap this many nodes old is a revisit
  /// A match this far from the odometry prediction (a glitch, a doubtful
  /// match) may have left drift no growth model covers: the window is the
  /// widest until the next revisit.
  double loop_window_reset_jump = 0.1;      ///< metres
  double loop_angular_step_range = 10.0;    ///< angular step = resolution / this range
  int loop_branch_depth = 6;
  double loop_voxel_size = 0.1;             ///< points for the search are thinned to this
  double loop_min_score = 0.60;             ///< mean hit probability of the verified match
  int loop_every_n_nodes = 1;               ///< try closures for every n-th node
  int loop_max_candidates = 5;              ///< nearest finished submaps tried per node
  int loop_retry_after_failure = 8;         ///< nodes to wait before retrying a submap that failed
  int loop_retry_after_success = 0;         ///< nodes to wait before searching a submap that just closed again
  /// A node whose scan is degenerate (localizability.h: a bare corridor)
  /// searches for loop closures too (true) or not (false). Its match against an old
  /// submap holds it only across the corridor and in heading, which local
  /// SLAM's own walls already do, and in the laser-degenerate corridor world
  /// such closures moved the trajectory along it: 6.0 cm ATE with them,
  /// 2.9 cm without; with the corridor at 7 degrees to the grid 22.9 against
  /// 1.5 cm (docs/benchmarks.md). Nodes that see the corridor's end, or
  /// anything across it, close its loops.
  bool loop_from_degenerate_scans = false;

  // Global loop closure: when no loop has closed for a while, the node's
  // place signature (ScanDescriptor) is compared with every older node's and
  // the best match is searched over the whole circle around that node; two
  // agreeing matches close the loop however far the map has drifted.
  double global_search_after_seconds = 20.0;  ///< since the last closure (sensor time)
  int global_search_every_n_nodes = 5;        ///< at most one verification per this many nodes
  double global_min_age_seconds = 60.0;       ///< candidate nodes at least this much older
  double global_max_descriptor_distance = 0.15;
  double global_linear_window = 2.0;          ///< +- metres around the candidate node
  double global_min_score = 0.62;             ///< verified match
  int global_confirm_within_nodes = 40;       ///< a second agreeing match must come within this many nodes
  double global_confirm_separation = 1.0;     ///< metres travelled between the two (one view repeated is no confirmation)
  double global_agree_translation = 0.5;      ///< metres between the two matches' corrections
  double global_agree_rotation_deg = 5.0;
  /// A confirmed pair enters the graph only if, optimised with it for
  /// loop_verify_iterations, no constraint within this many standard
  /// deviations before is beyond it after, and the pair is within it.
  double loop_verify_outlier_sigmas = 3.0;
  int loop_verify_iterations = 50;

  // Pose graph (seed 001 step 12), residuals in units of one standard deviation.
  double local_translation_sigma = 0.02;    ///< metres, node-in-submap from local SLAM
  double local_rotation_sigma = 0.005;      ///< radians
  double odometry_translation_sigma = 0.1;  ///< metres per consecutive node pair
  double odometry_rotation_sigma = 0.05;
  /// Odometry's error grows with the distance driven (seed 000's motion
  /// model): the sigmas above grow by these per metre between the two nodes,
  /// so that odometry across a long gap without scans is not held stiff.
  double odometry_translation_sigma_per_m = 0.1;
  double odometry_rotation_sigma_per_m = 0.05;  ///< radians per metre
  double odometry_huber_scale = 3.0;        ///< odometry glitches (jumps, stale readings): robust loss
  double loop_translation_sigma = 0.02;
  double loop_rotation_sigma = 0.005;
  double loop_huber_scale = 2.0;            ///< in standard deviations
  int optimize_every_n_nodes = 80;
  int optimize_iterations = 10;
  int final_optimize_iterations = 50;
  /// Passes of the final scan-to-map refinement against the map of all nodes
  /// at their optimised poses (seed 001 steps 14-20 after step 12); 0 = off.
  int final_refinement_passes = 1;
  /// The refinement matches against the density of all returns, blurred by a
  /// Gaussian of this many cells and normalised to its maximum within
  /// `density_normalise_radius` cells (BuildHitDensityGrid).
  double density_sigma_cells = 1.0;
  int density_normalise_radius = 2;
  double density_min_peak = 10.0;  ///< returns; a ridge of fewer (a passer-by) reads lower

  // Bounded memory (Cartographer's overlapping-submaps trimmer): a finished
  // submap whose cells are, but for `trim_min_fresh_area`, all covered by
  // `trim_fresh_submaps` newer submaps is removed with the nodes only it
  // holds, so that revisits do not grow the map (0: keep everything).
  int trim_fresh_submaps = 6;
  double trim_min_fresh_area = 1.0;  ///< square metres
  double trim_cell_size = 0.2;       ///< metres, raster the coverage is counted on

  // Localization on a frozen map (MapLocalizer).
  double localization_field_sigma = 0.05;   ///< metres; the frozen map is matched as a likelihood field
  double localization_min_score = 0.35;     ///< a scan matching worse rides on odometry
  int localization_lost_after_scans = 10;   ///< consecutive poor scans before the robot is lost
  double relocalization_min_score = 0.60;   ///< global relocalization over the whole map
  int relocalization_confirm_scans = 5;     ///< scans that must then match before it is trusted
  /// The console's localization mode with seed 000's particle filter
  /// (localization::ParticleLocalizer, beam model U) instead of MapLocalizer.
  bool localization_particle_filter = false;

  // Sensor collation (sensor time, seconds): in the online engines a reading
  // waits at most this long for the other channels before it is processed
  // (a scan in a longer odometry pause is extrapolated). The batch engine
  // (Slam2D) waits for odometry without a bound. 1 s: a robot's odometry
  // comes at 20-100 Hz, so scans wait only while it stalls; the Freiburg
  // logs' odometry pauses for 0.3-3 s thousands of times, and with 0.3 s the
  // scans in those pauses were extrapolated (online intel 0.0241 m, with
  // 1 s 0.0225 m; aces and mit-csail unchanged).
  double collator_window = 1.0;

  // Final map (log-odds occupancy grid).
  double map_resolution = 0.05;
  double map_log_odds_hit = 0.85;
  double map_log_odds_miss = -0.4;

  /// Checks every field against its bounds in SlamConfigFields() (NaN and
  /// infinities are out of bounds) and the rules between fields (e.g.
  /// min_range < max_range). Slam2D's constructor calls it.
  /// @throws ConfigError naming the first offending field, its value and what is allowed.
  void Validate() const;
};

/// A SlamConfig that cannot be used. what() reads "FIELD: problem", e.g.
/// "grid_levels: 40 is outside the allowed range [1, 8]".
class ConfigError : public std::invalid_argument {
 public:
  ConfigError(std::string field, std::string problem);
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }  ///< what() without "FIELD: "

 private:
  std::string field_;
  std::string problem_;
};

enum class FieldType { kInt, kDouble, kBool };

/// One row of the field table.
struct ConfigField {
  const char* name;
  std::variant<int SlamConfig::*, double SlamConfig::*, bool SlamConfig::*> member;
  double min;  ///< inclusive; a bool's bounds are [0, 1]
  double max;  ///< inclusive
  const char* doc;

  FieldType type() const;
  /// The field's value; a bool reads 0 or 1.
  double Get(const SlamConfig& config) const;
  /// @throws ConfigError when `value` is not finite, not whole for an int
  /// field, not 0 or 1 for a bool field, or outside [min, max].
  void Set(SlamConfig* config, double value) const;
  /// The same checks as Set, without setting.
  void Check(double value) const;
};

/// Every field of SlamConfig, in declaration order.
const std::vector<ConfigField>& SlamConfigFields();

/// The field called `name`.
/// @throws ConfigError when there is none (suggesting the nearest name).
const ConfigField& FieldNamed(const std::string& name);

/// FieldNamed(name).Set(config, value).
void SetField(SlamConfig* config, const std::string& name, double value);

}  // namespace classmate::slam
