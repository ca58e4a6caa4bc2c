#include "engine/io/relations.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace classmate::io {

std::vector<Relation> ReadRelations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open relations");
  std::vector<Relation> relations;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::istringstream fields(line);
    Relation r;
    double z = 0, roll = 0, pitch = 0;
    if (!(fields >> r.stamp1 >> r.stamp2 >> r.motion.x >> r.motion.y >> z >> roll >> pitch >> r.motion.theta)) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected 'ts1 ts2 x y z roll pitch yaw'");
    }
    relations.push_back(r);
  }
  return relations;
}

namespace {

const StampedPose* Find(const std::vector<StampedPose>& sorted, double stamp, double tolerance) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), stamp,
                             [](const StampedPose& p, double s) { return p.stamp < s; });
  const StampedPose* best = nullptr;
  double best_gap = tolerance;
  for (auto c : {it, it == sorted.begin() ? it : it - 1}) {
    if (c == sorted.end()) continue;
    const double gap = std::abs(c->stamp - stamp);
    if (gap <= best_gap) best_gap = gap, best = &*c;
  }
  return best;
}

void MeanStd(const std::vector<double>& v, double* mean, double* std_dev) {
  *mean = *std_dev = 0.0;
  if (v.empty()) return;
  for (double x : v) *mean += x;
  *mean /= static_cast<double>(v.size());
  for (double x : v) *std_dev += (x - *mean) * (x - *mean);
  *std_dev = std::sqrt(*std_dev / static_cast<double>(v.size()));
}

}  // namespace

RelationError EvaluateRelations(const std::vector<StampedPose>& trajectory,
                                const std::vector<Relation>& relations, double stamp_tolerance) {
  std::vector<StampedPose> sorted = trajectory;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.stamp < b.stamp; });
  std::vector<double> trans, rot;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Relation& r : relations) {
    const StampedPose* a = Find(sorted, r.stamp1, stamp_tolerance);
    const StampedPose* b = Find(sorted, r.stamp2, stamp_tolerance);
    if (a == nullptr || b == nullptr) continue;
    const Rigid2 estimate = Between(a->pose, b->pose);
    trans.push_back(std::hypot(estimate.x - r.motion.x, estimate.y - r.motion.y));
    rot.push_back(std::abs(NormalizeAngle(estimate.theta - r.motion.theta)) * 180.0 / M_PI);
    // Rows of [reference_t | R - I] (scale, offset_x, offset_y) = estimate_t.
    const double c = std::cos(r.motion.theta) - 1.0, s = std::sin(r.motion.theta);
    Eigen::Matrix<double, 2, 3> rows;
    rows << r.motion.x, c, -s, r.motion.y, s, c;
    normal += rows.transpose() * rows;
    rhs += rows.transpose() * Eigen::Vector2d(estimate.x, estimate.y);
  }
  RelationError e;
  MeanStd(trans, &e.trans_mean_m, &e.trans_std_m);
  MeanStd(rot, &e.rot_mean_deg, &e.rot_std_deg);
  e.matched = static_cast<int>(trans.size());
  if (std::abs(normal.determinant()) > 1e-12) {
    const Eigen::Vector3d fit = normal.ldlt().solve(rhs);
    e.fit_scale = fit.x();
    e.fit_offset_x_m = fit.y();
    e.fit_offset_y_m = fit.z();
  }
  e.relations = static_cast<int>(relations.size());
  return e;
}

}  // namespace classmate::io
