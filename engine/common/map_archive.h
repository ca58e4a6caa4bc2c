#pragma once
// A SLAM map as plain data, for the native map file (engine/io/slam_map_file)
// and the engines that save and resume it (engine/slam): the pose graph's
// submaps with their grids, its nodes, and its constraints, so that mapping
// can continue where it stopped and a localizer can use the submaps.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"

namespace classmate {

struct ArchivedSubmap {
  int id = -1;
  Rigid2 map_from_submap;    ///< optimised
  Rigid2 local_from_submap;  ///< in the local frame its grid is laid out in
  int num_insertions = 0;
  MapLimits limits;          ///< of the grid, in that local frame
  /// Row-major, limits.num_cells(): 0 never observed, else the probability
  /// of the cell being occupied (0.1 .. 0.9).
  std::vector<float> cells;
};

struct ArchivedNode {
  int id = -1;
  double stamp = 0.0;
  Rigid2 map_from_base;    ///< optimised
  Rigid2 local_from_base;  ///< in its submaps' local frame
  std::vector<int> submaps;
  std::vector<float> signature;  ///< place signature for global loop closure (may be empty)
};

/// One end of a constraint: a submap or a node.
struct ArchivedVertex {
  bool submap = false;
  int id = -1;
};

struct ArchivedConstraint {
  ArchivedVertex from, to;
  Rigid2 from_from_to;
  double translation_sigma = 0.0;
  double rotation_sigma = 0.0;
  double huber_scale = 0.0;
  std::string kind;
  /// Unit vector in `from`'s frame along which the translation is known
  /// only to weak_sigma (PoseConstraint::weak_axis); zero: none.
  Eigen::Vector2d weak_axis = Eigen::Vector2d::Zero();
  double weak_sigma = 0.0;
};

struct MapArchive {
  double resolution = 0.05;  ///< of the submaps' grids
  std::vector<ArchivedSubmap> submaps;
  std::vector<ArchivedNode> nodes;
  std::vector<ArchivedConstraint> constraints;
  /// Where the robot was when the map was saved (a hint for resuming).
  Rigid2 last_map_from_base;
};

}  // namespace classmate
