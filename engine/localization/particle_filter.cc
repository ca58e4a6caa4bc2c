#include "engine/localization/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace classmate::localization {
namespace {

double LogSumExp(const std::vector<double>& v) {
  double top = -std::numeric_limits<double>::infinity();
  for (double x : v) top = std::max(top, x);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double x : v) sum += std::exp(x - top);
  return top + std::log(sum);
}

std::uint64_t BinKey(const Rigid2& p, double size, double angle) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x / size));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y / size));
  const auto it = static_cast<std::int64_t>(std::floor((p.theta + M_PI) / angle));
  return (static_cast<std::uint64_t>(ix & 0x1fffff) << 43) |
         (static_cast<std::uint64_t>(iy & 0x1fffff) << 22) |
         static_cast<std::uint64_t>(it & 0x3fffff);
}

}  // namespace

ParticleFilter::ParticleFilter(std::shared_ptr<const RangeField> field,
                               const ParticleFilterConfig& config)
    : field_(std::move(field)), config_(config), rng_(config.seed) {
  if (!field_) throw std::invalid_argument("ParticleFilter: no map");
  if (config_.min_particles < 1 || config_.max_particles < config_.min_particles ||
      config_.global_particles < 1 || !(config_.kld_epsilon > 0.0) || !(config_.bin_size > 0.0) ||
      !(config_.bin_angle > 0.0) ||
      !(config_.alpha_slow >= 0.0 && config_.alpha_slow < config_.alpha_fast &&
        config_.alpha_fast <= 1.0)) {
    throw std::invalid_argument("ParticleFilter: bad configuration");
  }
  free_cells_ = field_->FreeCells(config_.free_clearance);
  if (free_cells_.empty()) free_cells_ = field_->FreeCells(0.0);
  if (free_cells_.empty())
    throw std::invalid_argument("ParticleFilter: the map has no known-free cell");
}

Rigid2 ParticleFilter::RandomFreePose() {
  std::uniform_int_distribution<std::size_t> cell(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5), heading(-M_PI, M_PI);
  const Eigen::Vector2d c = free_cells_[cell(rng_)];
  const double r = field_->limits().resolution;
  return {c.x() + r * jitter(rng_), c.y() + r * jitter(rng_), heading(rng_)};
}

void ParticleFilter::InitializeAt(const Rigid2& mean, const Eigen::Vector3d& sigma, int count) {
  const int n = count > 0 ? count : config_.max_particles;
  std::normal_distribution<double> unit(0.0, 1.0);
  particles_.assign(static_cast<std::size_t>(n), Particle{});
  for (Particle& p : particles_) {
    p.pose = {mean.x + sigma.x() * unit(rng_), mean.y + sigma.y() * unit(rng_),
              NormalizeAngle(mean.theta + sigma.z() * unit(rng_))};
    p.log_weight = -std::log(static_cast<double>(n));
  }
  w_slow_ = w_fast_ = 0.0;
  low_updates_ = 0;
  exploring_ = false;
}

void ParticleFilter::InitializeGlobal() {
  const int n = config_.global_particles;
  particles_.assign(static_cast<std::size_t>(n), Particle{});
  for (Particle& p : particles_) {
    p.pose = RandomFreePose();
    p.log_weight = -std::log(static_cast<double>(n));
  }
  w_slow_ = w_fast_ = 0.0;
  low_updates_ = 0;
  exploring_ = true;
}

void ParticleFilter::Propose(const Rigid2& pose, const Eigen::Vector3d& sigma, double share) {
  if (particles_.empty() || !(share > 0.0)) return;
  const auto stride = static_cast<std::size_t>(std::max(1.0, std::round(1.0 / std::min(share, 1.0))));
  const double w = -std::log(static_cast<double>(particles_.size()));
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < particles_.size(); i += stride) {
    particles_[i].pose = {pose.x + sigma.x() * unit(rng_), pose.y + sigma.y() * unit(rng_),
                          NormalizeAngle(pose.theta + sigma.z() * unit(rng_))};
    particles_[i].log_weight = w;
  }
  Normalize();
}

void ParticleFilter::Predict(const Rigid2& a_from_b, double dt) {
  for (Particle& p : particles_)
    p.pose = SampleArcMotion(p.pose, a_from_b, dt, config_.motion, &rng_);
}

void ParticleFilter::Normalize() {
  std::vector<double> w(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) w[i] = particles_[i].log_weight;
  const double total = LogSumExp(w);
  if (!std::isfinite(total)) {
    // Every particle impossible: start the weights over rather than divide by zero.
    for (Particle& p : particles_) p.log_weight = -std::log(static_cast<double>(particles_.size()));
    return;
  }
  for (Particle& p : particles_) p.log_weight -= total;
}

void ParticleFilter::Weigh(const LogLikelihood& log_likelihood, double units, bool track_average) {
  if (particles_.empty()) return;
  std::vector<double> joint(particles_.size());
  const double scale = exploring_ ? config_.global_tempering : 1.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double ll = scale * log_likelihood(particles_[i].pose);
    joint[i] = particles_[i].log_weight + ll;  // weights are normalised
    particles_[i].log_weight = joint[i];
  }
  const double log_average = LogSumExp(joint);  // log sum_i w_i L_i
  if (track_average && std::isfinite(log_average) && units > 0.0) {
    pending_log_average_ += log_average;
    pending_units_ += units;
  }
  Normalize();
}

