#include "engine/eval/trajectory_error.h"

#include <algorithm>
#include <cmath>

namespace classmate::eval {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

double Rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x * x;
  return v.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(v.size()));
}

// Translation and rotation errors of estimate poses (mapped by `s`) against the truth.
void Errors(const std::vector<Rigid2>& estimate, const std::vector<Rigid2>& truth, const Rigid2& s,
            std::vector<double>* translation, std::vector<double>* rotation_deg) {
  translation->clear();
  rotation_deg->clear();
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Rigid2 e = s * estimate[i];
    translation->push_back(std::hypot(e.x - truth[i].x, e.y - truth[i].y));
    rotation_deg->push_back(std::abs(NormalizeAngle(e.theta - truth[i].theta)) * kDegrees);
  }
}

}  // namespace

ErrorStats Summarize(std::vector<double> errors) {
  ErrorStats s;
  if (errors.empty()) return s;
  std::sort(errors.begin(), errors.end());
  const std::size_t n = errors.size();
  double sum = 0.0;
  for (const double e : errors) sum += e;
  s.rmse = Rms(errors);
  s.mean = sum / static_cast<double>(n);
  s.median = n % 2 == 1 ? errors[n / 2] : 0.5 * (errors[n / 2 - 1] + errors[n / 2]);
  s.max = errors.back();
  return s;
}

std::optional<Rigid2> InterpolatePose(const std::vector<io::StampedPose>& reference, double stamp,
                                      double max_gap) {
  if (reference.empty() || stamp < reference.front().stamp || stamp > reference.back().stamp) return std::nullopt;
  const auto after = std::lower_bound(reference.begin(), reference.end(), stamp,
                                      [](const io::StampedPose& p, double t) { return p.stamp < t; });
  if (after->stamp == stamp) return after->pose;
  const io::StampedPose& a = *(after - 1);
  const io::StampedPose& b = *after;
  if (b.stamp - a.stamp > max_gap) return std::nullopt;
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  return Rigid2(a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                NormalizeAngle(a.pose.theta + f * NormalizeAngle(b.pose.theta - a.pose.theta)));
}

Rigid2 AlignRigid(const std::vector<Rigid2>& from, const std::vector<Rigid2>& to) {
  const std::size_t n = std::min(from.size(), to.size());
  if (n == 0) return Rigid2();
  Eigen::Vector2d mean_from = Eigen::Vector2d::Zero(), mean_to = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_from += from[i].translation();
    mean_to += to[i].translation();
  }
  mean_from /= static_cast<double>(n);
  mean_to /= static_cast<double>(n);
  // Umeyama's rotation in 2D: the angle of sum_i (a_i . b_i, a_i x b_i) over
  // the centred points a_i (from) and b_i (to).
  double dot = 0.0, cross = 0.0, spread = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = from[i].translation() - mean_from, b = to[i].translation() - mean_to;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
    spread += a.squaredNorm();
  }
  double angle = std::atan2(cross, dot);
  if (spread < 1e-12) {  // one position: the headings say how the frames turn
    double s = 0.0, c = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      s += std::sin(to[i].theta - from[i].theta);
      c += std::cos(to[i].theta - from[i].theta);
    }
    angle = std::atan2(s, c);
  }
  const Eigen::Vector2d t = mean_to - Rigid2(0.0, 0.0, angle) * mean_from;
  return Rigid2(t.x(), t.y(), angle);
}

TrajectoryError EvaluateTrajectory(const std::vector<io::StampedPose>& estimate,
                                   const std::vector<io::StampedPose>& ground_truth, const AteOptions& options) {
  TrajectoryError r;
  const Rigid2 anchor = options.anchor_at_start && !ground_truth.empty() ? ground_truth.front().pose.inverse() : Rigid2();
  std::vector<Rigid2> est, truth;
  for (const io::StampedPose& p : estimate) {
    const std::optional<Rigid2> t = InterpolatePose(ground_truth, p.stamp, options.max_gap);
    if (!t) {
      ++r.unmatched;
      continue;
    }
    est.push_back(p.pose);
    truth.push_back(anchor * *t);
  }
  r.matched = static_cast<int>(est.size());
  std::vector<double> translation, rotation;
  Errors(est, truth, Rigid2(), &translation, &rotation);
  r.translation_m = Summarize(translation);
  r.rotation_rmse_deg = Rms(rotation);
  r.alignment = AlignRigid(est, truth);
  Errors(est, truth, r.alignment, &translation, &rotation);
  r.aligned_translation_m = Summarize(translation);
  r.aligned_rotation_rmse_deg = Rms(rotation);
  return r;
}

}  // namespace classmate::eval
