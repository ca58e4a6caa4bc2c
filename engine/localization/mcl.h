#pragma once
// Seed 000's localizer, synchronous: odometry, scans and camera frames go
// in in stamp order; before each observation the particles move by the arc
// model for the odometry since the last one, then the observation weighs
// them. The observation model is chosen once:
//   kFused   — seed 000: the beam model U and the visual model V; a scan and
//              the frames since the last scan multiply (their logs add)
//              before the particles are resampled;
//   kLaser   — U alone (the seed's "before fusion");
//   kVisual  — V alone;
//   kAmcl    — ROS AMCL's equivalent: the likelihood field, laser only.
// The threaded runtime the console drives (ParticleLocalizer) wraps this; an
// experiment drives it directly, deterministically.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>

#include "engine/common/grid.h"
#include "engine/common/sensor_data.h"
#include "engine/localization/beam_model.h"
#include "engine/localization/global_seed.h"
#include "engine/localization/particle_filter.h"
#include "engine/localization/visual_model.h"
#include "engine/slam/odometry_model.h"

namespace classmate::localization {

enum class ObservationModel { kFused, kLaser, kVisual, kAmcl };
const char* ModelName(ObservationModel model);
/// "fused", "laser", "visual", "amcl"; false if unknown.
bool ModelByName(const std::string& name, ObservationModel* out);

struct MclConfig {
  ObservationModel model = ObservationModel::kFused;
  ParticleFilterConfig filter;
  SeedBeamParams beam;
  LikelihoodFieldParams field;
  VisualModelParams visual;
  FeatureOptions features;
  int beams = 60;  ///< per scan
  /// The spread around a pose the robot is told it is at (x, y m; theta rad).
  Eigen::Vector3d initial_sigma = Eigen::Vector3d(0.1, 0.1, 5.0 * M_PI / 180.0);
  int tracking_particles = 500;  ///< drawn around a given pose
  /// The belief is wrong, whatever augmented MCL's averages say (they only
  /// compare the filter with its own past, and a filter told a wrong pose
  /// has no good past): fewer than this share of a scan's returns lie
  /// within 3 delta (3 sigma of the likelihood field) of where the map puts
  /// them from the estimate, for `lost_after_scans` scans in a row. Then the
  /// filter localizes globally. Children crowding the laser take a share of
  /// the returns, never most of them for a second.
  double min_hit_share = 0.3;
  int lost_after_scans = 10;
  /// While localizing globally, every this many scans (the first at once) a
  /// share of the particles is drawn around where the scan alone fits the
  /// map best (global_seed.h); 0 turns the proposals off.
  int propose_every_scans = 20;
  double propose_share = 0.25;
};

struct MclStats {
  int scans = 0, frames = 0, resamplings = 0;
  int last_matches = 0;           ///< visual matches of the last frame
  double hit_share = 0.0;         ///< of the last scan's returns, at the estimate
  int lost_restarts = 0;          ///< global localizations the hit share started
  int proposals = 0;              ///< scan-matching proposals drawn while localizing globally
  double last_update_ms = 0.0;    ///< weighing + resampling, wall clock
  double last_features_ms = 0.0;  ///< ORB extraction of the last frame
};

class MonteCarloLocalizer {
 public:
  /// `landmarks` is needed for kFused and kVisual (else std::invalid_argument).
  MonteCarloLocalizer(std::shared_ptr<const OccupancyGrid> map, const MclConfig& config,
                      std::shared_ptr<const LandmarkMap> landmarks = nullptr,
                      const Eigen::Isometry3d& base_from_camera = Eigen::Isometry3d::Identity());

  /// The robot is at `map_from_base` (with the configured spread).
  void SetPose(const Rigid2& map_from_base);
  /// The robot's pose is unknown.
  void StartGlobal();
  /// At the next scan, a share of the particles is drawn around where that
  /// scan fits the map best within `linear` m and `angular` rad of the
  /// estimate: a start pose someone gave (a saved pose, a teacher's click)
  /// is checked against what the laser sees. The experiment, which starts
  /// its filters at the true pose, does not use it.
  void CheckPoseAtNextScan(double linear, double angular) { check_window_ = Eigen::Vector2d(linear, angular); }

  void AddOdometry(const OdometryReading& reading);
  /// Moves the particles by the odometry up to `stamp`, observing nothing.
  void AdvanceTo(double stamp) { PredictTo(stamp); }
  void AddScan(const LaserScan& scan, const Rigid2& base_from_laser);
  void AddFrame(const RgbdFrame& frame);
  /// A frame whose features are already extracted (an experiment shares them between filters).
  void AddFeatures(const FrameFeatures& features);

  PoseEstimate Estimate() const { return filter_.Estimate(); }
  /// odom_from_base at `stamp` from the odometry received (nullopt before any).
  std::optional<Rigid2> OdometryAt(double stamp) const { return odometry_.PoseAt(stamp); }
  const ParticleFilter& filter() const { return filter_; }
  const MclStats& stats() const { return stats_; }
  const MclConfig& config() const { return config_; }
  bool uses_laser() const { return config_.model != ObservationModel::kVisual; }
  bool uses_camera() const {
    return config_.model == ObservationModel::kFused || config_.model == ObservationModel::kVisual;
  }
  /// The landmarks the visual model matches against (0 without the camera).
  std::size_t landmarks() const { return visual_ ? visual_->map().size() : 0; }
  /// Where the camera sits on the base (identity without the camera).
  Eigen::Isometry3d base_from_camera() const {
    return visual_ ? visual_->base_from_camera() : Eigen::Isometry3d::Identity();
  }
  /// The camera has another mounting (the robot said so with a frame).
  void SetCameraMount(const Eigen::Isometry3d& base_from_camera) {
    if (visual_) visual_->SetBaseFromCamera(base_from_camera);
  }

 private:
  void PredictTo(double stamp);
  double HitShare(const BeamSet& beams, const Rigid2& map_from_laser) const;

  MclConfig config_;
  std::shared_ptr<const OccupancyGrid> map_;
  std::shared_ptr<const RangeField> field_;
  ParticleFilter filter_;
  SeedBeamModel beam_model_;
  LikelihoodFieldModel field_model_;
  std::optional<VisualModel> visual_;
  slam::OdometryBuffer odometry_;
  std::optional<double> last_stamp_;
  Rigid2 last_odom_;
  MclStats stats_;
  int poor_scans_ = 0;
  std::unique_ptr<GlobalSeed> seed_;  ///< built at the first global localization
  int exploring_scans_ = 0;
  std::optional<Eigen::Vector2d> check_window_;  ///< linear m, angular rad
};

}  // namespace classmate::localization
