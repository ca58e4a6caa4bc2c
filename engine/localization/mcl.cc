#include "engine/localization/mcl.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace classmate::localization {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::shared_ptr<const RangeField> FieldOf(const std::shared_ptr<const OccupancyGrid>& map) {
  if (!map || map->empty()) throw std::invalid_argument("MonteCarloLocalizer: the map is empty");
  return std::make_shared<const RangeField>(*map);
}

}  // namespace

const char* ModelName(ObservationModel model) {
  switch (model) {
    case ObservationModel::kFused:
      return "fused";
    case ObservationModel::kLaser:
      return "laser";
    case ObservationModel::kVisual:
      return "visual";
    case ObservationModel::kAmcl:
      return "amcl";
  }
  return "?";
}

bool ModelByName(const std::string& name, ObservationModel* out) {
  for (ObservationModel m : {ObservationModel::kFused, ObservationModel::kLaser,
                             ObservationModel::kVisual, ObservationModel::kAmcl}) {
    if (name == ModelName(m)) return *out = m, true;
  }
  return false;
}

MonteCarloLocalizer::MonteCarloLocalizer(std::shared_ptr<const OccupancyGrid> map,
                                         const MclConfig& config,
                                         std::shared_ptr<const LandmarkMap> landmarks,
                                         const Eigen::Isometry3d& base_from_camera)
    : config_(config),
      map_(std::move(map)),
      field_(FieldOf(map_)),
      filter_(field_, config.filter),
      beam_model_(config.beam),
      field_model_(config.field) {
  if (config_.beams < 1 || config_.tracking_particles < 1)
    throw std::invalid_argument("MonteCarloLocalizer: bad configuration");
  if (uses_camera()) {
    if (!landmarks || landmarks->size() == 0) {
      throw std::invalid_argument(std::string("MonteCarloLocalizer: the ") +
                                  ModelName(config_.model) + " model needs a landmark map");
    }
    visual_.emplace(std::move(landmarks), base_from_camera, config_.visual);
  }
  filter_.InitializeGlobal();
}

void MonteCarloLocalizer::SetPose(const Rigid2& map_from_base) {
  filter_.InitializeAt(map_from_base, config_.initial_sigma, config_.tracking_particles);
}

void MonteCarloLocalizer::StartGlobal() { filter_.InitializeGlobal(); }

void MonteCarloLocalizer::AddOdometry(const OdometryReading& reading) { odometry_.Add(reading); }

void MonteCarloLocalizer::PredictTo(double stamp) {
  const std::optional<Rigid2> odom = odometry_.PoseAt(stamp);
  if (!odom) return;  // no odometry yet: the particles stay
  if (last_stamp_ && stamp > *last_stamp_)
    filter_.Predict(last_odom_.inverse() * *odom, stamp - *last_stamp_);
  if (!last_stamp_ || stamp > *last_stamp_) {
    last_stamp_ = stamp;
    last_odom_ = *odom;
  }
}

