#include "engine/slam/scan_trajectory.h"

#include <algorithm>
#include <cmath>

namespace classmate::slam {

namespace {

// The pose at `stamp` between the two entries of [begin, end) (sorted by
// stamp) around it; none across a gap over `max_gap`, nor outside.
template <class It, class PoseOf>
std::optional<Rigid2> Interpolate(It begin, It end, double stamp, double max_gap, PoseOf pose_of) {
  const It hi = std::lower_bound(begin, end, stamp, [](const auto& e, double s) { return e.stamp < s; });
  if (hi == end || hi == begin) return std::nullopt;
  const It lo = hi - 1;
  if (hi->stamp - lo->stamp > max_gap) return std::nullopt;
  const double a = (stamp - lo->stamp) / (hi->stamp - lo->stamp);
  const Rigid2 d = Between(pose_of(*lo), pose_of(*hi));
  return pose_of(*lo) * Rigid2(a * d.x, a * d.y, a * d.theta);
}

}  // namespace

std::optional<Rigid2> InterpolatePose(const std::vector<TrajectoryPose>& poses, double stamp, double max_gap) {
  return Interpolate(poses.begin(), poses.end(), stamp, max_gap,
                     [](const TrajectoryPose& p) { return p.map_from_base; });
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

std::optional<Rigid2> ScanTrajectory::LocalPoseAt(double stamp, double max_gap) const {
  auto at = std::lower_bound(records_.begin(), records_.end(), stamp,
                             [](const Record& r, double s) { return r.stamp < s; });
  if (at != records_.end() && at->stamp == stamp) return at->local_from_base;  // a scan's own stamp
  return Interpolate(records_.begin(), records_.end(), stamp, max_gap,
                     [](const Record& r) { return r.local_from_base; });
}

std::optional<ScanTrajectory::NodeLink> ScanTrajectory::BetweenNodes(double stamp_from, double stamp_to,
                                                                     const Rigid2& relative, double max_gap) const {
  const int a = Nearest(stamp_from, max_gap), b = Nearest(stamp_to, max_gap);
  if (a < 0 || b < 0) return std::nullopt;
  const Record& ra = records_[static_cast<std::size_t>(a)];
  const Record& rb = records_[static_cast<std::size_t>(b)];
  if (ra.node < 0 || rb.node < 0 || ra.node == rb.node) return std::nullopt;
  const std::optional<Rigid2> at_from = LocalPoseAt(stamp_from, max_gap), at_to = LocalPoseAt(stamp_to, max_gap);
  if (!at_from || !at_to) return std::nullopt;
  // scan_a_from_scan_b = (scan_a_from_stamp_from) * relative * (stamp_to_from_scan_b), then
  // node_a_from_node_b = (node_a_from_scan_a) * that * (scan_b_from_node_b).
  const Rigid2 scans = Between(ra.local_from_base, *at_from) * relative * Between(*at_to, rb.local_from_base);
  return NodeLink{ra.node, rb.node, ra.node_from_scan * scans * rb.node_from_scan.inverse()};
}

}  // namespace classmate::slam
