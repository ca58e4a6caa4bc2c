#include "engine/slam/scan_trajectory.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

std::optional<Rigid2> InterpolatePose(const std::vector<TrajectoryPose>& poses, double stamp, double max_gap) {
  auto hi = std::lower_bound(poses.begin(), poses.end(), stamp,
                             [](const TrajectoryPose& p, double s) { return p.stamp < s; });
  if (hi == poses.end() || hi == poses.begin()) return std::nullopt;
  const auto lo = hi - 1;
  if (hi->stamp - lo->stamp > max_gap) return std::nullopt;
  const double a = (stamp - lo->stamp) / (hi->stamp - lo->stamp);
  const Rigid2 d = lo->map_from_base.inverse() * hi->map_from_base;
  return lo->map_from_base * Rigid2(a * d.x, a * d.y, a * d.theta);
}

void ScanTrajectory::Add(double stamp, const Rigid2& local_from_base, int node, const Rigid2& node_local_from_base) {
  records_.push_back({stamp, local_from_base, node, Between(node_local_from_base, local_from_base)});
}

std::vector<TrajectoryPose> ScanTrajectory::Poses(const std::function<std::optional<Rigid2>(int)>& map_from_node,
                                                  const Rigid2& map_from_local) const {
  std::vector<TrajectoryPose> out;
  out.reserve(records_.size());
  for (const Record& r : records_) {
    const std::optional<Rigid2> node = r.node >= 0 ? map_from_node(r.node) : std::nullopt;
    out.push_back({r.stamp, node ? *node * r.node_from_scan : map_from_local * r.local_from_base});
  }
  return out;
}

int ScanTrajectory::Nearest(double stamp, double max_gap) const {
  auto it = std::lower_bound(records_.begin(), records_.end(), stamp,
                             [](const Record& r, double s) { return r.stamp < s; });
  int best = -1;
  double gap = max_gap;
  for (auto c : {it, it == records_.begin() ? it : it - 1}) {
    if (c == records_.end()) continue;
    if (std::abs(c->stamp - stamp) <= gap) {
      gap = std::abs(c->stamp - stamp);
      best = static_cast<int>(c - records_.begin());
    }
  }
  return best;
}

Rigid2 ScanTrajectory::node_from_scan(int scan) const { return records_[static_cast<std::size_t>(scan)].node_from_scan; }

}  // namespace classmate::slam
