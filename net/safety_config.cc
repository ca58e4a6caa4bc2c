#include "net/safety_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace classmate::net {
namespace {

void Require(bool ok, const std::string& what, const std::string& field, double value) {
  if (ok) return;
  throw std::invalid_argument(what + ": " + field + " out of range (" + std::to_string(value) + ")");
}

void Positive(const std::string& what, const std::string& field, double value) {
  Require(std::isfinite(value) && value > 0.0, what, field, value);
}

void NonNegative(const std::string& what, const std::string& field, double value) {
  Require(std::isfinite(value) && value >= 0.0, what, field, value);
}

void ValidateFootprint(const std::string& what, const std::vector<Eigen::Vector2d>& footprint) {
  if (footprint.size() < 3 || footprint.size() > 64) {
    throw std::invalid_argument(what + ": footprint needs 3 to 64 points, has " +
                                std::to_string(footprint.size()));
  }
  for (const auto& p : footprint) {
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 5.0) {
      throw std::invalid_argument(what + ": footprint point not finite or beyond 5 m");
    }
  }
  const FootprintBox box = BoundingBox(footprint);
  if (!(box.front > 0.0 && box.back > 0.0 && box.half_width > 0.0)) {
    throw std::invalid_argument(what + ": the footprint must surround base_link");
  }
}

}  // namespace

std::vector<Eigen::Vector2d> SquareFootprint(double half) {
  return {{half, half}, {-half, half}, {-half, -half}, {half, -half}};
}

std::vector<Eigen::Vector2d> DiscFootprint(double radius) {
  // Vertices half a step off the axes, at the circumradius: the edges at
  // 0, 90, 180 and 270 degrees touch the circle, so the box is +-radius.
  constexpr int kSides = 16;
  const double step = 2.0 * M_PI / kSides;
  const double circumradius = radius / std::cos(step / 2.0);
  std::vector<Eigen::Vector2d> polygon;
  for (int i = 0; i < kSides; ++i) {
    const double a = (i + 0.5) * step;
    polygon.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
  }
  return polygon;
}

FootprintBox BoundingBox(const std::vector<Eigen::Vector2d>& polygon) {
  FootprintBox box{-1e9, -1e9, 0.0};
  for (const auto& p : polygon) {
    box.front = std::max(box.front, p.x());
    box.back = std::max(box.back, -p.x());
    box.half_width = std::max(box.half_width, std::abs(p.y()));
  }
  return box;
}

void Validate(const SafetyConfig& c) {
  const std::string what = "safety configuration";
  Positive(what, "watchdog_timeout", c.watchdog_timeout);
  Positive(what, "max_command_ttl", c.max_command_ttl);
  Positive(what, "max_linear", c.max_linear);
  Positive(what, "max_angular", c.max_angular);
  Positive(what, "max_linear_acceleration", c.max_linear_acceleration);
  Positive(what, "max_angular_acceleration", c.max_angular_acceleration);
  Positive(what, "brake_deceleration", c.brake_deceleration);
  Positive(what, "brake_angular_deceleration", c.brake_angular_deceleration);
  Positive(what, "base_deceleration", c.base_deceleration);
  ValidateFootprint(what, c.footprint);
  NonNegative(what, "corridor_side_margin", c.corridor_side_margin);
  NonNegative(what, "stop_margin", c.stop_margin);
  NonNegative(what, "reaction_time", c.reaction_time);
  Positive(what, "scan_max_age", c.scan_max_age);
  Positive(what, "control_period", c.control_period);
  NonNegative(what, "neighbour_gap", c.neighbour_gap);
  Require(c.confirm_scans >= 1 && c.confirm_scans <= 10, what, "confirm_scans",
          static_cast<double>(c.confirm_scans));
  NonNegative(what, "persistence_gap", c.persistence_gap);
  NonNegative(what, "max_thin_obstacle_speed", c.max_thin_obstacle_speed);
  Require(std::isfinite(c.motion_lag) && c.motion_lag >= 0.0 && c.motion_lag <= 1.0, what, "motion_lag",
          c.motion_lag);
}

void Validate(const BaseDescription& b) {
  const std::string what = "base description";
  ValidateFootprint(what, b.footprint);
  Positive(what, "max_linear_speed", b.max_linear_speed);
  Positive(what, "max_angular_speed", b.max_angular_speed);
  Positive(what, "max_linear_decel", b.max_linear_decel);
  Require(std::isfinite(b.command_latency) && b.command_latency >= 0.0 && b.command_latency <= 1.0, what,
          "command_latency", b.command_latency);
}

SafetyConfig SafetyConfigFor(const BaseDescription& base, SafetyConfig policy) {
  Validate(base);
  Validate(policy);
  policy.max_linear = std::min(policy.max_linear, base.max_linear_speed);
  policy.max_angular = std::min(policy.max_angular, base.max_angular_speed);
  policy.base_deceleration = base.max_linear_decel;
  policy.reaction_time += base.command_latency;
  policy.motion_lag = base.command_latency;
  policy.footprint = base.footprint;
  return policy;
}

double WatchdogStopBound(const SafetyConfig& c) {
  // The stop is noticed at the first cycle after the timeout, and the ramp
  // ends at most a cycle after its nominal length (cycles are discrete).
  const double braking =
      std::max(c.max_linear / c.brake_deceleration, c.max_angular / c.brake_angular_deceleration);
  return std::max(c.watchdog_timeout, c.max_command_ttl) + braking + 2.0 * c.control_period;
}

}  // namespace classmate::net