void MonteCarloLocalizer::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  ++stats_.scans;
  PredictTo(scan.stamp);
  if (!uses_laser()) return;
  const Clock::time_point start = Clock::now();
  const BeamSet beams = SelectBeams(scan, config_.beams);
  if (filter_.exploring() && config_.propose_every_scans > 0) {
    if (exploring_scans_++ % config_.propose_every_scans == 0) {
      if (!seed_) seed_ = std::make_unique<GlobalSeed>(*map_);
      if (const std::optional<Rigid2> proposal = seed_->Search(scan, base_from_laser)) {
        filter_.Propose(*proposal, Eigen::Vector3d(0.1, 0.1, 3.0 * M_PI / 180.0), config_.propose_share);
        ++stats_.proposals;
      }
    }
  } else {
    exploring_scans_ = 0;
  }
  if (check_window_ && !filter_.exploring()) {
    if (!seed_) seed_ = std::make_unique<GlobalSeed>(*map_);
    const std::optional<Rigid2> proposal =
        seed_->SearchNear(scan, base_from_laser, filter_.Estimate().pose, check_window_->x(), check_window_->y());
    if (proposal) {
      filter_.Propose(*proposal, Eigen::Vector3d(0.1, 0.1, 3.0 * M_PI / 180.0), 0.5);
      ++stats_.proposals;
    }
  }
  check_window_.reset();
  if (!beams.empty()) {
    if (config_.model == ObservationModel::kAmcl) {
      filter_.Weigh(
          [&](const Rigid2& p) {
            return field_model_.LogLikelihood(*field_, p * base_from_laser, beams);
          },
          static_cast<double>(beams.ranges.size()));
    } else {
      const std::vector<double> prepared = beam_model_.Prepare(beams);
      filter_.Weigh(
          [&](const Rigid2& p) {
            return beam_model_.LogLikelihood(*field_, p * base_from_laser, beams, prepared);
          },
          static_cast<double>(beams.ranges.size()));
    }
  }
  if (filter_.Resample()) ++stats_.resamplings;
  if (!beams.empty() && !filter_.exploring()) {
    stats_.hit_share = HitShare(beams, filter_.Estimate().pose * base_from_laser);
    poor_scans_ = stats_.hit_share < config_.min_hit_share ? poor_scans_ + 1 : 0;
    if (poor_scans_ >= config_.lost_after_scans) {
      poor_scans_ = 0;
      ++stats_.lost_restarts;
      filter_.RestartGlobal();
    }
  }
  stats_.last_update_ms = MsSince(start);
}

double MonteCarloLocalizer::HitShare(const BeamSet& beams, const Rigid2& map_from_laser) const {
  const Eigen::Vector2d origin(map_from_laser.x, map_from_laser.y);
  const double c = std::cos(map_from_laser.theta), s = std::sin(map_from_laser.theta);
  const bool field = config_.model == ObservationModel::kAmcl;
  const double tolerance = 3.0 * (field ? config_.field.sigma : config_.beam.delta);
  int returns = 0, hits = 0;
  for (std::size_t i = 0; i < beams.ranges.size(); ++i) {
    const double z = beams.ranges[i];
    if (z >= beams.z_max) continue;
    ++returns;
    const Eigen::Vector2d& d = beams.directions[i];
    const Eigen::Vector2d dir(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    const double off = field ? field_->Distance(origin + z * dir, 1e9f)
                             : std::abs(z - field_->ExpectedRange(origin, dir, beams.z_max));
    hits += off <= tolerance;
  }
  return returns == 0 ? 1.0 : static_cast<double>(hits) / returns;
}

void MonteCarloLocalizer::AddFrame(const RgbdFrame& frame) {
  if (!uses_camera()) return;
  const Clock::time_point start = Clock::now();
  const FrameFeatures features = ExtractFeatures(frame, config_.features);
  stats_.last_features_ms = MsSince(start);
  AddFeatures(features);
}

void MonteCarloLocalizer::AddFeatures(const FrameFeatures& features) {
  if (!uses_camera()) return;
  ++stats_.frames;
  PredictTo(features.stamp);
  const Clock::time_point start = Clock::now();
  const PoseEstimate estimate = filter_.Estimate();
  // Fused, the laser localizes globally and the camera joins once the
  // belief has one mode: its matches are then guided by it.
  const bool guided = estimate.converged;
  if (!guided && config_.model == ObservationModel::kFused) return;
  const std::vector<VisualMatch> matches =
      visual_->Match(features, guided ? std::optional<Rigid2>(estimate.pose) : std::nullopt);
  stats_.last_matches = static_cast<int>(matches.size());
  if (!matches.empty()) {
    filter_.Weigh(
        [&](const Rigid2& p) {
          return visual_->LogLikelihood(p, matches, features.intrinsics, guided);
        },
        static_cast<double>(matches.size()), config_.model == ObservationModel::kVisual);
  }
  // Fused: the frame's weights wait for the next scan's, and the product is resampled then.
  if (config_.model == ObservationModel::kVisual && filter_.Resample()) ++stats_.resamplings;
  stats_.last_update_ms = MsSince(start);
}

}  // namespace classmate::localization
