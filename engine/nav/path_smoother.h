#pragma once
// Turns a grid path into one the base can follow: line-of-sight shortcuts
// (string pulling) that never cross a cell costlier than the stretch of the
// grid path they replace nor an inscribed one, then points every `spacing`
// metres along the straight pieces.

#include <vector>

#include <Eigen/Core>

#include "engine/nav/costmap.h"

namespace classmate::nav {

std::vector<Eigen::Vector2d> SmoothPath(const Costmap& costmap, const std::vector<Eigen::Array2i>& cells,
                                        double spacing = 0.05);

/// Length of a polyline (m).
double PolylineLength(const std::vector<Eigen::Vector2d>& points);

}  // namespace classmate::nav
