#pragma once
// Ground-truth free space for the robot, to draw trials and to score them:
// a cell is free when the robot fits there in any heading (the simulator's
// 5 cm clearance map: clearance >= the footprint's circumscribed radius)
// and its footprint would not touch a blocked polygon (a no-go zone).
// Shortest paths are any-angle (Theta*, Nash et al. 2007: a cell's parent
// may be any earlier cell in line of sight), so their lengths are close to
// the Euclidean shortest path's rather than the 8-connected one's (which is
// up to 8 % longer). Not thread-safe.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "engine/common/grid.h"
#include "engine/nav/polygon.h"
#include "engine/sim/clearance_map.h"

namespace classmate::experiment {

struct FreePath {
  bool found = false;
  double length = 0.0;                  ///< m, from the exact start to the exact end
  std::vector<Eigen::Vector2d> points;  ///< start, the turning points, end
};

class FreeSpace {
 public:
  /// `clearance` must outlive this object; `radius`: the footprint's circumscribed radius.
  FreeSpace(const sim::ClearanceMap& clearance, double radius);

  /// Blocks every cell from which a disc of the radius would overlap `polygon`.
  void Block(const nav::Polygon2& polygon);

  bool Free(const Eigen::Vector2d& p) const;
  /// Metres from p to the nearest static obstacle (zones are not obstacles here).
  double Clearance(const Eigen::Vector2d& p) const { return clearance_.Clearance(p); }
  /// Label of p's connected free region; -1 for a blocked cell or one off the grid.
  int Component(const Eigen::Vector2d& p) const;
  bool Connected(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Whether every cell the segment crosses is free.
  bool LineOfSight(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// The shortest path between two free points (not found when either is blocked or they are not connected).
  FreePath ShortestPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  /// The shortest path from `from` to the nearest free cell centre for which `target` holds.
  FreePath ShortestPathTo(const Eigen::Vector2d& from, const std::function<bool(const Eigen::Vector2d&)>& target) const;

  /// Centres of the free cells at least `min_clearance` from any static obstacle.
  std::vector<Eigen::Vector2d> FreeCells(double min_clearance) const;
  const MapLimits& limits() const { return limits_; }
  double radius() const { return radius_; }

 private:
  FreePath Search(const Eigen::Vector2d& from, const Eigen::Vector2d* goal,
                  const std::function<bool(const Eigen::Vector2d&)>& target) const;
  std::vector<Eigen::Vector2d> Tauten(std::vector<Eigen::Vector2d> points) const;
  bool FreeCell(const Eigen::Array2i& c) const { return limits_.Contains(c) && free_[limits_.Index(c)]; }
  void Label() const;

  const sim::ClearanceMap& clearance_;
  double radius_;
  MapLimits limits_;
  std::vector<char> free_;
  mutable std::vector<int> component_;  // empty until needed, cleared by Block
};

}  // namespace classmate::experiment