int ParticleFilter::KldCount(int bins) const {
  if (bins <= 1) return config_.min_particles;
  const double k = bins - 1;
  const double a = 2.0 / (9.0 * k);
  const double b = 1.0 - a + std::sqrt(a) * config_.kld_z;
  const double n = k / (2.0 * config_.kld_epsilon) * b * b * b;
  return std::clamp(static_cast<int>(std::ceil(n)), config_.min_particles, config_.max_particles);
}

bool ParticleFilter::Resample() {
  if (particles_.empty()) return false;
  double random_share = 0.0;
  if (pending_units_ > 0.0) {
    const double average = std::exp(pending_log_average_ / pending_units_);
    pending_log_average_ = pending_units_ = 0.0;
    if (w_slow_ <= 0.0) {
      w_slow_ = w_fast_ = average;
    } else {
      w_slow_ += config_.alpha_slow * (average - w_slow_);
      w_fast_ += config_.alpha_fast * (average - w_fast_);
    }
    const double ratio = LikelihoodRatio();
    random_share = std::max(0.0, 1.0 - ratio / config_.random_ratio);
    low_updates_ = ratio < config_.reset_ratio ? low_updates_ + 1 : 0;
    if (low_updates_ >= config_.reset_after) {
      RestartGlobal();
      return true;
    }
  }
  double sum_sq = 0.0;
  for (const Particle& p : particles_) sum_sq += std::exp(2.0 * p.log_weight);
  const double ess = 1.0 / sum_sq;
  if (ess >= config_.resample_threshold * static_cast<double>(particles_.size()) &&
      random_share <= 0.0)
    return false;

  std::vector<double> cdf(particles_.size());
  double acc = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    cdf[i] = acc += std::exp(particles_[i].log_weight);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Particle> next;
  next.reserve(static_cast<std::size_t>(config_.max_particles));
  std::unordered_set<std::uint64_t> bins;
  const int floor = exploring_ ? std::max(config_.min_particles, config_.global_min_particles)
                               : config_.min_particles;
  int target = floor;
  while (static_cast<int>(next.size()) < std::max(target, floor) &&
         static_cast<int>(next.size()) < std::max(floor, config_.max_particles)) {
    Particle p;
    if (unit(rng_) < random_share) {
      p.pose = RandomFreePose();
    } else {
      const double u = unit(rng_) * acc;
      const std::size_t i = std::min<std::size_t>(
          static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()),
          particles_.size() - 1);
      p.pose = particles_[i].pose;
    }
    next.push_back(p);
    if (bins.insert(BinKey(p.pose, config_.bin_size, config_.bin_angle)).second) {
      target = KldCount(static_cast<int>(bins.size()));
    }
  }
  const double w = -std::log(static_cast<double>(next.size()));
  for (Particle& p : next) p.log_weight = w;
  particles_ = std::move(next);
  if (exploring_ && Estimate().converged) exploring_ = false;
  return true;
}

PoseEstimate ParticleFilter::Estimate() const {
  PoseEstimate e;
  e.particles = static_cast<int>(particles_.size());
  if (particles_.empty()) return e;
  // The heaviest cell of a coarse histogram, then two mean-shift steps on
  // the particles near it.
  std::unordered_map<std::uint64_t, std::pair<double, std::size_t>> cells;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    auto& c = cells[BinKey(particles_[i].pose, config_.mode_radius, config_.mode_angle)];
    c.first += std::exp(particles_[i].log_weight);
    c.second = i;
  }
  const auto heaviest = std::max_element(
      cells.begin(), cells.end(),
      [](const auto& a, const auto& b) { return a.second.first < b.second.first; });
  if (heaviest == cells.end()) return e;
  Rigid2 centre = particles_[heaviest->second.second].pose;
  double share = 0.0;
  for (int step = 0; step < 3; ++step) {
    double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
    for (const Particle& p : particles_) {
      if (std::hypot(p.pose.x - centre.x, p.pose.y - centre.y) > config_.mode_radius ||
          std::abs(NormalizeAngle(p.pose.theta - centre.theta)) > config_.mode_angle) {
        continue;
      }
      const double w = std::exp(p.log_weight);
      sw += w, sx += w * p.pose.x, sy += w * p.pose.y;
      sc += w * std::cos(p.pose.theta), ss += w * std::sin(p.pose.theta);
    }
    if (!(sw > 0.0)) break;
    centre = {sx / sw, sy / sw, std::atan2(ss, sc)};
    share = sw;
  }
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double sw = 0.0;
  for (const Particle& p : particles_) {
    const Eigen::Vector3d d(p.pose.x - centre.x, p.pose.y - centre.y,
                            NormalizeAngle(p.pose.theta - centre.theta));
    if (d.head<2>().norm() > config_.mode_radius || std::abs(d.z()) > config_.mode_angle) continue;
    const double w = std::exp(p.log_weight);
    cov += w * d * d.transpose();
    sw += w;
  }
  if (sw > 0.0) cov /= sw;
  e.pose = centre;
  e.covariance = cov;
  e.confidence = std::min(1.0, share);
  // The larger eigenvalue of the position block, in closed form.
  const double a = cov(0, 0), b = cov(0, 1), d = cov(1, 1);
  const double spread = std::sqrt(std::max(0.0, 0.5 * (a + d) + std::hypot(0.5 * (a - d), b)));
  e.converged = e.confidence >= config_.converged_share && spread <= config_.converged_sigma;
  return e;
}

}  // namespace classmate::localization
